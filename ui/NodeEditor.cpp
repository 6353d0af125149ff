#include "NodeEditor.hpp"

#include <QHeaderView>
#include <QMouseEvent>

#include "Manipulation.hpp"

namespace ancf::ui {

QString NodeEditor::columnName(int k) { return QString::fromStdString(coordinateName(vectorOf(k), componentOf(k))); }

NodeEditor::NodeEditor(int nodes, double lengthScale, QWidget* parent)
    : QTableWidget(nodes, kCoordinatesPerNode, parent), lengthScale_(lengthScale) {
  QStringList headers;
  for (int k = 0; k < kCoordinatesPerNode; ++k) headers << columnName(k);
  setHorizontalHeaderLabels(headers);
  QStringList rows;
  for (int n = 0; n < nodes; ++n) rows << QString("node %1").arg(n);
  setVerticalHeaderLabels(rows);
  // Stable columns: one width for every cell (6 significant digits and a sign fit), not
  // resized to the contents at each edit (which costs a pass over every row).
  horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  const int w = fontMetrics().horizontalAdvance("-0.123457") + 10;
  for (int k = 0; k < kCoordinatesPerNode; ++k) setColumnWidth(k, w);
  verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  connect(this, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (updating_) return;
    bool ok = false;
    double v = item->text().toDouble(&ok);
    if (editing_) v = *editing_;
    if (!ok) {
      item->setBackground(QColor(255, 200, 200));
      item->setToolTip("not a number");
      return;
    }
    const double old = item->data(Qt::UserRole).toDouble();
    if (const QString why = refusal_ ? refusal_(item->row(), item->column(), v) : QString(); !why.isEmpty()) {
      updating_ = true;  // the cell keeps its old value
      item->setText(cellText(old));
      item->setToolTip(why);
      updating_ = false;
      emit editRefused(item->row(), item->column(), why);
      return;
    }
    item->setBackground(QBrush());
    updating_ = true;
    item->setData(Qt::UserRole, v);
    item->setToolTip(QString::number(v, 'g', 17));
    item->setText(cellText(v));
    updating_ = false;
    emit coordinateEdited(item->row(), item->column(), v);
  });
}

void NodeEditor::setNode(int n, const VecX& e) {
  updating_ = true;
  for (int k = 0; k < kCoordinatesPerNode; ++k) { showValue(n, k, e[nodeStart(n) + k]); }
  updating_ = false;
}

QString NodeEditor::cellText(double v) { return QString::number(v, 'g', 6); }

void NodeEditor::showValue(int n, int k, double v) {
  // Rounded to 6 significant digits on screen; the exact value in the tooltip and the item's
  // data (an edit of another cell never rounds this one: the window keeps the exact shape).
  QTableWidgetItem* it = item(n, k);
  if (!it) {
    it = new QTableWidgetItem;
    it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    setItem(n, k, it);
  }
  it->setText(cellText(v));
  it->setData(Qt::UserRole, v);
  it->setToolTip(QString::number(v, 'g', 17));
  // A value shown (an undo, a redo, a new shape) ends a refused text's error color (issue 23, item 28).
  it->setBackground(fixed(n, k) ? QBrush(QColor(228, 228, 228)) : QBrush());
}

double NodeEditor::value(int n, int k) const {
  const QTableWidgetItem* it = item(n, k);
  return it ? it->data(Qt::UserRole).toDouble() : 0.0;
}

void NodeEditor::setCoordinates(const VecX& e) {
  updating_ = true;
  for (int n = 0; n < rowCount(); ++n)
    for (int k = 0; k < kCoordinatesPerNode; ++k) showValue(n, k, e[nodeStart(n) + k]);
  updating_ = false;
}

bool NodeEditor::viewportEvent(QEvent* event) {
  auto* me = dynamic_cast<QMouseEvent*>(event);
  if (me && event->type() == QEvent::MouseButtonPress &&
      (me->button() == Qt::MiddleButton || (me->button() == Qt::LeftButton && (me->modifiers() & Qt::ControlModifier)))) {
    const QModelIndex idx = indexAt(me->position().toPoint());
    if (idx.isValid()) {
      const double v0 = value(idx.row(), idx.column());
      if (const QString why = refusal_ ? refusal_(idx.row(), idx.column(), v0) : QString(); !why.isEmpty()) {
        emit editRefused(idx.row(), idx.column(), why);  // no drag of a cell that cannot change
        return true;
      }
      dragRow_ = idx.row();
      dragColumn_ = idx.column();
      dragStartValue_ = value(dragRow_, dragColumn_);
      dragStartX_ = me->position().x();
      emit dragStarted();
      return true;
    }
  }
  if (me && event->type() == QEvent::MouseMove && dragRow_ >= 0) {
    const double step = tableDragStep(dragColumn_, lengthScale_, me->modifiers() & Qt::ShiftModifier);
    edit(dragRow_, dragColumn_, dragStartValue_ + step * (me->position().x() - dragStartX_));
    return true;
  }
  if (me && event->type() == QEvent::MouseButtonRelease && dragRow_ >= 0) {
    dragRow_ = dragColumn_ = -1;
    emit dragFinished();
    return true;
  }
  return QTableWidget::viewportEvent(event);
}

void NodeEditor::edit(int node, int k, double v) {
  // As if typed: the text (rounded on screen) carries the exact value through itemChanged.
  editing_ = v;
  item(node, k)->setText(cellText(v));
  editing_.reset();
}

void NodeEditor::setFixed(int node, int k, bool on) {
  QTableWidgetItem* it = item(node, k);
  if (!it) return;
  updating_ = true;
  it->setFlags(on ? it->flags() & ~Qt::ItemIsEditable : it->flags() | Qt::ItemIsEditable);
  it->setBackground(on ? QBrush(QColor(228, 228, 228)) : QBrush());
  it->setForeground(on ? QBrush(QColor(120, 120, 120)) : QBrush());
  updating_ = false;
}

bool NodeEditor::fixed(int node, int k) const {
  const QTableWidgetItem* it = item(node, k);
  return it && !(it->flags() & Qt::ItemIsEditable);
}

void NodeEditor::selectNode(int node) {
  if (node < 0 || node >= rowCount()) return;
  selectionModel()->setCurrentIndex(model()->index(node, 0),
                                    QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
}

}  // namespace ancf::ui
