// The File menu of the main window: New from a preset (the paper's Fig. 2a and Fig. 2b-style
// shapes, a flat n × m plate, every shipped scene), Open (the dialog starts in scenes/; a .json
// dropped on the window too), Save / Save as (the edited shape as the scene's initial state or as
// its new reference, checked by the loader before anything is written), and the prompt before
// unsaved edits are discarded. Dialogs that report are non-blocking (QMessageBox::open), so the
// window stays usable and tests can find them.
#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QTimer>

#include <filesystem>

#include "AtomicFile.hpp"
#include "EditRules.hpp"
#include "PullsCsv.hpp"
#include "MainWindow.hpp"
#include "SceneLoad.hpp"
#include "SceneWrite.hpp"

namespace ancf::ui {

QString scenesFolder() { return QString(ANCF_SCENES_DIR); }

namespace {

/// Why nothing is saved at path: it is in the shipped scenes folder (empty: it is not).
QString shippedRefusal(const QString& path) {
  if (!inShippedFolder(path.toStdString(), scenesFolder().toStdString())) return {};
  return QString(
             "%1 is in the shipped scenes folder (%2), which is never written over: save the scene in another "
             "folder")
      .arg(path, QFileInfo(scenesFolder()).absoluteFilePath());
}

QSettings settings() { return QSettings(QSettings::IniFormat, QSettings::UserScope, "ancf-plate", "ancf-gui"); }

}  // namespace

QStringList MainWindow::recentFiles() { return settings().value("recent").toStringList(); }

void MainWindow::addRecentFile(const QString& path) {
  QStringList list = recentFiles();
  const QString p = QFileInfo(path).absoluteFilePath();
  list.removeAll(p);
  list.prepend(p);
  while (list.size() > 10) list.removeLast();
  settings().setValue("recent", list);
}

void MainWindow::buildFileMenu() {
  QMenu* file = menuBar()->addMenu("&File");
  QMenu* fresh = file->addMenu("&New from");
  fresh->setToolTipsVisible(true);
  fresh->addAction("Fig. 2a reconstruction (one folded element)", this,
                   [this] { openScene(scenesFolder() + "/fig2a-reconstruction.json"); });
  fresh->addAction("Fig. 2b-style twist", this, [this] { openScene(scenesFolder() + "/fig2b-style-twist.json"); });
  fresh->addAction("Flat plate of n × m elements…", this, &MainWindow::newFlatPlate);
  fresh->addSeparator();
  for (const QString& f : QDir(scenesFolder()).entryList({"*.json"}, QDir::Files, QDir::Name)) {
    const QString path = scenesFolder() + "/" + f;
    fresh->addAction(QFileInfo(f).completeBaseName(), this, [this, path] { openScene(path); });
  }
  QAction* open = file->addAction("&Open…", this, [this] {
    const QString dir = path_.isEmpty() ? scenesFolder() : QFileInfo(path_).absolutePath();
    const QString p = QFileDialog::getOpenFileName(this, "Open a scene", dir, "Scenes (*.json)");
    if (!p.isEmpty()) openScene(p);
  });
  open->setShortcut(QKeySequence::Open);
  QMenu* recent = file->addMenu("Open &recent");
  recent->setObjectName("recent");
  connect(recent, &QMenu::aboutToShow, this, [this, recent] {
    recent->clear();
    for (const QString& p : recentFiles())
      if (QFileInfo::exists(p))
        recent->addAction(QFileInfo(p).fileName(), this, [this, p] { openScene(p); })->setToolTip(p);
    if (recent->isEmpty()) recent->addAction("(none yet)")->setEnabled(false);
  });
  QAction* save = file->addAction("&Save", this, [this] { this->save(); });
  save->setShortcut(QKeySequence::Save);
  save->setToolTip("Save the edited shape as a scene (Ctrl+S)");
  QAction* saveAs = file->addAction("Save &as…", this, [this] { this->saveAs(); });
  saveAs->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  QAction* record = file->addAction("Save run &record…", this, [this] {
    const QString d =
        QFileDialog::getExistingDirectory(this, "A folder for the run record (scene.json, pulls.csv, edits.csv)");
    if (!d.isEmpty()) saveRunRecord(d);
  });
  record->setToolTip(
      "The run's scene, its pulls and live edits, to repeat it bit for bit with ancf run "
      "--replay-pulls --replay-edits");
  exportMenu_ = file->addMenu("&Export");
  file->addSeparator();
  QAction* quit = file->addAction("&Quit", this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);
  setAcceptDrops(true);
  connect(&undo_, &QUndoStack::cleanChanged, this, [this](bool clean) { setWindowModified(!clean); });
}

void MainWindow::updateTitle() {
  const QString where = path_.isEmpty() ? QString("not saved") : QFileInfo(path_).fileName();
  setWindowTitle(QString("ancf: %1 (%2)[*]").arg(QString::fromStdString(scene_.name), where));
}

bool MainWindow::saveScene(const QString& path, ShapeAs as) {
  // Whatever led here (Save, Save as after Qt's "replace?" prompt), a shipped scene stays.
  if (const QString why = shippedRefusal(path); !why.isEmpty()) {
    status_->setText("not saved: " + why);
    report("Cannot save the scene", why);
    return false;
  }
  try {
    const Json j = sceneWithShape(scene_, shape_, as);
    sceneFromJson(j, path.toStdString());  // what `ancf validate` will say, before writing anything
    writeFileAtomically(path.toStdString(), j.dump(2) + "\n");
  } catch (const std::exception& e) {
    report("Cannot save the scene", QString::fromStdString(e.what()));
    return false;
  }
  path_ = path;
  addRecentFile(path);
  lastSaveAs_ = as;
  undo_.setClean();
  updateTitle();
  status_->setText(QString("saved %1 (%2)")
                       .arg(path, as == ShapeAs::Initial ? "shape as the initial state" : "shape as the new reference"));
  return true;
}

bool MainWindow::save() {
  // A scene opened from the shipped folder is never written over silently: Save as.
  if (path_.isEmpty() || !shippedRefusal(path_).isEmpty()) return saveAs();
  return saveScene(path_, lastSaveAs_);
}

bool MainWindow::saveAs() {
  // The dialog starts beside the scene, or in the working folder (or home) for a shipped one.
  QString dir = path_.isEmpty() ? QString() : QFileInfo(path_).absolutePath();
  if (dir.isEmpty() || !shippedRefusal(dir + "/x.json").isEmpty()) dir = QDir::currentPath();
  if (!shippedRefusal(dir + "/x.json").isEmpty()) dir = QDir::homePath();
  const QString base = path_.isEmpty() ? QString::fromStdString(scene_.name) : QFileInfo(path_).completeBaseName();
  QString p = QFileDialog::getSaveFileName(this, "Save the shape as a scene", dir + "/" + base + "-edited.json",
                                           "Scenes (*.json)");
  if (p.isEmpty()) return false;
  if (!p.endsWith(".json")) p += ".json";
  if (const QString why = shippedRefusal(p); !why.isEmpty()) {  // before asking anything more
    status_->setText("not saved: " + why);
    report("Cannot save the scene", why);
    return false;
  }
  QMessageBox ask(QMessageBox::Question, "Save the shape as…",
                  "Save the edited shape as the scene's initial state (the reference mesh stays, strains are "
                  "measured from it), or as its new reference (the plate is at rest in this shape)?",
                  QMessageBox::Cancel, this);
  QPushButton* initial = ask.addButton("As initial state", QMessageBox::AcceptRole);
  QPushButton* reference = ask.addButton("As new reference", QMessageBox::AcceptRole);
  ask.setDefaultButton(initial);
  ask.exec();
  if (ask.clickedButton() != initial && ask.clickedButton() != reference) return false;
  const ShapeAs as = ask.clickedButton() == initial ? ShapeAs::Initial : ShapeAs::Reference;
  if (!saveScene(p, as)) return false;
  if (as == ShapeAs::Reference) openSceneNow(p);  // strains are now measured from this shape
  return true;
}

void MainWindow::report(const QString& title, const QString& text) {
  auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
  box->setObjectName("report");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();  // window-modal, not blocking: the window stays as it was
}

void MainWindow::confirmDiscard(std::function<void()> then) {
  if (undo_.isClean()) return then();
  auto* box = new QMessageBox(QMessageBox::Question, "Unsaved edits",
                              "The shape has edits that are not saved. Save them first?",
                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
  box->setObjectName("unsaved");
  box->setAttribute(Qt::WA_DeleteOnClose);
  connect(box, &QMessageBox::finished, this, [this, box, then = std::move(then)](int) {
    const auto b = box->standardButton(box->clickedButton());
    if (b == QMessageBox::Discard || (b == QMessageBox::Save && save())) then();
  });
  box->open();
}

void MainWindow::openScene(const QString& path) {
  confirmDiscard([this, path] { openSceneNow(path); });
}

void MainWindow::openSceneNow(const QString& path) {
  // A FIFO or a device would block this (the UI) thread in open() or read without end.
  if (const auto why = openRefusal(path.toStdString())) {
    report("Cannot open the scene", QString::fromStdString(*why));  // this window stays
    return;
  }
  // Read and checked off the UI thread (SceneLoad; issue 23, item 22): a large regular file takes
  // seconds to parse. Files up to SceneLoad::kWaitAtOnceBytes are waited for at once.
  if (findChild<QTimer*>("openingScene")) {
    report("Cannot open the scene", path + ": another scene is still being opened; try again when it is");
    return;
  }
  auto load = std::make_shared<SceneLoad>(path.toStdString());
  auto finish = [this, load, path] {
    std::unique_ptr<Scene> sc;
    try {
      sc = load->take();
    } catch (const std::exception& e) {
      status_->setText("not opened: " + path);
      report("Cannot open the scene", QString::fromStdString(e.what()));  // this window stays
      return;
    }
    addRecentFile(path);
    replaceBy(new MainWindow(std::move(*sc)));
  };
  std::error_code ec;
  if (std::filesystem::file_size(path.toStdString(), ec) <= SceneLoad::kWaitAtOnceBytes && !ec) return finish();
  status_->setText("opening " + path + "…");
  auto* poll = new QTimer(this);  // a window closed meanwhile waits for the bounded load
  poll->setObjectName("openingScene");
  connect(poll, &QTimer::timeout, this, [poll, load, finish] {
    if (!load->done()) return;
    poll->stop();
    poll->setObjectName({});
    poll->deleteLater();
    finish();
  });
  poll->start(20);
}

void MainWindow::replaceBy(MainWindow* w) {
  w->setAttribute(Qt::WA_DeleteOnClose);
  w->resize(size());
  w->show();
  discardConfirmed_ = true;
  close();
}

void MainWindow::newFlatPlate() {
  QDialog d(this);
  d.setWindowTitle("New flat plate");
  auto* form = new QFormLayout(&d);
  auto* nx = new QSpinBox(&d);
  auto* ny = new QSpinBox(&d);
  for (QSpinBox* s : {nx, ny}) {
    s->setRange(1, 64);
    s->setValue(4);
  }
  auto* lx = new QDoubleSpinBox(&d);
  auto* ly = new QDoubleSpinBox(&d);
  auto* t = new QDoubleSpinBox(&d);
  for (QDoubleSpinBox* s : {lx, ly}) {
    s->setRange(1e-3, 1e3);
    s->setDecimals(3);
    s->setValue(1.0);
    s->setSuffix(" m");
  }
  t->setRange(1e-5, 10);
  t->setDecimals(5);
  t->setValue(0.01);
  t->setSuffix(" m");
  form->addRow("elements along x (n)", nx);
  form->addRow("elements along y (m)", ny);
  form->addRow("length Lx", lx);
  form->addRow("width Ly", ly);
  form->addRow("thickness", t);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &d);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, &d, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &d, &QDialog::reject);
  if (d.exec() != QDialog::Accepted) return;
  const Json j = flatPlateScene(nx->value(), ny->value(), lx->value(), ly->value(), t->value());
  confirmDiscard([this, j] {
    try {
      replaceBy(new MainWindow(sceneFromJson(j)));
    } catch (const std::exception& e) { report("Cannot make the plate", QString::fromStdString(e.what())); }
  });
}

bool MainWindow::saveRunRecord(const QString& dir) {
  const Scene* run = worker_.scene();
  if (play_.empty() || !run) {
    report("No run to save", "Play the analysis first: the record holds its scene, pulls and live edits.");
    return false;
  }
  const QString scenePath = dir + "/scene.json";
  if (const QString why = shippedRefusal(scenePath); !why.isEmpty()) {
    report("Cannot save the run record", why);
    return false;
  }
  const std::vector<PullEvent> pulls = worker_.recordedPulls();
  const std::vector<LiveEdit> edits = worker_.recordedEdits();
  QString command = "ancf run " + scenePath;
  try {
    std::filesystem::create_directories(dir.toStdString());
    const Json j = sceneWithShape(*run, run->model.initialPositions, ShapeAs::Initial);
    sceneFromJson(j, scenePath.toStdString());  // the loader takes it back
    writeFileAtomically(scenePath.toStdString(), j.dump(2) + "\n");
    // A record written before over this one loses its files of what this run did not have.
    for (const char* f : {"/pulls.csv", "/edits.csv"}) std::filesystem::remove(dir.toStdString() + f);
    if (!pulls.empty()) {
      writePullsCsv((dir + "/pulls.csv").toStdString(), pulls);
      command += " --replay-pulls " + dir + "/pulls.csv";
    }
    if (!edits.empty()) {
      writeEditsCsv((dir + "/edits.csv").toStdString(), edits);
      command += " --replay-edits " + dir + "/edits.csv";
    }
  } catch (const std::exception& e) {
    report("Cannot save the run record", QString::fromStdString(e.what()));
    return false;
  }
  status_->setText(
      QString("saved the run record (%1 pulls, %2 edits): %3").arg(pulls.size()).arg(edits.size()).arg(command));
  return true;
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (exporting_) {  // a movie is being written: cancel it (nothing is left under its name), then close
    closeRequested_ = true;
    e->ignore();
    return;
  }
  if (discardConfirmed_ || undo_.isClean()) {
    if (worker_.running()) {
      // Feedback at once (issue 23, item 28): the window goes while the solver answers the stop,
      // within one assembly, factorization or line-search trial of its Newton iteration.
      status_->setText("closing: stopping the analysis…");
      hide();
    }
    worker_.stop();
    e->accept();
    return;
  }
  e->ignore();
  confirmDiscard([this] {
    discardConfirmed_ = true;
    close();
  });
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls() && e->mimeData()->urls().size() == 1 &&
      e->mimeData()->urls()[0].toLocalFile().endsWith(".json"))
    e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) { openScene(e->mimeData()->urls()[0].toLocalFile()); }

}  // namespace ancf::ui
