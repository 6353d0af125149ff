// The Run dock's live plots (Qt6 Charts): the energy terms against time (kinetic T, strain U,
// gravity V_g, and the balance T + U + V_g − W_ext − W_c + D) and the z coordinate of every
// tracked point of the scene (output.points) against time, and in a dynamic analysis the pull's
// force |F| and the external work W_ext (the pull's, the loads', the live edits'), a point added per
// stored snapshot. Each plot's legend is a wrapping line of the full names under it.
#pragma once
#include <QList>
#include <QPointF>
#include <QWidget>
#include <map>
#include <memory>
#include <vector>

#include "Scene.hpp"
#include "SolverWorker.hpp"

QT_BEGIN_NAMESPACE
class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
QT_END_NAMESPACE

namespace ancf::ui {

class LivePlot : public QWidget {
  Q_OBJECT
 public:
  LivePlot(const Scene& scene, QWidget* parent = nullptr);
  /// Add snapshots (in time order) to the curves.
  void append(const std::vector<std::shared_ptr<const Snapshot>>& snaps);
  /// Replace every curve by these snapshots (after the history was thinned or cleared); none:
  /// the axes as they were before the first run.
  void reset(const std::vector<std::shared_ptr<const Snapshot>>& snaps);
  /// A curve by its legend name ("kinetic T", "z of C", "pull force |F| [N]", …), or null.
  const QLineSeries* series(const QString& name) const;

 private:
  struct Panel {
    QChart* chart = nullptr;
    QValueAxis *x = nullptr, *y = nullptr;
    std::vector<QLineSeries*> curves;
    std::vector<QList<QPointF>> data;  ///< what each curve shows
    double lo = 0, hi = 0, tMax = 0;
    bool empty = true;
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;  ///< the axes' ranges before any data
  };
  void add(Panel& p, int curve, double t, double v);
  void fit(Panel& p);
  /// Thin each curve of p to the bound and give it to its series.
  void publish(Panel& p);
  const Scene& scene_;
  std::vector<Panel*> panels();
  Panel energy_, points_, pull_;  ///< pull_: dynamic analyses only (else no chart)
  std::map<QString, QLineSeries*> byName_;
};

}  // namespace ancf::ui
