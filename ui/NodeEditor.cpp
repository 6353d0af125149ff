#include "NodeEditor.hpp"

#include <QHeaderView>
#include <QMouseEvent>

namespace ancf::ui {

QString NodeEditor::columnName(int k) {
  static const char* vec[4] = {"r", "r_x", "r_y", "r_z"};
  static const char* comp[3] = {"x", "y", "z"};
  return QString("%1.%2").arg(vec[k / 3], comp[k % 3]);
}

NodeEditor::NodeEditor(int nodes, QWidget* parent) : QTableWidget(nodes, 12, parent) {
  QStringList headers;
  for (int k = 0; k < 12; ++k) headers << columnName(k);
  setHorizontalHeaderLabels(headers);
  QStringList rows;
  for (int n = 0; n < nodes; ++n) rows << QString("node %1").arg(n);
  setVerticalHeaderLabels(rows);
  horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  connect(this, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (updating_) return;
    bool ok = false;
    const double v = item->text().toDouble(&ok);
    if (!ok) {
      item->setBackground(QColor(255, 200, 200));
      item->setToolTip("not a number");
      return;
    }
    item->setBackground(QBrush());
    item->setToolTip(QString());
    emit coordinateEdited(item->row(), item->column(), v);
  });
}

void NodeEditor::setCoordinates(const VecX& e) {
  updating_ = true;
  for (int n = 0; n < rowCount(); ++n)
    for (int k = 0; k < 12; ++k) {
      const QString text = QString::number(e[12 * n + k], 'g', 10);
      if (QTableWidgetItem* it = item(n, k)) it->setText(text);
      else setItem(n, k, new QTableWidgetItem(text));
    }
  updating_ = false;
}

bool NodeEditor::viewportEvent(QEvent* event) {
  auto* me = dynamic_cast<QMouseEvent*>(event);
  if (me && event->type() == QEvent::MouseButtonPress &&
      (me->button() == Qt::MiddleButton || (me->button() == Qt::LeftButton && (me->modifiers() & Qt::ControlModifier)))) {
    const QModelIndex idx = indexAt(me->position().toPoint());
    if (idx.isValid()) {
      dragRow_ = idx.row();
      dragColumn_ = idx.column();
      dragStartValue_ = item(dragRow_, dragColumn_)->text().toDouble();
      dragStartX_ = me->position().x();
      return true;
    }
  }
  if (me && event->type() == QEvent::MouseMove && dragRow_ >= 0) {
    const double step = (me->modifiers() & Qt::ShiftModifier) ? 0.001 : 0.01;
    edit(dragRow_, dragColumn_, dragStartValue_ + step * (me->position().x() - dragStartX_));
    return true;
  }
  if (me && event->type() == QEvent::MouseButtonRelease && dragRow_ >= 0) {
    dragRow_ = dragColumn_ = -1;
    return true;
  }
  return QTableWidget::viewportEvent(event);
}

void NodeEditor::edit(int node, int k, double value) { item(node, k)->setText(QString::number(value, 'g', 17)); }

}  // namespace ancf::ui
