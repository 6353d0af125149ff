// pulls.csv (PullsCsv.hpp): write with 17 significant digits, read back exactly.
#include "PullsCsv.hpp"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "AtomicFile.hpp"
#include "Errors.hpp"
#include "Format.hpp"

namespace ancf {

const char* const kPullsCsvHeader = "t,event,element,xi,eta,target_x,target_y,target_z,k,c";
const char* const kEditsCsvHeader = "t,edit,value_1,value_2,value_3";

void writePullsCsv(const std::string& path, const std::vector<PullEvent>& events) {
  std::string text = std::string(kPullsCsvHeader) + "\n";
  for (const PullEvent& ev : events) {
    const PullLoad& p = ev.pull;
    text += formatNumber(ev.t, 17) + "," + nameOf(kPullEventKinds, ev.kind) + "," + std::to_string(p.element);
    for (double v : {p.xi, p.eta, p.target.x(), p.target.y(), p.target.z(), p.stiffness, p.damping})
      text += "," + formatNumber(v, 17);
    text += "\n";
  }
  writeFileAtomically(path, text);
}

namespace {

double numberCell(const std::string& cell, const std::string& where) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || end != cell.c_str() + cell.size() || errno == ERANGE)
    throw SceneError(where + ": \"" + cell + "\" is not a number");
  return v;
}

/// Calls row(where, cells) for every non-empty line after the header of a file of `columns`
/// columns (what: "pulls", "edits" in the messages).
template <class Row>
void readCsvRows(const std::string& path, const char* header, size_t columns, const char* what, Row&& row) {
  std::ifstream f(path);
  if (!f) throw SceneError(path + ": cannot open the " + what + " file");
  std::string line;
  if (!std::getline(f, line) || line != header)
    throw SceneError(path + ":1: expected the header \"" + std::string(header) + "\"");
  for (int n = 2; std::getline(f, line); ++n) {
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(n);
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (cells.size() != columns)
      throw SceneError(where + ": expected " + std::to_string(columns) + " values, got " + std::to_string(cells.size()));
    row(where, cells);
  }
}

}  // namespace

std::vector<PullEvent> readPullsCsv(const std::string& path) {
  std::vector<PullEvent> events;
  readCsvRows(path, kPullsCsvHeader, 10, "pulls", [&](const std::string& where, const std::vector<std::string>& cells) {
    PullEvent ev;
    ev.t = numberCell(cells[0], where);
    const std::optional<PullEvent::Kind> kind = findValue(kPullEventKinds, cells[1]);
    if (!kind) throw SceneError(where + ": unknown event \"" + cells[1] + "\" (start, move or release)");
    ev.kind = *kind;
    const double el = numberCell(cells[2], where);
    if (el != static_cast<int>(el)) throw SceneError(where + ": the element must be a whole number");
    PullLoad& p = ev.pull;
    p.element = static_cast<int>(el);
    p.xi = numberCell(cells[3], where);
    p.eta = numberCell(cells[4], where);
    p.target = {numberCell(cells[5], where), numberCell(cells[6], where), numberCell(cells[7], where)};
    p.stiffness = numberCell(cells[8], where);
    p.damping = numberCell(cells[9], where);
    if (!events.empty() && ev.t < events.back().t)
      throw SceneError(where + ": t = " + cells[0] + " comes before the row above: events must be in time order");
    events.push_back(ev);
  });
  return events;
}

void writeEditsCsv(const std::string& path, const std::vector<LiveEdit>& edits) {
  std::string text = std::string(kEditsCsvHeader) + "\n";
  for (const LiveEdit& e : edits) {
    text += formatNumber(e.t, 17) + "," + nameOf(kLiveEditKinds, e.kind);
    for (double v : editValues(e)) text += "," + formatNumber(v, 17);
    text += "\n";
  }
  writeFileAtomically(path, text);
}

std::vector<LiveEdit> readEditsCsv(const std::string& path) {
  std::vector<LiveEdit> edits;
  readCsvRows(path, kEditsCsvHeader, 5, "edits", [&](const std::string& where, const std::vector<std::string>& cells) {
    const double t = numberCell(cells[0], where);
    const std::optional<LiveEdit::Kind> kind = findValue(kLiveEditKinds, cells[1]);
    if (!kind) throw SceneError(where + ": unknown edit \"" + cells[1] + "\" (gravity, load_scale or damping)");
    if (!edits.empty() && t < edits.back().t)
      throw SceneError(where + ": t = " + cells[0] + " comes before the row above: edits must be in time order");
    edits.push_back(editFromValues(
        t, *kind, {numberCell(cells[2], where), numberCell(cells[3], where), numberCell(cells[4], where)}));
  });
  return edits;
}

void PullsOutput::finished(const Simulation& sim, const RunSummary&) {
  if (!sim.pulls().events.empty()) writePullsCsv(dir_ + "/pulls.csv", sim.pulls().events);
  if (!sim.edits().events.empty()) writeEditsCsv(dir_ + "/edits.csv", sim.edits().events);
}

}  // namespace ancf
