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

#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "OsMesaWindow.hpp"
#include "AtomicFile.hpp"
#include "ShapeFunctions.hpp"

namespace ancf::render {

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
  writeFileAtomically(csvPath, csv.str());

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
  auto chart = vtkSmartPointer<vtkChartXY>::New();
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(16);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(xLabel);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(yLabel);
  chart->SetShowLegend(series.size() > 1);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  const unsigned char colors[9][3] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {255, 127, 14}, {148, 103, 189},
                                      {140, 86, 75}, {227, 119, 194}, {127, 127, 127}, {23, 190, 207}};
  for (size_t k = 0; k < series.size(); ++k) {
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, static_cast<vtkIdType>(k + 1));
    line->SetColor(colors[k % 9][0], colors[k % 9][1], colors[k % 9][2], 255);
    line->SetWidth(2.0);
  }
  auto actor = vtkSmartPointer<vtkContextActor>::New();
  actor->GetScene()->AddItem(chart);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(1, 1, 1);
  renderer->AddActor(actor);
  win.window()->AddRenderer(renderer);
  Frame f;
  win.renderInto(f);
  writePng(f, pngPath);
}

Profile profileAlong(const Model& m, const VecX& e, const std::vector<int>& elements, const std::string& along,
                     double at, int samples) {
  if (along != "xi" && along != "eta") throw std::invalid_argument("a profile runs along \"xi\" or \"eta\"");
  if (elements.empty()) throw std::invalid_argument("a profile needs at least one element");
  Profile p;
  const char* vn[3] = {"r_x", "r_y", "r_z"};
  const char* cn[3] = {"x", "y", "z"};
  for (int q = 0; q < 3; ++q)
    for (int c = 0; c < 3; ++c) p.gradients.push_back({std::string(vn[q]) + "_" + cn[c], {}});
  for (const char* n : {"norm_rx", "norm_ry", "norm_rz", "rx_dot_ry", "ry_dot_rz", "rx_dot_rz"}) p.normsAndDots.push_back({n, {}});
  for (const char* n : {"E", "F", "G"}) p.fundamentalForm.push_back({n, {}});
  double s0 = 0;
  for (size_t k = 0; k < elements.size(); ++k) {
    const int element = elements[k];
    if (element < 0 || element >= m.mesh.elementCount()) throw std::invalid_argument("no element " + std::to_string(element));
    const Mat3x16 E = m.mesh.gather(element, e);
    const ElementSize& size = m.mesh.elements[element].size;
    const double length = along == "xi" ? size.a : size.b;
    for (int i = k == 0 ? 0 : 1; i < samples; ++i) {  // shared nodes once
      const double u = double(i) / (samples - 1);
      const double xi = along == "xi" ? u : at, eta = along == "xi" ? at : u;
      const FundamentalForm f = fundamentalForm(size, E, xi, eta);
      p.s.push_back(s0 + u * length);
      const Vec3 g[3] = {f.rx, f.ry, f.rz};
      for (int q = 0; q < 3; ++q)
        for (int c = 0; c < 3; ++c) p.gradients[3 * q + c].y.push_back(g[q][c]);
      const double nd[6] = {f.rx.norm(), f.ry.norm(), f.rz.norm(), f.rx.dot(f.ry), f.ry.dot(f.rz), f.rx.dot(f.rz)};
      for (int j = 0; j < 6; ++j) p.normsAndDots[j].y.push_back(nd[j]);
      p.fundamentalForm[0].y.push_back(f.E);
      p.fundamentalForm[1].y.push_back(f.F);
      p.fundamentalForm[2].y.push_back(f.G);
    }
    s0 += length;
  }
  return p;
}

}  // namespace ancf::render
