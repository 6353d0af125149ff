#include "Plots.hpp"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkPen.h>
#include <vtkContext2D.h>
#include <vtkObjectFactory.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkStringArray.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "OsMesaWindow.hpp"
#include "AtomicFile.hpp"
#include "Format.hpp"
#include "ShapeFunctions.hpp"

namespace ancf::render {

namespace {

/// Points with a text label beside each: vtkPlotPoints draws the marks, and here its indexed
/// labels (one per row of its table) are drawn at the points, in the plot's coordinates (log10
/// of the value on a log axis, as vtkPlotPoints places its marks).
class LabelledPoints : public vtkPlotPoints {
 public:
  static LabelledPoints* New();
  vtkTypeMacro(LabelledPoints, vtkPlotPoints)  // no ";": -Wpedantic calls it an extra one
      bool Paint(vtkContext2D* painter) override {
    if (!vtkPlotPoints::Paint(painter)) return false;
    vtkStringArray* labels = GetIndexedLabels();
    vtkTable* t = GetInput();
    if (!labels || !t || t->GetNumberOfColumns() < 2) return true;
    const bool logX = GetXAxis() && GetXAxis()->GetLogScaleActive();
    const bool logY = GetYAxis() && GetYAxis()->GetLogScaleActive();
    vtkTextProperty* text = painter->GetTextProp();
    text->SetFontSize(12);
    text->SetColor(0.15, 0.15, 0.15);
    // Beside the point, on the side where the plot has room: left of points in its right half,
    // below points in its top fifth.
    const double xMid = 0.5 * (GetXAxis()->GetMinimum() + GetXAxis()->GetMaximum());
    const double yHigh = GetYAxis()->GetMinimum() + 0.8 * (GetYAxis()->GetMaximum() - GetYAxis()->GetMinimum());
    for (vtkIdType i = 0; i < t->GetNumberOfRows() && i < labels->GetNumberOfValues(); ++i) {
      if (labels->GetValue(i).empty()) continue;
      const double x = t->GetValue(i, 0).ToDouble(), y = t->GetValue(i, 1).ToDouble();
      const double px = logX ? std::log10(x) : x, py = logY ? std::log10(y) : y;
      const bool left = px > xMid, below = py > yHigh;
      if (left) text->SetJustificationToRight();
      else text->SetJustificationToLeft();
      if (below) text->SetVerticalJustificationToTop();
      else text->SetVerticalJustificationToBottom();
      const std::string pad = "  ";
      painter->DrawString(static_cast<float>(px), static_cast<float>(py),
                          left ? labels->GetValue(i) + pad : pad + labels->GetValue(i));
    }
    return true;
  }

 protected:
  LabelledPoints() = default;
};
vtkStandardNewMacro(LabelledPoints)  // no ";" (a function definition)

    /// A chart with its title, axis titles and legend placed (top right).
    vtkSmartPointer<vtkChartXY> titledChart(const std::string& title, const std::string& xLabel,
                                            const std::string& yLabel) {
  auto chart = vtkSmartPointer<vtkChartXY>::New();
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(16);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(xLabel);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(yLabel);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  return chart;
}

/// Render the chart on white into the window and write it as PNG. Log axes need a first pass
/// to lay the chart out before a second draws the plots in it (layoutPass).
void writeChart(OsMesaWindow& win, vtkChartXY* chart, const std::string& pngPath, bool layoutPass) {
  auto actor = vtkSmartPointer<vtkContextActor>::New();
  actor->GetScene()->AddItem(chart);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(1, 1, 1);
  renderer->AddActor(actor);
  win.window()->AddRenderer(renderer);
  Frame f;
  win.renderInto(f);
  if (layoutPass) {
    chart->RecalculateBounds();
    win.renderInto(f);
  }
  writePng(f, pngPath);
}

/// Throws UnplottableData where the values (one axis) are not finite or span past kLargestSpan.
void requirePlottable(const std::vector<double>& v, const std::string& what) {
  constexpr double kLargestSpan = 1e300;  // the chart's scale (pixels per unit) stays a normal double
  double lo = 0, hi = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]))
      throw UnplottableData("the values of " + what + " include one that is not finite (row " + std::to_string(i + 1) +
                            ")");
    lo = i ? std::min(lo, v[i]) : v[i];
    hi = i ? std::max(hi, v[i]) : v[i];
  }
  if (!(std::abs(lo) <= kLargestSpan && std::abs(hi) <= kLargestSpan && hi - lo <= kLargestSpan))
    throw UnplottableData("the values of " + what + " span " + formatNumber(lo) + " to " + formatNumber(hi) +
                          ", more than a chart can show (values within +-1e300)");
}

}  // namespace

void linePlot(const std::string& pngPath, const std::string& csvPath, const std::string& title,
              const std::string& xLabel, const std::string& yLabel, const std::string& xName,
              const std::vector<double>& x, const std::vector<Series>& series, int width, int height) {
  for (const Series& s : series)
    if (s.y.size() != x.size()) throw std::invalid_argument("plot series \"" + s.name + "\" has the wrong length");
  // CSV first: the numbers behind the picture.
  std::ostringstream csv;
  csv << xName;
  for (const Series& s : series) csv << "," << s.name;
  csv << "\n" << std::setprecision(17);
  for (size_t i = 0; i < x.size(); ++i) {
    csv << x[i];
    for (const Series& s : series) csv << "," << s.y[i];
    csv << "\n";
  }
  if (!csvPath.empty()) writeFileAtomically(csvPath, csv.str());
  requirePlottable(x, xName);
  std::vector<double> ys;
  for (const Series& s : series) ys.insert(ys.end(), s.y.begin(), s.y.end());
  requirePlottable(ys, series.size() == 1 ? series[0].name : std::string("the plotted series"));

  OsMesaWindow win(width, height);
  auto table = vtkSmartPointer<vtkTable>::New();
  auto xa = vtkSmartPointer<vtkDoubleArray>::New();
  xa->SetName(xName.c_str());
  table->AddColumn(xa);
  for (const Series& s : series) {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(s.name.c_str());
    table->AddColumn(a);
  }
  table->SetNumberOfRows(static_cast<vtkIdType>(x.size()));
  for (size_t i = 0; i < x.size(); ++i) {
    table->SetValue(i, 0, x[i]);
    for (size_t k = 0; k < series.size(); ++k) table->SetValue(i, k + 1, series[k].y[i]);
  }
  auto chart = titledChart(title, xLabel, yLabel);
  chart->SetShowLegend(series.size() > 1);
  const unsigned char colors[9][3] = {{31, 119, 180}, {214, 39, 40},   {44, 160, 44},   {255, 127, 14}, {148, 103, 189},
                                      {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {23, 190, 207}};
  for (size_t k = 0; k < series.size(); ++k) {
    vtkPlot* line = chart->AddPlot(x.size() < 2 ? vtkChart::POINTS : vtkChart::LINE);  // a line needs two
    line->SetInputData(table, 0, static_cast<vtkIdType>(k + 1));
    line->SetColor(colors[k % 9][0], colors[k % 9][1], colors[k % 9][2], 255);
    line->SetWidth(x.size() < 2 ? 6.0 : 2.0);
  }
  writeChart(win, chart, pngPath, false);
}

std::vector<double> logAxisTicks(double lo, double hi) {
  if (!(lo > 0) || !(hi >= lo) || !std::isfinite(hi)) return {};
  const double a = lo * (1 - 1e-9), b = hi * (1 + 1e-9);
  const int e0 = static_cast<int>(std::floor(std::log10(lo))), e1 = static_cast<int>(std::ceil(std::log10(hi)));
  const std::vector<std::vector<int>> digits = {{1}, {1, 2, 5}, {1, 2, 3, 4, 5, 6, 7, 8, 9}};
  for (const std::vector<int>& ds : digits) {
    std::vector<double> ticks;
    for (int e = e0; e <= e1; ++e)
      for (const int d : ds) {
        const double v = d * std::pow(10.0, e);
        if (v >= a && v <= b) ticks.push_back(v);
      }
    if (ticks.size() >= 4) return ticks;
  }
  // A narrow range: round values evenly spaced, the largest round step that puts four or more in it.
  const double raw = (hi - lo) / 4 * (1 + 1e-9), decade = std::pow(10.0, std::floor(std::log10(raw > 0 ? raw : hi)));
  const double step = raw >= 5 * decade ? 5 * decade : raw >= 2 * decade ? 2 * decade : decade;
  std::vector<double> ticks;
  for (double k = std::ceil(a / step); k * step <= b; ++k) ticks.push_back(k * step);
  return ticks;
}

void scatterPlotLogLog(const std::string& pngPath, const std::string& title, const std::string& xLabel,
                       const std::string& yLabel, const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& frontX, const std::vector<double>& frontY,
                       const std::vector<std::string>& labels, int width, int height) {
  auto shown = [](double u, double v) { return std::isfinite(u) && std::isfinite(v) && u > 0 && v > 0; };
  auto table = [&](const std::vector<double>& xs, const std::vector<double>& ys, const char* yName) {
    auto t = vtkSmartPointer<vtkTable>::New();
    auto xa = vtkSmartPointer<vtkDoubleArray>::New();
    xa->SetName("x");
    auto ya = vtkSmartPointer<vtkDoubleArray>::New();
    ya->SetName(yName);
    for (size_t i = 0; i < xs.size() && i < ys.size(); ++i)
      if (shown(xs[i], ys[i])) xa->InsertNextValue(xs[i]), ya->InsertNextValue(ys[i]);
    t->AddColumn(xa);
    t->AddColumn(ya);
    return t;
  };
  OsMesaWindow win(width, height);
  auto chart = titledChart(title, xLabel, yLabel);
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  bottom->SetLogScale(true);
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(true);
  bottom->SetBehavior(vtkAxis::AUTO);
  chart->SetShowLegend(true);
  auto all = table(x, y, "cases");
  auto front = table(frontX, frontY, "Pareto front");
  if (all->GetNumberOfRows() > 0) {
    auto pts = vtkSmartPointer<LabelledPoints>::New();
    chart->AddPlot(pts);
    pts->SetInputData(all, 0, 1);
    pts->SetColor(31, 119, 180, 255);
    pts->SetWidth(6.0);
    if (!labels.empty()) {
      auto names = vtkSmartPointer<vtkStringArray>::New();
      for (size_t i = 0; i < x.size() && i < y.size(); ++i)
        if (shown(x[i], y[i])) names->InsertNextValue(i < labels.size() ? labels[i] : std::string());
      pts->SetIndexedLabels(names);
    }
    // Ranges a little wider than the points' (room for the marks and labels at the edges); the
    // time axis ticked enough to read it.
    auto padded = [&](vtkAxis* axis, int column, double least) {
      double lo = 1e300, hi = 0;
      for (vtkIdType i = 0; i < all->GetNumberOfRows(); ++i)
        lo = std::min(lo, all->GetValue(i, column).ToDouble()), hi = std::max(hi, all->GetValue(i, column).ToDouble());
      const double pad = std::max(least, std::pow(hi / lo, 0.08));
      axis->SetBehavior(vtkAxis::FIXED);
      axis->SetUnscaledRange(lo / pad, hi * pad);
      return std::pair<double, double>{lo / pad, hi * pad};
    };
    const auto [lo, hi] = padded(bottom, 0, 1.15);
    padded(chart->GetAxis(vtkAxis::LEFT), 1, 1.5);
    auto positions = vtkSmartPointer<vtkDoubleArray>::New();
    auto tickLabels = vtkSmartPointer<vtkStringArray>::New();
    for (const double v : logAxisTicks(lo, hi)) {
      positions->InsertNextValue(std::log10(v));  // a log axis places its ticks by exponent
      std::ostringstream o;
      o << v;
      tickLabels->InsertNextValue(o.str());
    }
    bottom->SetCustomTickPositions(positions, tickLabels);
  }
  if (front->GetNumberOfRows() > 1) {  // a line through one point is none (VTK: "<2 points")
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(front, 0, 1);
    line->SetColor(214, 39, 40, 255);
    line->SetWidth(2.0);
  }
  writeChart(win, chart, pngPath, true);
}

}  // namespace ancf::render
