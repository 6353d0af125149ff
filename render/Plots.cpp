#include "Plots.hpp"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkPen.h>
#include <vtkPlot.h>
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

/// A chart with its title, axis titles and legend placed (top right).
vtkSmartPointer<vtkChartXY> titledChart(const std::string& title, const std::string& xLabel, const std::string& yLabel) {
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

void scatterPlotLogLog(const std::string& pngPath, const std::string& title, const std::string& xLabel,
                       const std::string& yLabel, const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& frontX, const std::vector<double>& frontY, int width, int height) {
  auto table = [](const std::vector<double>& xs, const std::vector<double>& ys, const char* yName) {
    auto t = vtkSmartPointer<vtkTable>::New();
    auto xa = vtkSmartPointer<vtkDoubleArray>::New();
    xa->SetName("x");
    auto ya = vtkSmartPointer<vtkDoubleArray>::New();
    ya->SetName(yName);
    for (size_t i = 0; i < xs.size() && i < ys.size(); ++i)
      if (std::isfinite(xs[i]) && std::isfinite(ys[i]) && xs[i] > 0 && ys[i] > 0)
        xa->InsertNextValue(xs[i]), ya->InsertNextValue(ys[i]);
    t->AddColumn(xa);
    t->AddColumn(ya);
    return t;
  };
  OsMesaWindow win(width, height);
  auto chart = titledChart(title, xLabel, yLabel);
  chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(true);
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(true);
  chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::AUTO);
  chart->SetShowLegend(true);
  auto all = table(x, y, "cases");
  auto front = table(frontX, frontY, "Pareto front");
  if (all->GetNumberOfRows() > 0) {
    vtkPlot* pts = chart->AddPlot(vtkChart::POINTS);
    pts->SetInputData(all, 0, 1);
    pts->SetColor(31, 119, 180, 255);
    pts->SetWidth(6.0);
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
