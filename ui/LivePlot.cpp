#include "LivePlot.hpp"

#include <QChart>
#include <QChartView>
#include <QLabel>
#include <QLegend>
#include <QLineSeries>
#include <QValueAxis>
#include <QVBoxLayout>
#include <algorithm>

namespace ancf::ui {

namespace {

const char* kEnergyNames[4] = {"kinetic T", "strain U", "gravity V_g", "balance"};
const char* kPullForce = "pull force |F| [N]";
const char* kExternalWork = "work in W_ext (pull, loads, edits) [J]";

}  // namespace

LivePlot::LivePlot(const Scene& scene, QWidget* parent) : QWidget(parent), scene_(scene) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto make = [&](Panel& p, const QString& title, const QString& yTitle, const QStringList& names) {
    p.chart = new QChart;
    p.chart->setTitle(title);
    // Qt's legend cuts its names to fit one row ("kin…, str…"): a wrapping label of the full names instead.
    p.chart->legend()->hide();
    p.chart->setMargins(QMargins(2, 2, 2, 2));
    p.x = new QValueAxis;
    p.y = new QValueAxis;
    p.x->setTitleText(scene.analysis.kind == AnalysisSettings::Kind::Static ? "load factor τ" : "t [s]");
    p.y->setTitleText(yTitle);
    p.x->setLabelFormat("%.3g");
    p.y->setLabelFormat("%.3g");
    p.chart->addAxis(p.x, Qt::AlignBottom);
    p.chart->addAxis(p.y, Qt::AlignLeft);
    for (const QString& n : names) {
      auto* s = new QLineSeries;
      s->setName(n);
      p.chart->addSeries(s);
      s->attachAxis(p.x);
      s->attachAxis(p.y);
      p.curves.push_back(s);
      byName_[n] = s;
    }
    p.data.resize(p.curves.size());
    p.x0 = p.x->min(), p.x1 = p.x->max(), p.y0 = p.y->min(), p.y1 = p.y->max();
    auto* view = new QChartView(p.chart, this);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumHeight(170);
    layout->addWidget(view);
    QStringList items;
    for (QLineSeries* c : p.curves)
      items << QString("<span style=\"color:%1\">&#9632;</span>&nbsp;%2").arg(c->color().name(), c->name().toHtmlEscaped());
    auto* legend = new QLabel(items.join(" &nbsp; "), this);
    legend->setObjectName("legend " + title);
    legend->setTextFormat(Qt::RichText);
    legend->setWordWrap(true);
    legend->setContentsMargins(6, 0, 6, 4);
    layout->addWidget(legend);
  };
  make(energy_, "energy", "[J]", {kEnergyNames[0], kEnergyNames[1], kEnergyNames[2], kEnergyNames[3]});
  QStringList pts;
  for (const TrackedPoint& p : scene.output.points) pts << QString("z of %1").arg(QString::fromStdString(p.name));
  make(points_, "tracked points", "z [m]", pts);
  if (scene.analysis.dynamic()) make(pull_, "pull", "[N], [J]", {kPullForce, kExternalWork});
  setMinimumWidth(260);
}

void LivePlot::add(Panel& p, int curve, double t, double v) {
  p.data[curve].append(QPointF(t, v));
  if (p.empty) p.lo = p.hi = v;
  p.lo = std::min(p.lo, v);
  p.hi = std::max(p.hi, v);
  p.tMax = std::max(p.tMax, t);
  p.empty = false;
}

void LivePlot::fit(Panel& p) {
  if (p.empty) return;
  const double pad = std::max(1e-12, 0.05 * (p.hi - p.lo) + 1e-9 * std::max(std::abs(p.lo), std::abs(p.hi)));
  p.y->setRange(p.lo - pad, p.hi + pad);
  p.x->setRange(0, std::max(p.tMax, 1e-12));
}

void LivePlot::append(const std::vector<std::shared_ptr<const Snapshot>>& snaps) {
  for (const auto& s : snaps) {
    const EnergyRow& r = s->energy;
    const double terms[4] = {r.kinetic, r.strain, r.gravity, r.total};
    for (int k = 0; k < 4; ++k) add(energy_, k, s->t, terms[k]);
    for (size_t k = 0; k < scene_.output.points.size(); ++k) {
      const TrackedPoint& p = scene_.output.points[k];
      add(points_, static_cast<int>(k), s->t, materialPosition(scene_.model, s->e, p.element, p.xi, p.eta, p.zeta).z());
    }
    if (pull_.chart) {
      add(pull_, 0, s->t, s->pull ? s->pullForce.norm() : 0.0);
      add(pull_, 1, s->t, r.externalWork);
    }
  }
  for (Panel* p : panels()) {
    publish(*p);
    fit(*p);
  }
}

void LivePlot::publish(Panel& p) {
  constexpr qsizetype kMaxPoints = 2000;
  for (size_t c = 0; c < p.data.size(); ++c) {
    QList<QPointF>& d = p.data[c];
    if (d.size() > kMaxPoints) {
      QList<QPointF> kept;
      kept.reserve(d.size() / 2 + 2);
      for (qsizetype i = 0; i < d.size(); i += 2) kept.append(d[i]);
      if (kept.back() != d.back()) kept.append(d.back());
      d.swap(kept);
    }
    p.curves[c]->replace(d);
  }
}

void LivePlot::reset(const std::vector<std::shared_ptr<const Snapshot>>& snaps) {
  for (Panel* p : panels()) {
    for (QLineSeries* s : p->curves) s->clear();
    p->data.assign(p->curves.size(), {});
    p->empty = true;
    p->tMax = 0;
    p->x->setRange(p->x0, p->x1);  // no curve of an old run's scale stays
    p->y->setRange(p->y0, p->y1);
  }
  append(snaps);
}

std::vector<LivePlot::Panel*> LivePlot::panels() {
  std::vector<Panel*> out = {&energy_, &points_};
  if (pull_.chart) out.push_back(&pull_);
  return out;
}

const QLineSeries* LivePlot::series(const QString& name) const {
  const auto it = byName_.find(name);
  return it == byName_.end() ? nullptr : it->second;
}

}  // namespace ancf::ui
