#include "MainWindow.hpp"

#include <QDockWidget>
#include <QActionGroup>
#include <QInputDialog>
#include <QMenuBar>
#include <QUndoCommand>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

#include "EditRules.hpp"
#include "MidSurface.hpp"
#include "ModelMarks.hpp"
#include "PullTool.hpp"
#include "StaticDragTool.hpp"

namespace ancf::ui {

namespace {

render::RenderOptions viewOptions(const Scene& sc) {
  render::RenderOptions o;
  o.sampling = sc.output.sampling;
  o.zeta = sc.output.zeta;
  o.title = sc.name;
  o.gradients = true;
  o.constraints = true;
  o.loads = true;
  o.nodeLabels = sc.model.mesh.elementCount() == 1;  // the paper's A–D
  return o;
}

/// One edit of the shape (a drag, a typed value, a reset): the whole shape before and after, so
/// that undo and redo restore it bit for bit.
class ShapeEdit : public QUndoCommand {
 public:
  ShapeEdit(MainWindow* w, VecX before, VecX after, const QString& text)
      : QUndoCommand(text), w_(w), before_(std::move(before)), after_(std::move(after)) {}
  // The status line says what was undone or redone, not the readout of the last drag (issue 23,
  // item 28); the first redo is the edit itself, whose readout stays.
  void undo() override { w_->applyShape(before_, "undone: " + text()); }
  void redo() override {
    w_->applyShape(after_, pushed_ ? "redone: " + text() : QString());
    pushed_ = true;
  }

 private:
  MainWindow* w_;
  VecX before_, after_;
  bool pushed_ = false;
};

QString vectorName(int q) { return kNodalVectorNames[q]; }

/// The view, and its handles' legend in a line under it (never over the plate).
QWidget* withLegendBelow(PlateView* view, QWidget* parent) {
  auto* centre = new QWidget(parent);
  auto* layout = new QVBoxLayout(centre);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(view, 1);
  layout->addWidget(view->legend());
  view->legend()->show();
  return centre;
}

}  // namespace

void MainWindow::buildNodeEditor() {
  editor_ = new NodeEditor(scene_.model.mesh.nodeCount(), scene_.model.mesh.lengthScale(), this);
  editor_->setCoordinates(shape_);
  QStringList rows;  // the names the view's labels give (A–D for one element, as in the paper)
  for (int n = 0; n < scene_.model.mesh.nodeCount(); ++n)
    rows << QString("node %1").arg(QString::fromStdString(render::nodeLabel(scene_.model, n)));
  editor_->setVerticalHeaderLabels(rows);
  // The table refuses what the view refuses: coordinates fixed by a constraint (read-only,
  // greyed), any edit while a run is shown; and values that are not finite or absurdly large.
  for (int n = 0; n < scene_.model.mesh.nodeCount(); ++n)
    for (int k = 0; k < kCoordinatesPerNode; ++k) editor_->setFixed(n, k, coordinateFixed(scene_.model, n, k));
  editor_->setRefusal([this](int node, int k, double v) {
    if (!view_->editable()) return QString(kRunShownRefusal);
    const auto why = coordinateRefusal(scene_.model, node, k, v);
    return why ? QString::fromStdString(*why) : QString();
  });
  connect(editor_, &NodeEditor::editRefused, this,
          [this](int, int, const QString& why) { status_->setText("cannot edit: " + why); });
  auto* dock = new QDockWidget("Nodal coordinates [r, r_x, r_y, r_z]", this);
  dock->setWidget(editor_);
  addDockWidget(Qt::BottomDockWidgetArea, dock);
  connect(editor_, &NodeEditor::coordinateEdited, this, &MainWindow::setCoordinate);
}

MainWindow::MainWindow(Scene scene, QWidget* parent) : QMainWindow(parent), scene_(std::move(scene)) {
  if (scene_.source != "<json>") path_ = QFileInfo(QString::fromStdString(scene_.source)).absoluteFilePath();
  updateTitle();
  shape_ = scene_.model.initialPositions;
  view_ = new PlateView(scene_.model, viewOptions(scene_), this);
  view_->setBodies(render::BodySet(scene_));
  setCentralWidget(withLegendBelow(view_, this));

  buildNodeEditor();
  // The table follows a drag in the view and selects the node's row; a selected row marks the node.
  connect(view_, &PlateView::dragStarted, this, [this](int node, int) {
    editor_->selectNode(node);
    editBefore_ = shape_;
  });
  connect(view_, &PlateView::dragFinished, this, [this](int node, int q) {
    pushEdit(QString("drag %1 of %2").arg(vectorName(q), QString::fromStdString(nodeName(scene_.model, node))));
  });
  // A drag in the table is one edit too.
  connect(editor_, &NodeEditor::dragStarted, this, [this] {
    tableDragging_ = true;
    editBefore_ = shape_;
  });
  connect(editor_, &NodeEditor::dragFinished, this, [this] {
    tableDragging_ = false;
    pushEdit("drag a table cell");
  });
  connect(view_, &PlateView::nodePicked, this, [this](int node) { editor_->selectNode(node); });
  connect(view_, &PlateView::vectorDragged, this, &MainWindow::setVector);
  connect(view_, &PlateView::dragRefused, this, [this](const QString& why) { status_->setText("cannot drag: " + why); });
  connect(editor_, &QTableWidget::itemSelectionChanged, this, [this] {
    const auto rows = editor_->selectionModel()->selectedRows();
    view_->setSelectedNode(rows.size() == 1 ? rows[0].row() : editor_->currentRow());
  });

  buildFileMenu();
  buildExportMenu();
  QMenu* editMenu = menuBar()->addMenu("&Edit");
  // Undo and redo go through the window, which refuses them while a run is shown.
  QAction* undo = editMenu->addAction("&Undo", this, &MainWindow::undoEdit);
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = editMenu->addAction("&Redo", this, &MainWindow::redoEdit);
  redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  undo->setEnabled(false);
  redo->setEnabled(false);
  connect(&undo_, &QUndoStack::canUndoChanged, undo, &QAction::setEnabled);
  connect(&undo_, &QUndoStack::canRedoChanged, redo, &QAction::setEnabled);
  connect(&undo_, &QUndoStack::undoTextChanged, undo,
          [undo](const QString& t) { undo->setText(t.isEmpty() ? "&Undo" : "&Undo " + t); });
  connect(&undo_, &QUndoStack::redoTextChanged, redo,
          [redo](const QString& t) { redo->setText(t.isEmpty() ? "&Redo" : "&Redo " + t); });
  editMenu->addAction("Reset shape", this, &MainWindow::resetShape);

  auto* tools = addToolBar("Analysis");
  buildPlayback(tools);
  QAction* fit = tools->addAction("Fit view", view_, &PlateView::fitView);
  fit->setShortcut(QKeySequence(Qt::Key_F));
  fit->setToolTip("Fit the camera to the plate (F)");
  pullTool_ = PullTool::install(view_, worker_, tools, this);  // Ctrl+drag during a run
  QMenu* viewMenu = menuBar()->addMenu("&View");
  viewMenu->addAction(fit);
  const char* presets[4][3] = {
      {"iso", "&Iso", "1"}, {"top", "&Top", "2"}, {"front", "&Front", "3"}, {"side", "&Side", "4"}};
  for (const auto& p : presets) {
    QAction* a = viewMenu->addAction(QString("%1 view").arg(p[1]), this,
                                     [this, name = std::string(p[0])] { view_->setCameraPreset(name); });
    a->setShortcut(QKeySequence(p[2]));
    a->setToolTip(QString("Look at the plate from the %1 direction and fit (%2)").arg(p[0], p[2]));
  }
  QAction* edges = viewMenu->addAction("Element edges", view_, &PlateView::setEdgesVisible);
  edges->setCheckable(true);
  edges->setChecked(true);
  QMenu* arrows = viewMenu->addMenu("Arrow length");
  for (double f : {0.5, 1.0, 2.0, 4.0})
    arrows->addAction(QString("×%1").arg(f), this, [this, f] { view_->setArrowFactor(f); });
  buildViewOptions(viewMenu);
  QAction* follow = viewMenu->addAction("Follow the plate during a run", view_, &PlateView::setFollow);
  follow->setCheckable(true);
  follow->setToolTip("The camera moves with the plate, so that a pendulum never swings off screen");
  follow->setChecked(scene_.analysis.dynamic());  // on by default where the plate moves: it stays in the frame
  view_->setFollow(follow->isChecked());
  QMenu* helpMenu = menuBar()->addMenu("&Help");
  QAction* help = helpMenu->addAction("Mouse and keys…", this, &MainWindow::showHelp);
  help->setShortcut(QKeySequence(Qt::Key_F1));
  addToolBarBreak();
  auto* look = addToolBar("Color");
  look->setObjectName("color");
  look->addWidget(new QLabel(" color by ", this));
  field_ = new QComboBox(this);
  for (const std::string& f : surfaceFieldNames()) field_->addItem(QString::fromStdString(f));
  connect(field_, &QComboBox::currentTextChanged, this, &MainWindow::setField);
  field_->setToolTip("The field that colors the plate (every field is in each frame: switching samples nothing)");
  look->addWidget(field_);
  colorMap_ = new QComboBox(this);
  colorMap_->setObjectName("colormap");
  colorMap_->addItem("map: auto");
  for (const std::string& m : render::colorMapNames()) colorMap_->addItem(QString::fromStdString(m));
  colorMap_->setToolTip(
      "Color map: auto is viridis (perceptually uniform) for E, G, the norms, von Mises and the\n"
      "displacement, and cool-warm (diverging, symmetric about 0) for F, the dot products and the strains");
  connect(colorMap_, &QComboBox::currentIndexChanged, this,
          [this](int i) { view_->setColorMap(i == 0 ? "auto" : colorMap_->itemText(i).toStdString()); });
  look->addWidget(colorMap_);
  status_ = new QLabel(this);
  statusBar()->addWidget(status_);
  status_->setText(QString("%1: %2 elements, %3 analysis; edit coordinates below, or Run")
                       .arg(QString::fromStdString(scene_.name))
                       .arg(scene_.model.mesh.elementCount())
                       .arg(AnalysisSettings::kindName(scene_.analysis.kind)));
  buildStaticDrag();
  view_->showState(shape_, 0.0);
  if (scene_.analysis.kind == AnalysisSettings::Kind::Static) view_->pipeline().setTimeLabel("load factor τ");
  connect(&timer_, &QTimer::timeout, this, &MainWindow::poll);
  timer_.start(33);
  resize(1100, 800);
}

MainWindow::~MainWindow() {
  worker_.stop();
  delete staticDrag_;  // its worker's thread ends before scene_ goes
  delete view_;        // before scene_ goes: the view's sampler reads scene_.model
}

void MainWindow::buildViewOptions(QMenu* viewMenu) {
  const render::RenderOptions& o = view_->pipeline().options();
  auto check = [&](const QString& text, bool on, const QString& tip, auto slot) {
    QAction* a = viewMenu->addAction(text, view_, slot);
    a->setCheckable(true);
    a->setChecked(on);
    a->setToolTip(tip);
    return a;
  };
  check("Node labels", o.nodeLabels, "A–D for one element (the paper's letters), node ids otherwise",
        &PlateView::setNodeLabels)
      ->setObjectName("labels");
  check("Constraints", o.constraints,
        "A cube at a clamped node (r, r_x, r_y fixed), a sphere where fewer coordinates are (a joint)",
        &PlateView::setConstraintSymbols)
      ->setObjectName("constraints");
  check("Loads", o.loads, "Point and line loads as orange arrows, pressure as magenta arrows on the element normals",
        &PlateView::setLoadSymbols)
      ->setObjectName("loads");

  QMenu* thick = viewMenu->addMenu("Thickness");
  thick->setToolTipsVisible(true);
  auto* thickGroup = new QActionGroup(this);
  for (double f : {0.0, 1.0, 3.0, 10.0, 30.0}) {
    QAction* a = thick->addAction(f == 0 ? QString("mid-surface only") : QString("faces, thickness ×%1").arg(f), this,
                                  [this, f] { view_->setThickness(f); });
    a->setCheckable(true);
    a->setChecked(f == 0);
    a->setToolTip("Draw the top and bottom faces (ζ = ±½) and the side walls, the thickness exaggerated");
    thickGroup->addAction(a);
  }
  QMenu* deform = viewMenu->addMenu("Deformation scale");
  auto* deformGroup = new QActionGroup(this);
  auto addScale = [this, deform, deformGroup](double s) {
    QAction* a = deform->addAction(QString("×%1").arg(s), this, [this, s] { setDeformationScale(s); });
    a->setCheckable(true);
    a->setChecked(s == 1);
    a->setData(s);
    deformGroup->addAction(a);
  };
  for (double s : {1.0, 10.0, 100.0, 1000.0}) addScale(s);
  deform->addSeparator();
  deform->addAction("Other…", this, [this] {
    bool ok = false;
    const double s = QInputDialog::getDouble(
        this, "Deformation scale", "Draw e0 + s (e − e0) with s =", view_->deformationScale(), 1e-3, 1e6, 3, &ok);
    if (ok) setDeformationScale(s);
  });
  deform->setToolTip(
      "The displacement from the reference drawn scaled (small-deflection scenes); the colors stay "
      "those of the true state, and handles can be dragged only at ×1");
}

void MainWindow::setDeformationScale(double s) {
  view_->setDeformationScale(s);
  if (s != 1) status_->setText(QString("deformation drawn ×%1 (drag at ×1 only)").arg(s));
}

void MainWindow::showHelp() {
  auto* box =
      new QMessageBox(QMessageBox::Information, "ancf-gui: mouse and keys",
                      "In the view\n"
                      "  hover a handle: its node, vector and value\n"
                      "  drag a node (dot): r in the view plane; hold X, Y or Z: along that axis\n"
                      "  drag an arrow tip: the gradient on a sphere around its node\n"
                      "    Shift: its length only;  Ctrl: snapped to 0.05\n"
                      "  a static run's equilibrium shown: drag a node to prescribe it, the equilibrium follows\n"
                      "    (release keeps it, Shift on release or Esc springs back)\n"
                      "  grey squares: fixed by a constraint (not draggable)\n"
                      "  drag elsewhere: rotate;  Shift+drag: pan;  wheel: zoom\n"
                      "  F: fit view;  1 2 3 4: iso, top, front, side\n"
                      "  View menu: node labels, constraints, loads, thickness, deformation scale\n"
                      "  (handles drag only at deformation ×1);  map box: the color map\n\n"
                      "In the table: type a value, or middle-drag (Ctrl+left-drag) a cell sideways\n\n"
                      "Space: play / pause;  the time slider scrubs the stored snapshots\n"
                      "Ctrl+Z: undo;  Ctrl+Shift+Z or Ctrl+Y: redo\n"
                      "Ctrl+O: open;  Ctrl+S: save;  Ctrl+Shift+S: save as;  Ctrl+Q: quit;  F1: this help",
                      QMessageBox::Close, this);
  box->setObjectName("help");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setModal(false);
  box->show();
}

void MainWindow::pushEdit(const QString& text) {
  if (shape_ == editBefore_) return;                           // nothing changed: no command
  undo_.push(new ShapeEdit(this, editBefore_, shape_, text));  // its redo() applies what is shown
}

void MainWindow::applyShape(const VecX& e, const QString& said) {
  clearRun();
  shape_ = e;
  editor_->setCoordinates(shape_);
  showShape();
  if (!said.isEmpty()) status_->setText(said);
}

void MainWindow::setCoordinate(int node, int k, double value) {
  clearRun();  // the edit changes the initial shape: the run (and its frames) are of the old one
  if (!tableDragging_) editBefore_ = shape_;
  shape_[nodeStart(node) + k] = value;
  showShape();
  if (!tableDragging_)
    pushEdit(QString("set %1 of %2").arg(NodeEditor::columnName(k), QString::fromStdString(nodeName(scene_.model, node))));
  status_->setText(QString("node %1 %2 = %3").arg(node).arg(NodeEditor::columnName(k)).arg(value, 0, 'g', 10));
}

void MainWindow::setVector(int node, int q, double x, double y, double z) {
  clearRun();
  shape_.segment<3>(coordinateIndex(node, q)) = Vec3(x, y, z);
  editor_->setNode(node, shape_);  // the view already shows the dragged shape
  status_->setText(view_->hoverText());
}

void MainWindow::showShape() {
  shownSnapshot_ = nullptr;
  view_->setEditable(true);
  view_->showState(shape_, 0.0);
  view_->showBodies(VecX());
}

bool MainWindow::shapeEditAllowed(const QString& what) {
  if (view_->editable()) return true;
  status_->setText(QString("cannot %1: %2").arg(what, kRunShownRefusal));
  return false;
}

void MainWindow::undoEdit() {
  if (shapeEditAllowed("undo")) undo_.undo();
}

void MainWindow::redoEdit() {
  if (shapeEditAllowed("redo")) undo_.redo();
}

void MainWindow::resetShape() {
  if (!shapeEditAllowed("reset the shape")) return;
  editBefore_ = shape_;
  applyShape(scene_.model.initialPositions);
  pushEdit("reset the shape");
}

void MainWindow::setField(const QString& field) {
  view_->setField(field.toStdString());  // every field is in the frame: no new sampling
}

}  // namespace ancf::ui
