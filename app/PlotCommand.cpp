// `ancf plot CSV --png FILE`: a line chart of every column of a CSV file against its first one
// (render/Plots), for the load–displacement curves of docs/verification.md drawn by scripts.
#include "PlotCommand.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

#include "ArgParse.hpp"
#include "Cli.hpp"
#include "HelpText.hpp"
#include "OutputFolder.hpp"
#include "Plots.hpp"

namespace ancf::cli {

namespace {
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}
}  // namespace

const CommandSpec& plotSpec() {
  static const CommandSpec spec{
      "ancf plot",
      "CSV file",
      "draw a CSV's columns against its first (PNG)",
      {{"--png", "FILE", "The chart to write (PNG, headless).", Use::Required},
       {"--title", "T", "The chart's title."},
       {"--xlabel", "X", "The x axis label (default: the first column's name)."},
       {"--ylabel", "Y", "The y axis label."},
       {"--size", "WxH", "Image size, 64 to 8192 each (default 900x560)."}},
      "Draws every column of DATA.csv (a header row of names, then rows of numbers) against its first column as lines, "
      "and writes the chart as PNG (headless, OSMesa).",
      "",
      "DATA.csv"};
  return spec;
}

int plotCommand(const std::vector<std::string>& a, std::ostream& out, std::ostream& err) {
  ParsedArgs p;
  if (!parseArgs(plotSpec(), a, 1, p, err)) return Usage;
  const std::string data = p.positionals.empty() ? "" : p.positionals[0], png = p.value("--png"),
                    title = p.value("--title"), xlabel = p.value("--xlabel"), ylabel = p.value("--ylabel");
  int width = 900, height = 560;
  if (p.has("--size")) {
    std::vector<double> wh;
    if (!(parseNumbers(p.value("--size"), 'x', 2, wh) && wh[0] >= 64 && wh[1] >= 64 && wh[0] <= 8192 && wh[1] <= 8192)) {
      err << "ancf plot: --size expects WxH, 64 to 8192 each, not \"" << p.value("--size") << "\"\n";
      return Usage;
    }
    width = static_cast<int>(wh[0]), height = static_cast<int>(wh[1]);
  }
  if (data.empty() || png.empty()) {
    err << "ancf plot: give the CSV file and --png FILE\n" << commandHelp(plotSpec());
    return Usage;
  }
  refuseOverwritingInputs(png, {{"data", data}});
  std::ifstream f(data);
  if (!f) {
    err << "ancf plot: cannot read " << data << "\n";
    return Internal;
  }
  std::string line;
  auto nextLine = [&] {  // a CRLF line end is a line end (issue 23, item 17)
    if (!std::getline(f, line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  if (!nextLine()) {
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
  while (nextLine()) {
    ++row;
    if (line.empty()) continue;
    const std::vector<std::string> cells = splitCsv(line);
    std::vector<double> v(cells.size());
    if (cells.size() != names.size()) {
      err << "ancf plot: " << data << " line " << row << ": " << cells.size() << " values, expected " << names.size()
          << "\n";
      return BadScene;
    }
    for (size_t k = 0; k < cells.size(); ++k)
      if (!parseNumber(cells[k], v[k])) {
        err << "ancf plot: " << data << " line " << row << ", column " << names[k] << ": \"" << cells[k]
            << "\" is not a finite number\n";
        return BadScene;
      }
    x.push_back(v[0]);
    for (size_t k = 1; k < v.size(); ++k) series[k - 1].y.push_back(v[k]);
  }
  if (x.size() < 2) {
    err << "ancf plot: " << data << " needs two rows of numbers at least\n";
    return BadScene;
  }
  try {
    render::linePlot(png, "", title, xlabel.empty() ? names[0] : xlabel, ylabel, names[0], x, series, width, height);
  } catch (const render::UnplottableData& e) {  // refused, not an empty chart (issue 23, item 18)
    err << "ancf plot: " << data << ": " << e.what() << "; nothing written\n";
    return BadScene;
  }
  out << png << "\n";
  return Ok;
}

}  // namespace ancf::cli
