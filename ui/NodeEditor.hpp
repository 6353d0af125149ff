// A table of every node's 12 coordinates [r, r_x, r_y, r_z] (one row per node, 6 significant
// digits shown, the exact value kept and in the tooltip, columns of one stable width), edited in place:
// the way to rebuild the paper's Fig. 2 shapes by hand, gradient by gradient. Type a value, or
// drag one: press the middle button (or Ctrl + left) on a cell and move sideways, 0.01 per
// pixel for gradients, 0.01 of the model's length scale for positions (Shift: a tenth); the
// shape follows while dragging. One drag is one edit for undo (dragStarted … dragFinished).
// A value the window's rule refuses (setRefusal: fixed by a constraint, not finite, absurd, a
// run shown) is not taken: the cell keeps its old value and editRefused says why; cells fixed
// by a constraint are read-only and greyed (setFixed).
#pragma once
#include <QTableWidget>
#include <functional>
#include <optional>

#include "Types.hpp"

namespace ancf::ui {

class NodeEditor : public QTableWidget {
  Q_OBJECT
 public:
  explicit NodeEditor(int nodes, double lengthScale = 1.0, QWidget* parent = nullptr);
  /// Show coordinates e (12 per node) without emitting coordinateEdited.
  void setCoordinates(const VecX& e);
  /// Show the 12 coordinates of one node (without emitting coordinateEdited).
  void setNode(int node, const VecX& e);
  /// Select exactly this node's row (it becomes the current one), whatever keys are held:
  /// QTableView::selectRow extends the selection while Shift is down, as during a Shift+drag.
  void selectNode(int node);
  /// Edit one coordinate as a user would (emits coordinateEdited).
  void edit(int node, int k, double value);
  static QString columnName(int k);
  /// The exact value of a cell (the text shows 6 significant digits).
  double value(int node, int k) const;
  static QString cellText(double v);
  /// Why value v cannot be coordinate k of node n (empty: it can); asked before every edit.
  using Refusal = std::function<QString(int node, int k, double v)>;
  void setRefusal(Refusal r) { refusal_ = std::move(r); }
  /// Show coordinate k of node n as fixed by a constraint: read-only and greyed.
  void setFixed(int node, int k, bool fixed);
  bool fixed(int node, int k) const;

 protected:
  bool viewportEvent(QEvent* event) override;

 signals:
  void coordinateEdited(int node, int k, double value);
  void dragStarted();
  void dragFinished();
  /// An edit was refused (the cell kept its old value): why, as a sentence.
  void editRefused(int node, int k, const QString& why);

 private:
  void showValue(int node, int k, double v);
  bool updating_ = false;
  std::optional<double> editing_;  ///< edit(): the exact value behind the rounded text
  Refusal refusal_;
  double lengthScale_ = 1.0;
  int dragRow_ = -1, dragColumn_ = -1;
  double dragStartValue_ = 0, dragStartX_ = 0;
};

}  // namespace ancf::ui
