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

}  // namespace

std::vector<PullEvent> readPullsCsv(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw SceneError(path + ": cannot open the pulls file");
  std::string line;
  if (!std::getline(f, line) || line != kPullsCsvHeader)
    throw SceneError(path + ":1: expected the header \"" + std::string(kPullsCsvHeader) + "\"");
  std::vector<PullEvent> events;
  for (int row = 2; std::getline(f, line); ++row) {
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(row);
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (cells.size() != 10) throw SceneError(where + ": expected 10 values, got " + std::to_string(cells.size()));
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
  }
  return events;
}

void PullsOutput::finished(const Simulation& sim, const RunSummary&) {
  if (!sim.pulls().events.empty()) writePullsCsv(dir_ + "/pulls.csv", sim.pulls().events);
}

}  // namespace ancf
