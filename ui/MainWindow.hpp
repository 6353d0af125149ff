// The ancf GUI: the colored plate (PlateView) with a field chooser, the node table (NodeEditor)
// to edit nodal coordinates, and Run/Stop for the scene's analysis on a worker thread
// (SolverWorker), whose newest snapshot is shown 30 times a second.
#pragma once
#include <QComboBox>
#include <QSlider>
#include <QToolBar>
#include <QLabel>
#include <QMainWindow>
#include <QTimer>
#include <QUndoStack>

#include "NodeEditor.hpp"
#include "PlateView.hpp"
#include "Frame.hpp"
#include "Scene.hpp"
#include "SceneWrite.hpp"
#include <chrono>
#include <functional>
#include "Playback.hpp"
#include "SolverWorker.hpp"

namespace ancf::ui {

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(Scene scene, QWidget* parent = nullptr);
  ~MainWindow() override;
  PlateView* view() { return view_; }
  NodeEditor* editor() { return editor_; }
  SolverWorker& worker() { return worker_; }
  const VecX& shape() const { return shape_; }
  /// Run the scene's analysis from the current shape (a fresh run, playing).
  void runAnalysis();
  /// Playback: Play (a fresh run from the shape, or resume a paused one where it paused),
  /// Pause, Space's toggle, Step (to the next output), Stop (the frames stay), Reset run (back
  /// to the edited shape, the frames forgotten).
  void play();
  void pause();
  void togglePlay();
  void stepRun();
  void stopAnalysis();
  void resetRun();
  /// Every snapshot of the run so far (bounded: past the bound every second one is dropped,
  /// the first kept, so that the whole run stays scrubbable at a coarser spacing).
  const std::vector<std::shared_ptr<const Snapshot>>& history() const { return play_.history(); }
  QSlider* timeSlider() { return slider_; }
  QComboBox* speedBox() { return speed_; }
  bool replaying() const { return play_.replaying; }
  /// Show stored snapshot i (the slider does this); −1: the newest, following the run.
  void showSnapshot(int i);
  QString panelText() const;
  /// The pull (Ctrl+drag during a run, PullTool.hpp).
  class PullTool* pullTool() {
    return pullTool_;
  }
  /// The static drag (a plain drag of a node where a static scene's equilibrium is shown,
  /// StaticDragTool.hpp).
  class StaticDragTool* staticDragTool() {
    return staticDrag_;
  }
  class LivePlot* livePlot() {
    return plot_;
  }
  /// The live edits of a running dynamic analysis (gravity, load scale, damping: LiveControls.hpp).
  class LiveControls* liveControls() {
    return live_;
  }
  /// File → Save run record: the run's scene (its initial shape), pulls.csv and edits.csv into
  /// folder dir, so that `ancf run dir/scene.json --replay-pulls dir/pulls.csv --replay-edits
  /// dir/edits.csv` repeats the run bit for bit. False (with a dialog) where there is no run or
  /// a file cannot be written.
  bool saveRunRecord(const QString& dir);
  /// Edit → Undo / Redo / Reset shape: refused while a run is shown, as a drag is (the status
  /// line says why; the run goes on, the undo stack stays).
  void undoEdit();
  void redoEdit();
  /// A movie export is being written (exportMovie); closing the window then cancels it.
  bool exporting() const { return exporting_; }
  /// Export: the view as a PNG; a movie (.mp4, .ogv) of every stored snapshot, camera and color
  /// range fixed over the run. Through render::writePng / render::MovieWriter, as `ancf render`.
  /// False (with a dialog) where it cannot.
  bool exportPng(const QString& path);
  bool exportMovie(const QString& path, double fps);
  /// The stored snapshots as a VTK series (run.pvd), as `ancf run --vtk` writes it.
  bool exportVtkSeries(const QString& dir);
  /// The view's picture now, as render/ takes frames (even width and height).
  render::Frame grabFrame();
  /// The whole window as it looks: its widgets, and the 3D view (a native window, which
  /// QWidget::grab leaves out) drawn in at its place.
  QImage windowImage();
  /// Color range: automatic (each frame), or fixed at [lo, hi].
  void setAutoRange();
  void setFixedRange(double lo, double hi);
  /// Back to the scene's initial shape.
  void resetShape();
  void setField(const QString& field);
  /// Draw the deformation from the reference × s (View → Deformation scale).
  void setDeformationScale(double s);
  /// Open another scene in a new window (this one closes, after asking about unsaved edits);
  /// a scene the loader refuses shows its message in a dialog and this window stays.
  void openScene(const QString& path);
  /// Write the edited shape as a scene (checked by the loader first); false (with a dialog)
  /// where it cannot. Save: to the file it came from, unless that is a shipped scene (then as Save as).
  bool saveScene(const QString& path, ShapeAs as);
  bool save();
  bool saveAs();
  /// Scenes opened or saved lately, newest first (10 at most; File → Open recent).
  static QStringList recentFiles();
  static void addRecentFile(const QString& path);
  /// The file this window's scene was read from or saved to (empty: not saved).
  QString path() const { return path_; }
  /// Take the newest snapshot of the worker, if there is a new one (the timer calls this).
  void poll();
  QString statusText() const { return status_->text(); }
  /// Show shape e as the edited shape (the table, the view): what undo and redo call.
  void applyShape(const VecX& e, const QString& said = QString());  ///< said: for the status line, if any
  QUndoStack& undoStack() { return undo_; }

 protected:
  void closeEvent(QCloseEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void buildPlayback(QToolBar* tools);
  /// The static drag's tool and its wiring (MainWindowDrag.cpp).
  void buildStaticDrag();
  /// The state shown is the equilibrium of a finished static run (its last frame, τ = 1).
  bool staticEquilibriumShown() const;
  /// Playback speed: 0 as computed, else the multiple of real time; the clock restarts at the
  /// snapshot shown.
  double playbackSpeed() const;
  void restartClock();
  void showHelp();
  /// View → node labels, constraints, loads, thickness, deformation scale.
  void buildViewOptions(QMenu* viewMenu);
  void clearRun();
  /// The element to mark red at stored snapshot i (inverted there, or where the run stopped
  /// right after it because an element inverted); −1: none.
  int invertedElementAt(int i) const;
  void updatePanel();
  /// The nodal-coordinate table, docked below the view, with the view's refusal rules.
  void buildNodeEditor();
  void buildFileMenu();
  void buildExportMenu();
  void updateTitle();
  void newFlatPlate();
  void openSceneNow(const QString& path);
  void replaceBy(MainWindow* w);
  /// A non-blocking warning dialog.
  void report(const QString& title, const QString& text);
  /// Run `then` now where nothing is unsaved, else after the user chose Save (and it saved) or Discard.
  void confirmDiscard(std::function<void()> then);
  void setCoordinate(int node, int k, double value);
  void setVector(int node, int q, double x, double y, double z);
  /// One undoable edit from editBefore_ to the shape now (none where nothing changed).
  void pushEdit(const QString& text);
  /// Show the edited shape (not a frame of a run): draggable.
  void showShape();
  /// Whether an edit of the shape (what = "undo", "redo", "reset the shape") may go ahead now;
  /// where not, the status line says why.
  bool shapeEditAllowed(const QString& what);
  Scene scene_;
  VecX shape_;
  PlateView* view_;
  NodeEditor* editor_;
  QComboBox* field_;
  QComboBox* colorMap_ = nullptr;
  QLabel* status_;
  QTimer timer_;
  SolverWorker worker_;
  Playback play_;  ///< the stored snapshots, the one shown, the playback clock (Playback.hpp)
  std::shared_ptr<const Snapshot> shownSnapshot_;
  QSlider* slider_ = nullptr;
  QLabel* sliderLabel_ = nullptr;
  QLabel* panel_ = nullptr;
  class LivePlot* plot_ = nullptr;
  class PullTool* pullTool_ = nullptr;
  class StaticDragTool* staticDrag_ = nullptr;
  class LiveControls* live_ = nullptr;
  bool exporting_ = false;       ///< exportMovie's loop runs
  bool closeRequested_ = false;  ///< the window was closed during an export: cancel it, then close
  QAction* playAction_ = nullptr;
  bool updatingSlider_ = false;
  QComboBox* speed_ = nullptr;
  QUndoStack undo_;
  VecX editBefore_;
  bool tableDragging_ = false;
  bool wasRunning_ = false;
  QString path_;
  ShapeAs lastSaveAs_ = ShapeAs::Initial;
  bool discardConfirmed_ = false;
  QMenu* exportMenu_ = nullptr;
};

}  // namespace ancf::ui
