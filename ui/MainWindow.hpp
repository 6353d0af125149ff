// The ancf GUI: the colored plate (PlateView) with a field chooser, the node table (NodeEditor)
// to edit nodal coordinates, and Run/Stop for the scene's analysis on a worker thread
// (SolverWorker), whose newest snapshot is shown 30 times a second.
#pragma once
#include <QComboBox>
#include <QLabel>
#include <QMainWindow>
#include <QTimer>
#include <QUndoStack>

#include "NodeEditor.hpp"
#include "PlateView.hpp"
#include "Scene.hpp"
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
  /// Run the scene's analysis from the current shape (stopping a run in progress).
  void runAnalysis();
  void stopAnalysis();
  /// Back to the scene's initial shape.
  void resetShape();
  void setField(const QString& field);
  /// Open another scene in a new window (this one closes); errors are shown, not thrown.
  void openScene(const QString& path);
  /// Take the newest snapshot of the worker, if there is a new one (the timer calls this).
  void poll();
  QString statusText() const { return status_->text(); }
  /// Show shape e as the edited shape (the table, the view): what undo and redo call.
  void applyShape(const VecX& e);
  QUndoStack& undoStack() { return undo_; }

 private:
  void setCoordinate(int node, int k, double value);
  void setVector(int node, int q, double x, double y, double z);
  /// One undoable edit from editBefore_ to the shape now (none where nothing changed).
  void pushEdit(const QString& text);
  /// Show the edited shape (not a frame of a run): draggable.
  void showShape();
  Scene scene_;
  VecX shape_;
  PlateView* view_;
  NodeEditor* editor_;
  QComboBox* field_;
  QLabel* status_;
  QTimer timer_;
  SolverWorker worker_;
  long shownSerial_ = 0;
  QUndoStack undo_;
  VecX editBefore_;
  bool tableDragging_ = false;
  bool wasRunning_ = false;
};

}  // namespace ancf::ui
