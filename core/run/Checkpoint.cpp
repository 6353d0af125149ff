#include "Checkpoint.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "AtomicFile.hpp"
#include "BoundedRead.hpp"

namespace ancf {

namespace {

constexpr const char* kFormat = "ancf-checkpoint";
constexpr int kVersion = 1;
/// The largest checkpoint read [bytes]: 4 GiB (a 512 x 512 grid's state is about 1 GiB).
constexpr std::size_t kCheckpointFileLimit = std::size_t(4) << 30;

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

}  // namespace

Json resolvedSceneJson(const Scene& sc) {
  Json j = sc.json;
  if (sc.analysis.dynamic()) j["output"]["interval"] = sc.output.interval;
  if (sc.analysis.kind == AnalysisSettings::Kind::Implicit) {
    j["analysis"]["dt_min"] = sc.analysis.dtMin;
    j["analysis"]["dt_max"] = sc.analysis.dtMax;
  }
  return j;
}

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
  return {{"solver", solver}, {"energy", energy}, {"progress", progress}};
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
  const Reader p = root.object("progress");
  RunRecord& g = s.record;
  g.status = statusFromName(p.string("status"), p.where("status"));
  g.steps = p.integer("steps");
  g.rejectedSteps = p.integer("rejected_steps");
  g.newtonIterations = p.integer("newton_iterations");
  g.tangentEvaluations = p.integer("tangent_evaluations");
  g.rowsWritten = p.integer("rows_written");
  g.nextOutput = p.integer("next_output");
  if (p.has("constraint_violation_max")) g.maxConstraintViolation = p.number("constraint_violation_max");
  g.stepSize = p.number("step_size");
  g.maxEnergyError = p.number("energy_error_max");
  g.finalEnergyError = p.number("energy_error_final");
  g.stableStep = p.number("stable_step");
  g.wallSeconds = p.number("wall_seconds");
  g.resumes = static_cast<int>(p.integer("resumes"));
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
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": no checkpoint there (start the run with --checkpoint-every T to write one)");
  // A checkpoint is a file that ancf wrote: a device, a FIFO or a file past the limit is refused
  // before (or while) it is read, with a sentence instead of std::bad_alloc.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw SceneError(path + ": not a checkpoint (not a regular file: a device, a FIFO or a folder)");
  if (largerThan(path, kCheckpointFileLimit))
    throw SceneError(path + ": not a checkpoint: it " + tooLargeSentence(kCheckpointFileLimit, "a checkpoint"));
  const std::optional<std::string> text = readUpTo(in, kCheckpointFileLimit);
  if (!text)
    throw SceneError(path + ": not a checkpoint: it " + tooLargeSentence(kCheckpointFileLimit, "a checkpoint"));
  Json j;
  try {
    j = Json::parse(*text);
  } catch (const Json::parse_error& e) { throw SceneError(path + ": not a complete checkpoint (" + e.what() + ")"); }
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
