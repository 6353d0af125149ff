// `ancf plot CSV --png FILE`: a line chart of every column of a CSV file against its first one
// (render/Plots), for the load–displacement curves of docs/verification.md drawn by scripts.
#include "PlotCommand.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

#include "ArgParse.hpp"
#include "Cli.hpp"
#include "Plots.hpp"

namespace ancf::cli {

const char* kPlotHelp =
    "usage: ancf plot DATA.csv --png FILE [--title T] [--xlabel X] [--ylabel Y] [--size WxH]\n"
    "\n"
    "Draws every column of DATA.csv (a header row of names, then rows of numbers) against its\n"
    "first column as lines, and writes the chart as PNG (headless, OSMesa).\n";

namespace {
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}
}  // namespace

int plotCommand(const std::vector<std::string>& a, std::ostream& out, std::ostream& err) {
  std::string data, png, title, xlabel, ylabel;
  int width = 900, height = 560;
  for (size_t i = 1; i < a.size(); ++i) {
    auto value = [&](std::string& v) {
      if (!isValueAt(a, i + 1)) return false;
      v = a[++i];
      return true;
    };
    std::string size;
    const std::string& o = a[i];
    bool ok = true;
    if (o == "--png") ok = value(png);
    else if (o == "--title") ok = value(title);
    else if (o == "--xlabel") ok = value(xlabel);
    else if (o == "--ylabel") ok = value(ylabel);
    else if (o == "--size") {
      std::vector<double> wh;
      ok = value(size) && parseNumbers(size, 'x', 2, wh) && wh[0] >= 64 && wh[1] >= 64 && wh[0] <= 8192 && wh[1] <= 8192;
      if (ok) width = static_cast<int>(wh[0]), height = static_cast<int>(wh[1]);
    } else if (!o.empty() && o[0] != '-' && data.empty()) data = o;
    else ok = false;
    if (!ok) {
      err << "ancf plot: bad or incomplete option \"" << o << "\"\n" << kPlotHelp;
      return Usage;
    }
  }
  if (data.empty() || png.empty()) {
    err << "ancf plot: give the CSV file and --png FILE\n" << kPlotHelp;
    return Usage;
  }
  std::ifstream f(data);
  if (!f) {
    err << "ancf plot: cannot read " << data << "\n";
    return Internal;
  }
  std::string line;
  if (!std::getline(f, line)) {
    err << "ancf plot: " << data << " is empty\n";
    return BadScene;
  }
  const std::vector<std::string> names = splitCsv(line);
  if (names.size() < 2) {
    err << "ancf plot: " << data << " needs two columns at least\n";
    return BadScene;
  }
  std::vector<double> x;
  std::vector<Series> series;
  for (size_t k = 1; k < names.size(); ++k) series.push_back({names[k], {}});
  int row = 1;
  while (std::getline(f, line)) {
    ++row;
    if (line.empty()) continue;
    const std::vector<std::string> cells = splitCsv(line);
    std::vector<double> v(cells.size());
    bool ok = cells.size() == names.size();
    for (size_t k = 0; ok && k < cells.size(); ++k) ok = parseNumber(cells[k], v[k]);
    if (!ok) {
      err << "ancf plot: " << data << " line " << row << ": expected " << names.size() << " finite numbers\n";
      return BadScene;
    }
    x.push_back(v[0]);
    for (size_t k = 1; k < v.size(); ++k) series[k - 1].y.push_back(v[k]);
  }
  if (x.size() < 2) {
    err << "ancf plot: " << data << " needs two rows of numbers at least\n";
    return BadScene;
  }
  render::linePlot(png, "", title, xlabel.empty() ? names[0] : xlabel, ylabel, names[0], x, series, width, height);
  out << png << "\n";
  return Ok;
}

}  // namespace ancf::cli
