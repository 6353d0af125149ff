// A table of every node's 12 coordinates [r, r_x, r_y, r_z] (one row per node), edited in place:
// the way to rebuild the paper's Fig. 2 shapes by hand, gradient by gradient. Type a value, or
// drag one: press the middle button (or Ctrl + left) on a cell and move sideways, 0.01 per
// pixel (Shift: 0.001); the shape follows while dragging.
#pragma once
#include <QTableWidget>

#include "Types.hpp"

namespace ancf::ui {

class NodeEditor : public QTableWidget {
  Q_OBJECT
 public:
  explicit NodeEditor(int nodes, QWidget* parent = nullptr);
  /// Show coordinates e (12 per node) without emitting coordinateEdited.
  void setCoordinates(const VecX& e);
  /// Edit one coordinate as a user would (emits coordinateEdited).
  void edit(int node, int k, double value);
  static QString columnName(int k);

 protected:
  bool viewportEvent(QEvent* event) override;

 signals:
  void coordinateEdited(int node, int k, double value);

 private:
  bool updating_ = false;
  int dragRow_ = -1, dragColumn_ = -1;
  double dragStartValue_ = 0, dragStartX_ = 0;
};

}  // namespace ancf::ui
