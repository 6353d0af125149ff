#include "Checkpoint.hpp"

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "AtomicFile.hpp"
#include "BoundedRead.hpp"

namespace ancf {

namespace {

constexpr const char* kFormat = "ancf-checkpoint";
constexpr int kVersion = 1;
/// The largest checkpoint read [bytes]: 4 GiB (a 512 x 512 grid's state is about 1 GiB).
constexpr std::size_t kCheckpointFileLimit = std::size_t(4) << 30;

/// The largest count of steps, rows or iterations a checkpoint may hold: 2^53.
constexpr long kCountLimit = 1L << 53;

Json vec(const VecX& v) { return Json(std::vector<double>(v.data(), v.data() + v.size())); }

/// Reads entries of j, remembering the JSON path for the message of a missing or bad one.
class Reader {
 public:
  Reader(const Json& j, std::string path) : j_(j), path_(std::move(path)) {}
  const Json& at(const std::string& key) const {
    if (!j_.is_object() || !j_.contains(key)) throw SceneError(where(key) + ": missing");
    return j_[key];
  }
  bool has(const std::string& key) const { return j_.is_object() && j_.contains(key) && !j_[key].is_null(); }
  double number(const std::string& key) const {
    const Json& v = at(key);
    if (!v.is_number()) throw SceneError(where(key) + ": expected a number");
    return v.get<double>();
  }
  long integer(const std::string& key) const {
    const Json& v = at(key);
    if (!v.is_number_integer()) throw SceneError(where(key) + ": expected an integer");
    return v.get<long>();
  }
  /// A count of a run (steps, rows, resumes): a whole number from 0 to limit, so that the
  /// next one does not overflow (the default: 2^53, the counts a double holds exactly).
  long count(const std::string& key, long limit = kCountLimit) const {
    const Json& v = at(key);
    if (!v.is_number_integer()) throw SceneError(where(key) + ": expected a whole number");
    const bool inRange = v.is_number_unsigned() ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(limit)
                                                : v.get<std::int64_t>() >= 0 && v.get<std::int64_t>() <= limit;
    if (!inRange)
      throw SceneError(where(key) + ": " + v.dump() + " is outside 0 to " + std::to_string(limit) +
                       ", a count no run reaches (the next one would overflow)");
    return v.get<long>();
  }
  bool boolean(const std::string& key) const {
    const Json& v = at(key);
    if (!v.is_boolean()) throw SceneError(where(key) + ": expected true or false");
    return v.get<bool>();
  }
  std::string string(const std::string& key) const {
    const Json& v = at(key);
    if (!v.is_string()) throw SceneError(where(key) + ": expected a string");
    return v.get<std::string>();
  }
  VecX vector(const std::string& key) const {
    const Json& v = at(key);
    if (!v.is_array()) throw SceneError(where(key) + ": expected an array of numbers");
    VecX x(static_cast<Eigen::Index>(v.size()));
    for (size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_number()) throw SceneError(where(key) + "[" + std::to_string(i) + "]: expected a finite number");
      x[static_cast<Eigen::Index>(i)] = v[i].get<double>();
    }
    return x;
  }
  Reader object(const std::string& key) const {
    const Json& v = at(key);
    if (!v.is_object()) throw SceneError(where(key) + ": expected an object");
    return Reader(v, where(key));
  }
  std::string where(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  const Json& j_;
  std::string path_;
};

Json energyRowToJson(const EnergyRow& r) {
  return {{"t", r.t},
          {"kinetic", r.kinetic},
          {"strain", r.strain},
          {"gravity", r.gravity},
          {"external_work", r.externalWork},
          {"constraint_work", r.constraintWork},
          {"dissipated", r.dissipated},
          {"total", r.total},
          {"error", r.error},
          {"inverted_points", r.invertedPoints}};
}

EnergyRow energyRowFromJson(const Reader& r) {
  EnergyRow e;
  e.t = r.number("t");
  e.kinetic = r.number("kinetic");
  e.strain = r.number("strain");
  e.gravity = r.number("gravity");
  e.externalWork = r.number("external_work");
  e.constraintWork = r.number("constraint_work");
  e.dissipated = r.number("dissipated");
  e.total = r.number("total");
  e.error = r.number("error");
  e.invertedPoints = static_cast<int>(r.integer("inverted_points"));
  return e;
}

RunStatus statusFromName(const std::string& s, const std::string& where) {
  if (const std::optional<RunStatus> k = runStatusFromName(s)) return *k;
  throw SceneError(where + ": unknown status \"" + s + "\"");
}

/// The JSON of a checkpoint; a key given twice in one object is refused with its JSON path
/// (nlohmann would keep the last one silently), as in scenes.
Json parseCheckpointJson(const std::string& text) {
  struct Level {
    bool object;
    std::string path, key;
    std::set<std::string> keys;
    long index = 0;
  };
  std::vector<Level> stack;
  std::string duplicate;
  auto childPath = [&]() -> std::string {
    if (stack.empty()) return "";
    Level& up = stack.back();
    if (up.object) return up.path.empty() ? up.key : up.path + "." + up.key;
    return up.path + "[" + std::to_string(up.index++) + "]";
  };
  auto callback = [&](int, Json::parse_event_t event, Json& parsed) {
    using E = Json::parse_event_t;
    if (event == E::object_start || event == E::array_start) {
      std::string path = childPath();
      stack.push_back({event == E::object_start, std::move(path), "", {}, 0});
    } else if (event == E::object_end || event == E::array_end) {
      if (!stack.empty()) stack.pop_back();
    } else if (event == E::key && !stack.empty()) {
      Level& top = stack.back();
      top.key = parsed.get<std::string>();
      if (!top.keys.insert(top.key).second && duplicate.empty())
        duplicate = top.path.empty() ? top.key : top.path + "." + top.key;
    } else if (event == E::value && !stack.empty() && !stack.back().object) {
      ++stack.back().index;
    }
    return true;
  };
  Json j = Json::parse(text, callback);
  if (!duplicate.empty())
    throw SceneError(duplicate + ": given twice in one object (a checkpoint, like a scene, names each key once)");
  return j;
}

/// The points.csv header of a scene, as CsvOutput writes it.
std::string pointsHeader(const Scene& sc) {
  std::string h = "t";
  for (const TrackedPoint& p : sc.output.points) h += "," + p.name + "_x," + p.name + "_y," + p.name + "_z";
  return h;
}

/// The header and the t of the row-th data row of a CSV file (NaN where it has fewer rows: the
/// file is refused as too short by CsvOutput).
std::pair<std::string, double> headerAndRowTime(const std::string& path, long row) {
  std::ifstream in(path, std::ios::binary);
  std::string header, line;
  if (!std::getline(in, header)) return {"", std::nan("")};
  for (long n = 0; n < row; ++n)
    if (!std::getline(in, line) || in.eof()) return {header, std::nan("")};
  char* end = nullptr;
  const double t = std::strtod(line.c_str(), &end);
  return {header, end != line.c_str() && *end == ',' ? t : std::nan("")};
}

/// Throws SceneError where the checkpoint's counters disagree with its t and its scene: rows,
/// next output and the energy account's last t against the output times up to t (dynamics), the
/// load level within [0, 1] (statics; at most 1 on an arc-length path). A checkpoint edited by hand would otherwise
/// leave a gap in the series, or report a run past its end "completed".
void checkCounters(const Checkpoint& c, const Scene& sc) {
  const RunRecord& g = c.state.record;
  const double t = c.state.solver.t, last = c.state.energy.last.t;
  if (g.status == RunStatus::NotStarted || g.rowsWritten == 0) return;  // restore() starts it over
  const AnalysisSettings& an = sc.analysis;
  const std::string at = " at state.solver.t = " + formatNumber(t, 17);
  const std::string edited = ": the counters disagree (a checkpoint edited by hand?); start the run afresh";
  // (An arc-length path may fall below τ = 0 past a limit point: only its end is bounded.)
  const bool arcLength = an.continuation == StaticSettings::Continuation::ArcLength;
  if (an.kind == AnalysisSettings::Kind::Static && !((t >= 0 || arcLength) && t <= 1 + 1e-12))
    throw SceneError("state.solver.t: the load level " + formatNumber(t, 17) + " is outside " +
                     (arcLength ? "the path's end 1" : "0 to 1") + edited);
  if (!an.dynamic()) return;
  const double I = sc.output.interval, tol = 1e-9 * std::max(I, an.dt) + 1e-12 * std::abs(t);
  const long n = g.nextOutput;
  if (!(double(n - 1) * I <= t + tol && double(n) * I > t - tol))
    throw SceneError("state.solver.t: t = " + formatNumber(t, 17) + " is not before the next output, state.progress." +
                     "next_output = " + std::to_string(n) + " (t = " + formatNumber(double(n) * I, 17) +
                     ", outputs every " + formatNumber(I, 17) + " s)" + edited);
  // A row at t = 0 and at each output time before t, and one more at an end off the output
  // grid (once for the run and for each resume).
  if (g.rowsWritten < n || g.rowsWritten > n + g.resumes + 1)
    throw SceneError("state.progress.rows_written: " + std::to_string(g.rowsWritten) + " rows" + at + ", but " +
                     std::to_string(n) + " outputs are due by then (outputs every " + formatNumber(I, 17) + " s)" +
                     edited);
  if (!(last <= t + tol && last >= double(n - 1) * I - tol))
    throw SceneError("state.energy.last.t: the energy account's last t = " + formatNumber(last, 17) +
                     " is not between the last output (t = " + formatNumber(double(n - 1) * I, 17) + ") and t" + at +
                     edited);
}

}  // namespace

double checkpointIntervalFloor(const Scene& sc) {
  const AnalysisSettings& an = sc.analysis;
  if (an.kind == AnalysisSettings::Kind::Static) return an.steps > 0 ? 1.0 / an.steps : 0;
  if (!an.dynamic()) return 0;
  return an.kind == AnalysisSettings::Kind::Implicit && an.adaptive ? an.dtMin : an.dt;
}

void checkCheckpointInterval(double every, const Scene& sc, const std::string& name) {
  const double floor = checkpointIntervalFloor(sc);
  if (every >= floor * (1 - 1e-12)) return;
  const AnalysisSettings& an = sc.analysis;
  const std::string step = an.kind == AnalysisSettings::Kind::Static ? "load step (1 / analysis.steps = "
                           : an.kind == AnalysisSettings::Kind::Implicit && an.adaptive
                               ? "smallest step (analysis.dt_min = "
                               : "step (analysis.dt = ";
  throw std::invalid_argument(
      name + " " + formatNumber(every, 17) + " is below the run's " + step + formatNumber(floor, 17) +
      "): a run checkpoints at most once per step, and one at every step slows it many times; give at least " +
      formatNumber(floor, 17));
}

void checkCheckpointFiles(const Checkpoint& c, const Scene& sc, const std::string& dir) {
  const RunRecord& g = c.state.record;
  if (g.status == RunStatus::NotStarted || g.rowsWritten == 0) return;
  const auto [header, tPoints] = headerAndRowTime(dir + "/points.csv", g.rowsWritten);
  const std::string expected = pointsHeader(sc);
  if (!header.empty() && header != expected)
    throw SceneError(dir + "/points.csv: its columns are " + header + ", but the checkpoint's scene (scene.output." +
                     "points) writes " + expected + ": these files are not that checkpoint's run");
  const auto [energyHeader, tEnergy] = headerAndRowTime(dir + "/energy.csv", g.rowsWritten);
  (void)energyHeader;
  const double t = c.state.solver.t;
  for (const auto& [name, rowT] : {std::pair{"points.csv", tPoints}, std::pair{"energy.csv", tEnergy}}) {
    if (std::isnan(rowT)) continue;  // too few rows: CsvOutput refuses them
    const double I = sc.analysis.dynamic() ? sc.output.interval : 0;
    const double earliest = I > 0 ? double(g.nextOutput - 1) * I : 0;
    const double tol = 1e-9 * std::max(I, sc.analysis.dt) + 1e-12 * std::abs(t);
    if (!(rowT <= t + tol && rowT >= earliest - tol))
      throw SceneError(dir + "/" + name + ": its row " + std::to_string(g.rowsWritten) + " (the last the checkpoint " +
                       "counts, state.progress.rows_written) is at t = " + formatNumber(rowT, 17) +
                       ", not at the last output before the checkpoint's t = " + formatNumber(t, 17) +
                       ": these files are not that checkpoint's run");
  }
}

Json resolvedSceneJson(const Scene& sc) {
  Json j = sc.json;
  if (sc.analysis.dynamic()) j["output"]["interval"] = sc.output.interval;
  if (sc.analysis.kind == AnalysisSettings::Kind::Implicit) {
    j["analysis"]["dt_min"] = sc.analysis.dtMin;
    j["analysis"]["dt_max"] = sc.analysis.dtMax;
  }
  return j;
}

namespace {

Json pullLoadToJson(const PullLoad& p) {
  return {{"element", p.element}, {"xi", p.xi},
          {"eta", p.eta},         {"target", {p.target.x(), p.target.y(), p.target.z()}},
          {"k", p.stiffness},     {"c", p.damping}};
}

PullLoad pullLoadFromJson(const Reader& r) {
  PullLoad p;
  p.element = static_cast<int>(r.integer("element"));
  p.xi = r.number("xi");
  p.eta = r.number("eta");
  const VecX x = r.vector("target");
  if (x.size() != 3) throw SceneError(r.where("target") + ": expected 3 numbers [m]");
  p.target = x;
  p.stiffness = r.number("k");
  p.damping = r.number("c");
  return p;
}

/// The pulls of a run (solve/Pull.hpp): every event, how many applied, the one acting.
Json pullsToJson(const PullRecord& r) {
  Json events = Json::array();
  for (const PullEvent& ev : r.events) {
    Json j = pullLoadToJson(ev.pull);
    j["t"] = ev.t;
    j["event"] = nameOf(kPullEventKinds, ev.kind);
    events.push_back(j);
  }
  Json out = {{"events", events}, {"applied", r.applied}};
  if (r.active) out["active"] = pullLoadToJson(*r.active);
  return out;
}

PullRecord pullsFromJson(const Reader& r) {
  PullRecord out;
  const Json& evs = r.at("events");
  if (!evs.is_array()) throw SceneError(r.where("events") + ": expected an array of pull events");
  for (size_t i = 0; i < evs.size(); ++i) {
    const Reader e(evs[i], r.where("events") + "[" + std::to_string(i) + "]");
    PullEvent ev;
    ev.pull = pullLoadFromJson(e);
    ev.t = e.number("t");
    const std::optional<PullEvent::Kind> kind = findValue(kPullEventKinds, e.string("event"));
    if (!kind) throw SceneError(e.where("event") + ": expected start, move or release");
    ev.kind = *kind;
    out.events.push_back(ev);
  }
  out.applied = r.count("applied", static_cast<long>(out.events.size()));
  if (r.has("active")) out.active = pullLoadFromJson(r.object("active"));
  return out;
}

/// The live edits of a run (run/LiveEdits.hpp): every edit (its three numbers) and how many applied.
Json editsToJson(const EditRecord& r) {
  Json events = Json::array();
  for (const LiveEdit& e : r.events) {
    const std::array<double, 3> v = editValues(e);
    events.push_back({{"t", e.t}, {"edit", nameOf(kLiveEditKinds, e.kind)}, {"values", {v[0], v[1], v[2]}}});
  }
  return {{"events", events}, {"applied", r.applied}};
}

EditRecord editsFromJson(const Reader& r) {
  EditRecord out;
  const Json& evs = r.at("events");
  if (!evs.is_array()) throw SceneError(r.where("events") + ": expected an array of live edits");
  for (size_t i = 0; i < evs.size(); ++i) {
    const Reader e(evs[i], r.where("events") + "[" + std::to_string(i) + "]");
    const std::optional<LiveEdit::Kind> kind = findValue(kLiveEditKinds, e.string("edit"));
    if (!kind) throw SceneError(e.where("edit") + ": expected gravity, load_scale or damping");
    const VecX v = e.vector("values");
    if (v.size() != 3) throw SceneError(e.where("values") + ": expected 3 numbers");
    out.events.push_back(editFromValues(e.number("t"), *kind, {v[0], v[1], v[2]}));
  }
  out.applied = r.count("applied", static_cast<long>(out.events.size()));
  return out;
}

}  // namespace

Json runStateToJson(const RunState& s) {
  const State& x = s.solver;
  Json solver = {{"t", x.t}, {"e", vec(x.e)}, {"v", vec(x.v)}, {"a", vec(x.a)}, {"residual", vec(x.residual)}};
  if (x.newtonMatrix.valid)
    solver["newton_matrix"] = {{"t", x.newtonMatrix.t}, {"h", x.newtonMatrix.h}, {"e", vec(x.newtonMatrix.e)}};
  if (x.loadStepping.step > 0)
    solver["load_stepping"] = {{"step", x.loadStepping.step},
                               {"previous_level", x.loadStepping.previousLevel},
                               {"previous", vec(x.loadStepping.previous)}};
  const MultibodyState& b = x.bodies;
  if (b.q.size() > 0 || b.lambda.size() > 0)
    solver["bodies"] = {
        {"q", vec(b.q)}, {"v", vec(b.v)}, {"a", vec(b.a)}, {"residual", vec(b.residual)}, {"lambda", vec(b.lambda)}};
  const EnergyAccount::Memory& m = s.energy;
  Json energy = {{"started", m.started},
                 {"e_previous", vec(m.ePrevious)},
                 {"work_force_previous", vec(m.workForcePrevious)},
                 {"reaction_previous", vec(m.reactionPrevious)},
                 {"t_previous", m.tPrevious},
                 {"damping_power_previous", m.dampingPowerPrevious},
                 {"external_work", m.externalWork},
                 {"constraint_work", m.constraintWork},
                 {"dissipated", m.dissipated},
                 {"total0", m.total0},
                 {"gravity0", m.gravity0},
                 {"scale", m.scale},
                 {"last", energyRowToJson(m.last)}};
  if (m.qPrevious.size() > 0 || m.linkForcePrevious.size() > 0)
    energy["bodies"] = {{"q_previous", vec(m.qPrevious)},
                        {"gravity_previous", vec(m.bodyGravityPrevious)},
                        {"link_force_previous", vec(m.linkForcePrevious)}};
  const RunRecord& p = s.record;
  Json progress = {{"status", runStatusName(p.status)},
                   {"steps", p.steps},
                   {"rejected_steps", p.rejectedSteps},
                   {"newton_iterations", p.newtonIterations},
                   {"tangent_evaluations", p.tangentEvaluations},
                   {"rows_written", p.rowsWritten},
                   {"next_output", p.nextOutput},
                   {"step_size", p.stepSize},
                   {"energy_error_max", p.maxEnergyError},
                   {"energy_error_final", p.finalEnergyError},
                   {"stable_step", p.stableStep},
                   {"wall_seconds", p.wallSeconds},
                   {"resumes", p.resumes},
                   {"warnings", p.warnings},
                   {"message", p.message},
                   {"failure", p.failureKind}};
  if (p.inversion.happened()) progress["inversion"] = inversionToJson(p.inversion, "t");
  if (p.maxConstraintViolation >= 0) progress["constraint_violation_max"] = p.maxConstraintViolation;
  Json out = {{"solver", solver}, {"energy", energy}, {"progress", progress}};
  if (!s.pulls.events.empty()) out["pulls"] = pullsToJson(s.pulls);
  if (!s.edits.events.empty()) out["edits"] = editsToJson(s.edits);
  return out;
}

RunState runStateFromJson(const Json& j) {
  const Reader root(j, "state");
  RunState s;
  const Reader x = root.object("solver");
  s.solver.t = x.number("t");
  s.solver.e = x.vector("e");
  s.solver.v = x.vector("v");
  s.solver.a = x.vector("a");
  s.solver.residual = x.vector("residual");
  if (x.has("newton_matrix")) {
    const Reader n = x.object("newton_matrix");
    s.solver.newtonMatrix = {true, n.number("t"), n.number("h"), n.vector("e")};
  }
  if (x.has("load_stepping")) {
    const Reader l = x.object("load_stepping");
    s.solver.loadStepping = {l.number("step"), l.number("previous_level"), l.vector("previous")};
  }
  if (x.has("bodies")) {
    const Reader b = x.object("bodies");
    s.solver.bodies = {b.vector("q"), b.vector("v"), b.vector("a"), b.vector("residual"), b.vector("lambda")};
  }
  const Reader e = root.object("energy");
  EnergyAccount::Memory& m = s.energy;
  m.started = e.boolean("started");
  m.ePrevious = e.vector("e_previous");
  m.workForcePrevious = e.vector("work_force_previous");
  m.reactionPrevious = e.vector("reaction_previous");
  m.tPrevious = e.number("t_previous");
  m.dampingPowerPrevious = e.number("damping_power_previous");
  m.externalWork = e.number("external_work");
  m.constraintWork = e.number("constraint_work");
  m.dissipated = e.number("dissipated");
  m.total0 = e.number("total0");
  m.gravity0 = e.number("gravity0");
  m.scale = e.number("scale");
  m.last = energyRowFromJson(e.object("last"));
  if (e.has("bodies")) {
    const Reader b = e.object("bodies");
    m.qPrevious = b.vector("q_previous");
    m.bodyGravityPrevious = b.vector("gravity_previous");
    m.linkForcePrevious = b.vector("link_force_previous");
  }
  if (root.has("pulls")) s.pulls = pullsFromJson(root.object("pulls"));
  if (root.has("edits")) s.edits = editsFromJson(root.object("edits"));
  const Reader p = root.object("progress");
  RunRecord& g = s.record;
  g.status = statusFromName(p.string("status"), p.where("status"));
  g.steps = p.count("steps");
  g.rejectedSteps = p.count("rejected_steps");
  g.newtonIterations = p.count("newton_iterations");
  g.tangentEvaluations = p.count("tangent_evaluations");
  g.rowsWritten = p.count("rows_written");
  g.nextOutput = p.count("next_output");
  if (p.has("constraint_violation_max")) g.maxConstraintViolation = p.number("constraint_violation_max");
  g.stepSize = p.number("step_size");
  g.maxEnergyError = p.number("energy_error_max");
  g.finalEnergyError = p.number("energy_error_final");
  g.stableStep = p.number("stable_step");
  g.wallSeconds = p.number("wall_seconds");
  if (!(g.wallSeconds >= 0) || !std::isfinite(g.wallSeconds))
    throw SceneError(p.where("wall_seconds") + ": expected a time >= 0 [s], got " + p.at("wall_seconds").dump());
  g.resumes = static_cast<int>(p.count("resumes", INT_MAX - 1));
  const Json& w = p.at("warnings");
  if (!w.is_array()) throw SceneError(p.where("warnings") + ": expected an array of strings");
  for (const Json& s1 : w) g.warnings.push_back(s1.is_string() ? s1.get<std::string>() : s1.dump());
  g.message = p.string("message");
  g.failureKind = p.string("failure");
  if (p.has("inversion")) {
    const Reader i = p.object("inversion");
    g.inversion = {
        i.number("t"),     static_cast<int>(i.integer("element")),   i.number("xi"), i.number("eta"), i.number("zeta"),
        i.number("det_F"), static_cast<int>(i.integer("max_points"))};
  }
  return s;
}

void writeCheckpoint(const std::string& path, const Simulation& sim, double every, const std::string& run) {
  Json j = {{"format", kFormat},
            {"version", kVersion},
            {"source", sim.scene().source},
            {"run", run},
            {"checkpoint_every", every},
            {"scene", resolvedSceneJson(sim.scene())},
            {"state", runStateToJson(sim.state())}};
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  writeFileAtomically(path, j.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n");
}

Checkpoint readCheckpoint(const std::string& path) {
  // A checkpoint is a file that ancf wrote: a folder, a device, a FIFO (checked before it is
  // opened, which would wait for a writer) or a file past the limit is refused with a sentence
  // that says which, instead of std::bad_alloc or a wait without end.
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st))
    throw SceneError(path + ": no checkpoint there (start the run with --checkpoint-every T to write one)");
  if (fs::is_directory(st))
    throw SceneError(path + ": not a checkpoint: it is a folder (not a regular file), not a file that ancf wrote");
  if (!fs::is_regular_file(st))
    throw SceneError(path + ": not a checkpoint (not a regular file: " +
                     (fs::is_fifo(st) ? std::string("a FIFO") : std::string("a device or a socket")) + ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot open the checkpoint");
  if (largerThan(path, kCheckpointFileLimit))
    throw SceneError(path + ": not a checkpoint: it " + tooLargeSentence(kCheckpointFileLimit, "a checkpoint"));
  const std::optional<std::string> text = readUpTo(in, kCheckpointFileLimit);
  if (!text)
    throw SceneError(path + ": not a checkpoint: it " + tooLargeSentence(kCheckpointFileLimit, "a checkpoint"));
  Json j;
  try {
    j = parseCheckpointJson(*text);
  } catch (const Json::parse_error& e) {
    throw SceneError(path + ": not a complete checkpoint (" + e.what() + ")");
  } catch (const SceneError& e) { throw SceneError(path + ": " + e.what()); }
  try {
    const Reader r(j, "");
    if (!j.is_object() || !j.contains("format") || j["format"] != kFormat)
      throw SceneError("format: this is not an ancf checkpoint");
    if (r.integer("version") != kVersion)
      throw SceneError("version: checkpoint version " + j["version"].dump() + "; this ancf reads version " +
                       std::to_string(kVersion));
    Checkpoint c;
    c.source = r.string("source");
    if (r.has("run")) c.run = r.string("run");
    c.every = r.number("checkpoint_every");
    if (!(c.every > 0)) throw SceneError("checkpoint_every: expected a time > 0, got " + j["checkpoint_every"].dump());
    r.object("scene");  // an object, or a SceneError naming it
    c.scene = j["scene"];
    c.state = runStateFromJson(r.at("state"));
    return c;
  } catch (const SceneError& e) { throw SceneError(path + ": " + e.what()); }
}

Scene checkpointScene(const Checkpoint& c, const std::vector<std::string>& overrides) {
  for (const std::string& o : overrides) {
    const std::string key = o.substr(0, o.find('='));
    if (key != "analysis.t_end")
      throw SceneError("--set " + key + ": a resumed run keeps its scene; only analysis.t_end can change");
  }
  Scene sc = sceneFromJson(c.scene, c.source, overrides);
  checkCounters(c, sc);
  try {
    if (c.every > 0) checkCheckpointInterval(c.every, sc, "checkpoint_every:");  // 0: not read from a file
  } catch (const std::invalid_argument& e) { throw SceneError(e.what()); }
  // A resumed run goes on from its checkpoint: a t_end before the checkpoint's t (beyond the
  // tolerance of the end itself) would report a run past its end, and a failed one "completed"
  // (issue 23, item 8). Refused, so that the files keep saying how the run ended.
  const AnalysisSettings& an = sc.analysis;
  const double t = c.state.solver.t;
  if (an.dynamic() && c.state.record.status != RunStatus::NotStarted && t > an.tEnd + 1e-12 * an.tEnd)
    throw SceneError("--set analysis.t_end: analysis.t_end = " + formatNumber(an.tEnd) +
                     " is before the checkpoint's t = " + formatNumber(t) +
                     " (its status there: " + runStatusName(c.state.record.status) +
                     "); a resumed run goes on from its checkpoint: give a t_end of at least " + formatNumber(t));
  return sc;
}

void CheckpointOutput::started(const Simulation& sim) { lastSlot_ = std::floor(sim.state().solver.t / every_); }

void CheckpointOutput::stepped(const Simulation& sim) {
  const double slot = std::floor(sim.state().solver.t / every_ * (1 + 1e-12));
  if (slot > lastSlot_) {
    writeCheckpoint(path_, sim, every_, run_);
    lastSlot_ = slot;
  }
}

void CheckpointOutput::finished(const Simulation& sim, const RunSummary&) { writeCheckpoint(path_, sim, every_, run_); }

}  // namespace ancf
