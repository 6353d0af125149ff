// MainWindow's wiring of the static drag (StaticDragTool.hpp): available where a finished static
// run's equilibrium is shown; a kept drag is an undoable edit of the shape.
#include <QLabel>

#include "MainWindow.hpp"
#include "StaticDragTool.hpp"

namespace ancf::ui {

bool MainWindow::staticEquilibriumShown() const {
  return scene_.analysis.kind == AnalysisSettings::Kind::Static && !worker_.running() && shownSnapshot_ &&
         shownSnapshot_->t >= 1.0 - 1e-12 && worker_.lastStatus().rfind("completed", 0) == 0 &&
         view_->state() == shownSnapshot_->e;
}

void MainWindow::buildStaticDrag() {
  staticDrag_ = StaticDragTool::install(
      view_, scene_.model, [this] { return staticEquilibriumShown(); }, this);
  connect(staticDrag_, &StaticDragTool::message, status_, &QLabel::setText);
  connect(staticDrag_, &StaticDragTool::kept, this, [this](const VecX&, const VecX& after, int node) {
    const QString said = status_->text();
    editBefore_ = shape_;
    applyShape(after);
    pushEdit(QString("drag %1 to a new equilibrium").arg(QString::fromStdString(nodeName(scene_.model, node))));
    status_->setText(said);  // the reaction at the release stays on the status line
  });
}

}  // namespace ancf::ui
