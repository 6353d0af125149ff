// The study of Study.hpp: cases from the cartesian product of the sweeps, an automatic
// reference by refinement, errors of the tracked points against it, the Pareto front.
#include "Study.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "Format.hpp"
#include "Run.hpp"
#include "Scene.hpp"

namespace ancf {

namespace {

std::string lastComponent(const std::string& key) {
  const size_t dot = key.find_last_of('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

/// How a swept setting gets finer: smaller (dt) or larger (mesh counts) values, by how much
/// once more, and its largest value where it has one.
struct Refinement {
  enum class Way { Smaller, Larger, None } way = Way::None;
  double factor = 1;     ///< refine once more: × factor (Larger) or ÷ factor (Smaller)
  double step = 0;       ///< or + step (Larger, integers)
  double limit = 1e300;  ///< largest allowed value (Larger)
};

// The refinement rules, by the last component of the scene path.
Refinement refinementOf(const std::string& key) {
  const std::string k = lastComponent(key);
  if (k == "dt" || k == "dt_max" || k == "dt_min") return {Refinement::Way::Smaller, 2};
  if (k == "error_tol" || k == "newton_tol") return {Refinement::Way::Smaller, 10};
  if (k == "nx" || k == "ny" || k == "steps") return {Refinement::Way::Larger, 2};
  // More Newton iterations allowed: the largest given (a step that needs more fails, it is not
  // more accurate; issue 23, item 21: the first value, 1, failed).
  if (k == "newton_max_iter") return {Refinement::Way::Larger, 1, 0, 1e300};
  if (k == "in_plane") return {Refinement::Way::Larger, 1, 1, 10};
  if (k == "thickness" && key.rfind("quadrature.", 0) == 0) return {Refinement::Way::Larger, 1, 1, 5};
  return {};
}

/// Settings that choose a method, not the problem: with the step (or the mesh) refined, every
/// value tends to the same answer, so the automatic reference may take any (the first).
bool choosesAMethod(const std::string& key) {
  static const std::set<std::string> methods = {"analysis.kind",      "analysis.scheme",    "analysis.rho_inf",
                                                "analysis.alpha",     "analysis.jacobian",  "analysis.adaptive",
                                                "analysis.inversion", "element.formulation"};
  return methods.count(key) > 0;
}

/// A finite number that is the whole of s; a subnormal one (4.9e-324) included, which std::stod
/// refuses as out of range.
bool isNumber(const std::string& s, double* v) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return false;
  char* end = nullptr;
  errno = 0;
  *v = std::strtod(s.c_str(), &end);
  return *end == '\0' && !(errno == ERANGE && std::abs(*v) > 1) && std::isfinite(*v);
}

/// The value of the automatic reference for one swept key: the finest of its values refined
/// once more (refinementOf), or the first value where it has no order of fineness.
std::string refinedValue(const std::string& key, const std::vector<std::string>& values) {
  const Refinement r = refinementOf(key);
  std::vector<double> v(values.size());
  bool numeric = r.way != Refinement::Way::None;
  for (size_t i = 0; i < v.size() && numeric; ++i) numeric = isNumber(values[i], &v[i]);
  if (!numeric) return values.front();
  if (r.way == Refinement::Way::Smaller) return Json(*std::min_element(v.begin(), v.end()) / r.factor).dump();
  const double top = *std::max_element(v.begin(), v.end());
  const double refined = std::min(r.step > 0 ? top + r.step : top * r.factor, r.limit);
  return Json(static_cast<long long>(std::llround(refined))).dump();
}

/// A line without the carriage return of a CRLF line end.
void dropCarriageReturn(std::string& line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string number(double v, int digits) { return std::isfinite(v) ? formatNumber(v, digits) : std::string(); }

/// Scene parts placed by element or node index (they do not follow a change of the mesh).
bool placedByElementIndex(const Json& scene) {
  if (scene.contains("output") && scene["output"].contains("points"))
    for (const Json& p : scene["output"]["points"])
      if (p.contains("element")) return true;
  if (scene.contains("loads"))
    for (const Json& l : scene["loads"])
      if (l.contains("element") || l.contains("elements") || l.contains("node")) return true;
  return false;
}

bool changesTheMesh(const StudySweep& s) {
  for (const std::string& k : s.keys)
    if (k.rfind("mesh.", 0) == 0) return true;
  return false;
}

/// A mesh sweep of a scene that places its tracked points or loads by element or node index
/// would compare points that sit elsewhere on each mesh: refused, whatever the reference.
void refuseMeshSweepOfElementIndexedScene(const StudyPlan& plan) {
  bool meshSwept = false;
  for (const StudySweep& s : plan.sweeps) meshSwept = meshSwept || changesTheMesh(s);
  if (!meshSwept) return;
  const Json scene = parseJsonText(readTextFile(plan.scenePath), plan.scenePath);
  for (const StudySweep& s : plan.sweeps)
    if (changesTheMesh(s) && placedByElementIndex(scene))
      throw SceneError("--sweep " + s.key + ": " + plan.scenePath +
                       " places its tracked points or loads by element or node index, which would land elsewhere "
                       "on another mesh; place them by position (output.points[].at, loads[].at, loads[].where) to "
                       "sweep the mesh");
}

}  // namespace

std::string readTextFile(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw SceneError(path + ": cannot open the file");
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

StudySweep parseSweep(const std::string& argument) {
  const size_t eq = argument.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == argument.size())
    throw SceneError("--sweep expects KEY=V1,V2,..., got \"" + argument + "\"");
  StudySweep s;
  s.key = argument.substr(0, eq);
  for (size_t start = 0;;) {  // the paired keys, split at '+' (no scene path holds one)
    const size_t plus = s.key.find('+', start);
    s.keys.push_back(s.key.substr(start, plus == std::string::npos ? std::string::npos : plus - start));
    if (s.keys.back().empty()) throw SceneError("--sweep " + s.key + ": an empty key in \"" + argument + "\"");
    if (plus == std::string::npos) break;
    start = plus + 1;
  }
  // Split at the commas outside brackets and quotes (a value may be a JSON array).
  std::string cur;
  int depth = 0;
  bool quoted = false;
  for (char c : argument.substr(eq + 1)) {
    if (c == '"') quoted = !quoted;
    if (!quoted && (c == '[' || c == '{')) ++depth;
    if (!quoted && (c == ']' || c == '}')) --depth;
    if (c == ',' && depth == 0 && !quoted) {
      s.values.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  s.values.push_back(cur);
  for (const std::string& v : s.values)
    if (v.empty()) throw SceneError("--sweep " + s.key + ": an empty value in \"" + argument + "\"");
  std::set<std::string> seen;
  for (const std::string& v : s.values)
    if (!seen.insert(v).second) throw SceneError("--sweep " + s.key + ": the value " + v + " is given twice");
  return s;
}

std::vector<StudyCase> studyCases(const StudyPlan& plan) {
  refuseMeshSweepOfElementIndexedScene(plan);
  std::set<std::string> keys;
  for (const StudySweep& s : plan.sweeps)
    for (const std::string& k : s.keys)
      if (!keys.insert(k).second) throw SceneError("--sweep " + k + " is given twice");
  std::vector<StudyCase> cases(1);
  for (const StudySweep& s : plan.sweeps) {
    std::vector<StudyCase> next;
    for (const StudyCase& c : cases)
      for (const std::string& v : s.values) {
        StudyCase d = c;
        d.values.push_back(v);
        next.push_back(std::move(d));
      }
    cases = std::move(next);
  }
  for (size_t i = 0; i < cases.size(); ++i) {
    StudyCase& c = cases[i];
    c.index = static_cast<int>(i);
    c.overrides = plan.sets;
    std::string label;
    for (size_t k = 0; k < plan.sweeps.size(); ++k) {
      for (const std::string& key : plan.sweeps[k].keys) c.overrides.push_back(key + "=" + c.values[k]);
      label += (k ? ", " : "") + plan.sweeps[k].key + "=" + c.values[k];
    }
    try {
      (void)loadSceneFile(plan.scenePath, c.overrides);
    } catch (const SceneError& e) {
      throw SceneError("study case " + std::to_string(i) + " (" + label + "): " + e.what());
    }
  }
  return cases;
}

std::vector<std::string> autoReferenceOverrides(const StudyPlan& plan) {
  refuseMeshSweepOfElementIndexedScene(plan);
  std::vector<std::string> out = plan.sets;
  for (const StudySweep& s : plan.sweeps)
    for (const std::string& key : s.keys) out.push_back(key + "=" + refinedValue(key, s.values));
  return out;
}

std::string autoReferenceRefusal(const StudyPlan& plan) {
  for (const StudySweep& s : plan.sweeps)
    for (const std::string& key : s.keys) {
      if (s.values.size() < 2 || choosesAMethod(key)) continue;
      const Refinement r = refinementOf(key);
      bool numeric = r.way != Refinement::Way::None;
      double v = 0;
      for (const std::string& value : s.values) numeric = numeric && isNumber(value, &v);
      if (!numeric)
        return "--sweep " + key +
               " changes the problem, not its resolution: no value of it is finer than another, "
               "so there is no reference to refine; give --reference FILE (a points.csv) to compare the cases";
    }
  return "";
}

unsigned long long studyCaseCount(const StudyPlan& plan) {
  unsigned long long n = 1;
  const unsigned long long cap = 1ULL << 62;
  for (const StudySweep& s : plan.sweeps)
    n = s.values.empty() ? 0 : n > cap / s.values.size() ? cap : std::min(cap, n * s.values.size());
  return n;
}

void checkReference(const PointHistory& ref, const Scene& sc, const std::string& source) {
  std::string names;
  bool shared = false;
  for (const TrackedPoint& p : sc.output.points) {
    names += (names.empty() ? "" : ", ") + p.name;
    for (size_t i = 0; i + 2 < ref.columns.size(); i += 3)
      shared = shared || (ref.columns[i] == p.name + "_x" && ref.columns[i + 1] == p.name + "_y" &&
                          ref.columns[i + 2] == p.name + "_z");
  }
  std::string columns;
  for (const std::string& c : ref.columns) columns += (columns.empty() ? "" : ",") + c;
  if (!shared)
    throw SceneError(source + ": its columns (t," + columns + ") hold none of the scene's tracked points (" + names +
                     ", as NAME_x,NAME_y,NAME_z): no error could be computed");
  if (ref.t.empty()) throw SceneError(source + ": a header and no rows: no error could be computed");
  constexpr double kLargest = 1e150;  // |r - r_ref|^2 stays finite
  for (size_t r = 0; r < ref.t.size(); ++r) {
    if (r > 0 && !(ref.t[r] > ref.t[r - 1]))
      throw SceneError(source + ":" + std::to_string(r + 2) + ": t = " + formatNumber(ref.t[r], 17) +
                       " does not come after the row before's t = " + formatNumber(ref.t[r - 1], 17) +
                       " (a reference is in the order of t)");
    bool small = std::abs(ref.t[r]) <= kLargest;
    for (double v : ref.rows[r]) small = small && std::abs(v) <= kLargest;
    if (!small)
      throw SceneError(source + ":" + std::to_string(r + 2) + ": a value beyond +-" + formatNumber(kLargest) +
                       ", no position or time of a run: no error could be computed");
  }
  const double end = sc.analysis.dynamic() ? sc.analysis.tEnd : 1.0;
  const double eps = 1e-9 * std::max(1.0, end);
  if (ref.t.back() < -eps || ref.t.front() > end + eps)
    throw SceneError(source + ": its times " + formatNumber(ref.t.front()) + " to " + formatNumber(ref.t.back()) +
                     " do not overlap the cases' 0 to " + formatNumber(end) + ": no error could be computed");
}

PointHistory readReference(const StudyPlan& plan, const std::vector<std::string>& overrides, std::string& text) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(plan.reference, ec))
    throw SceneError("--reference " + plan.reference +
                     (std::filesystem::exists(plan.reference, ec)
                          ? ": not a file (a folder, a device or a FIFO); give a points.csv"
                          : ": no such file; give a points.csv, or auto"));
  text = readTextFile(plan.reference);
  const std::string source = "--reference " + plan.reference;
  if (text.empty()) throw SceneError(source + ": an empty file, not a points.csv");
  const PointHistory ref = parsePointHistory(text, source);
  checkReference(ref, loadSceneFile(plan.scenePath, overrides), source);
  return ref;
}

PointHistory parsePointHistory(const std::string& text, const std::string& source) {
  PointHistory h;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw SceneError(source + ": empty points file");
  dropCarriageReturn(line);
  std::istringstream hs(line);
  std::string cell;
  std::getline(hs, cell, ',');
  if (cell != "t") throw SceneError(source + ": a points.csv starts with the column t");
  while (std::getline(hs, cell, ',')) h.columns.push_back(cell);
  int lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    dropCarriageReturn(line);
    if (line.empty()) continue;
    std::istringstream ls(line);
    std::vector<double> row;
    while (std::getline(ls, cell, ',')) {
      double v = 0;
      if (!isNumber(cell, &v))
        throw SceneError(source + ":" + std::to_string(lineNo) + ": not a number: \"" + cell + "\"");
      row.push_back(v);
    }
    if (row.size() != h.columns.size() + 1)
      throw SceneError(source + ":" + std::to_string(lineNo) + ": " + std::to_string(row.size()) +
                       " values, expected " + std::to_string(h.columns.size() + 1));
    h.t.push_back(row.front());
    h.rows.emplace_back(row.begin() + 1, row.end());
  }
  return h;
}

void compareWithReference(StudyCase& c, const PointHistory& run, const PointHistory& ref) {
  c.errorMax = c.errorRms = c.errorFinal = StudyCase::kNone;
  if (run.t.empty() || ref.t.empty()) return;
  // Points (triples of columns) that both have.
  std::vector<std::pair<int, int>> pairs;  // first column of the triple in run, in ref
  for (size_t i = 0; i + 2 < run.columns.size(); i += 3)
    for (size_t j = 0; j + 2 < ref.columns.size(); j += 3)
      if (run.columns[i] == ref.columns[j]) pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
  if (pairs.empty()) return;
  const double eps = 1e-9 * std::max(1.0, std::abs(ref.t.back()));
  double maxErr = 0, sumSq = 0, lastMax = 0;
  long count = 0;
  for (size_t r = 0; r < run.t.size(); ++r) {
    const double t = run.t[r];
    if (t < ref.t.front() - eps || t > ref.t.back() + eps) continue;
    // The reference segment [k − 1, k] around t (a one-row reference: that row).
    const size_t nr = ref.t.size();
    size_t k = static_cast<size_t>(std::upper_bound(ref.t.begin(), ref.t.end(), t) - ref.t.begin());
    k = nr > 1 ? std::min(std::max<size_t>(k, 1), nr - 1) : 0;
    const size_t k0 = nr > 1 ? k - 1 : 0;
    const double t0 = ref.t[k0], t1 = ref.t[k];
    const double w = t1 > t0 ? std::clamp((t - t0) / (t1 - t0), 0.0, 1.0) : 0.0;
    const std::vector<double>& a = ref.rows[k0];
    const std::vector<double>& b = ref.rows[k];
    double rowMax = 0;
    for (auto [i, j] : pairs) {
      double d2 = 0;
      for (int q = 0; q < 3; ++q) {
        const double refValue = (1 - w) * a[j + q] + w * b[j + q];
        d2 += (run.rows[r][i + q] - refValue) * (run.rows[r][i + q] - refValue);
      }
      rowMax = std::max(rowMax, std::sqrt(d2));
      sumSq += d2;
      ++count;
    }
    maxErr = std::max(maxErr, rowMax);
    lastMax = rowMax;
  }
  if (count == 0) return;
  c.errorMax = maxErr;
  c.errorRms = std::sqrt(sumSq / static_cast<double>(count));
  c.errorFinal = lastMax;
}

void markPareto(std::vector<StudyCase>& cases) {
  auto eligible = [](const StudyCase& c) { return c.summary.ok() && std::isfinite(c.errorMax); };
  for (StudyCase& c : cases) {
    c.pareto = eligible(c);
    for (const StudyCase& d : cases) {
      if (!c.pareto) break;
      if (&d == &c || !eligible(d)) continue;
      const bool noWorse = d.summary.wallSeconds <= c.summary.wallSeconds && d.errorMax <= c.errorMax;
      const bool better = d.summary.wallSeconds < c.summary.wallSeconds || d.errorMax < c.errorMax;
      if (noWorse && better) c.pareto = false;
    }
  }
}

std::vector<std::string> studyPointLabels(const StudyPlan& plan, const std::vector<StudyCase>& cases) {
  std::vector<std::string> labels;
  for (const StudyCase& c : cases) {
    if (cases.size() > kStudyValueLabels) {
      labels.push_back(std::to_string(c.index));
      continue;
    }
    std::string label;
    for (size_t k = 0; k < plan.sweeps.size() && k < c.values.size(); ++k) {
      label += k ? " " : "";
      for (size_t i = 0; i < plan.sweeps[k].keys.size(); ++i)
        label += (i ? "+" : "") + lastComponent(plan.sweeps[k].keys[i]);
      label += "=" + c.values[k];
    }
    labels.push_back(label);
  }
  return labels;
}

std::string studyCsv(const StudyPlan& plan, const std::vector<StudyCase>& cases) {
  std::ostringstream o;
  o << "case";
  for (const StudySweep& s : plan.sweeps) o << "," << csvField(s.key);
  o << ",status,wall_seconds,steps,newton_iterations,tangent_evaluations,error_max,error_rms,error_final,energy_drift,"
       "pareto\n";
  for (const StudyCase& c : cases) {
    o << c.index;
    for (const std::string& v : c.values) o << "," << csvField(v);
    o << "," << runStatusName(c.summary.status) << "," << number(c.summary.wallSeconds, 6) << "," << c.summary.steps
      << "," << c.summary.newtonIterations << "," << c.summary.tangentEvaluations << "," << number(c.errorMax, 10)
      << "," << number(c.errorRms, 10) << "," << number(c.errorFinal, 10) << "," << number(c.summary.maxEnergyError, 6)
      << "," << (c.pareto ? "true" : "false") << "\n";
  }
  return o.str();
}

std::string studyMarkdown(const StudyPlan& plan, const std::vector<StudyCase>& cases, const std::string& referenceNote) {
  std::ostringstream o;
  o << "# Study of " << plan.scenePath << "\n\n";
  o << "Swept: ";
  for (size_t k = 0; k < plan.sweeps.size(); ++k) {
    o << (k ? "; " : "") << "`" << plan.sweeps[k].key << "` = ";
    for (size_t i = 0; i < plan.sweeps[k].values.size(); ++i) o << (i ? ", " : "") << plan.sweeps[k].values[i];
  }
  if (!plan.sets.empty()) {
    o << ". Fixed:";
    for (const std::string& s : plan.sets) o << " `" << s << "`";
  }
  o << ".\n\nReference: " << referenceNote << "\n\n";
  o << "Errors are distances of the tracked points from the reference's [m]: the largest over the run "
       "(error_max), the RMS, and the largest at the last output. Energy drift: the largest energy error "
       "of the run, as a fraction of the energy scale. **Bold**: Pareto-optimal (no other case is both "
       "faster and more accurate).\n\n";
  o << "| case |";
  for (const StudySweep& s : plan.sweeps) o << " " << s.key << " |";
  o << " status | wall [s] | steps | Newton | error_max [m] | error_rms [m] | error_final [m] | energy drift |\n|---|";
  for (size_t k = 0; k < plan.sweeps.size(); ++k) o << "---|";
  o << "---|---|---|---|---|---|---|---|\n";
  for (const StudyCase& c : cases) {
    const std::string b = c.pareto ? "**" : "";
    o << "| " << b << c.index << b << " |";
    for (const std::string& v : c.values) o << " " << b << v << b << " |";
    o << " " << runStatusName(c.summary.status) << " | " << number(c.summary.wallSeconds, 3) << " | " << c.summary.steps
      << " | " << c.summary.newtonIterations << " | " << b << number(c.errorMax, 3) << b << " | "
      << number(c.errorRms, 3) << " | " << number(c.errorFinal, 3) << " | " << number(c.summary.maxEnergyError, 3)
      << " |\n";
  }
  for (const StudyCase& c : cases)
    if (!c.summary.ok())
      o << "\nCase " << c.index << " " << runStatusName(c.summary.status) << ": " << c.summary.message << "\n";
  return o.str();
}

void runStudyCase(const StudyPlan& plan, StudyCase& c, const std::string& dir) {
  try {
    const Scene sc = loadSceneFile(plan.scenePath, c.overrides);
    RunOptions o;
    o.outDir = dir;
    o.stop = plan.stop;
    c.summary = runScene(sc, o);
  } catch (const std::exception& e) {  // a file that cannot be written: the case failed, the study goes on
    c.summary.status = RunStatus::Failed;
    c.summary.message = e.what();
  }
}

void runStudyCases(const StudyPlan& plan, std::vector<StudyCase>& cases, const std::vector<int>& indices, int jobs,
                   const std::function<void(int)>& done) {
  std::atomic<size_t> next{0};
  std::mutex m;
  auto worker = [&]() {
#ifdef _OPENMP
    if (jobs > 1) omp_set_num_threads(1);  // the cases share the cores, not each case
#endif
    for (size_t k = next++; k < indices.size(); k = next++) {
      StudyCase& c = cases[indices[k]];
      if (stopRequested(plan.stop)) {
        c.summary.message = "not run: the study was stopped first";
        continue;
      }
      std::ostringstream dir;
      dir << plan.outDir << "/cases/" << std::setw(3) << std::setfill('0') << c.index;
      runStudyCase(plan, c, dir.str());
      if (done) {
        std::lock_guard<std::mutex> lock(m);
        done(c.index);
      }
    }
  };
  const int n = std::max(1, std::min<int>(jobs, static_cast<int>(indices.size())));
  std::vector<std::thread> threads;
  for (int i = 1; i < n; ++i) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
}

Json StudyCase::toJson() const {
  auto num = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
  return {{"index", index},
          {"values", values},
          {"overrides", overrides},
          {"status", runStatusName(summary.status)},
          {"message", summary.message},
          {"wall_seconds", summary.wallSeconds},
          {"steps", summary.steps},
          {"newton_iterations", summary.newtonIterations},
          {"tangent_evaluations", summary.tangentEvaluations},
          {"energy_drift", summary.maxEnergyError},
          {"error_max", num(errorMax)},
          {"error_rms", num(errorRms)},
          {"error_final", num(errorFinal)}};
}

StudyCase StudyCase::fromJson(const Json& j) {
  auto num = [&](const char* k) { return j[k].is_null() ? kNone : j[k].get<double>(); };
  StudyCase c;
  c.index = j["index"];
  c.values = j["values"].get<std::vector<std::string>>();
  c.overrides = j["overrides"].get<std::vector<std::string>>();
  const std::optional<RunStatus> status = runStatusFromName(j["status"].get<std::string>());
  if (!status) throw SceneError("a study case with the unknown status " + j["status"].dump());
  c.summary.status = *status;
  c.summary.message = j["message"];
  c.summary.wallSeconds = j["wall_seconds"];
  c.summary.steps = j["steps"];
  c.summary.newtonIterations = j["newton_iterations"];
  c.summary.tangentEvaluations = j["tangent_evaluations"];
  c.summary.maxEnergyError = j["energy_drift"];
  c.errorMax = num("error_max");
  c.errorRms = num("error_rms");
  c.errorFinal = num("error_final");
  return c;
}

}  // namespace ancf
