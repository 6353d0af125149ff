#include "StudyCommand.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#ifdef ANCF_HAVE_MPI
#include <mpi.h>
#endif

#include "ArgParse.hpp"
#include "AtomicFile.hpp"
#include "Cli.hpp"
#include "Format.hpp"
#include "HelpText.hpp"
#include "OutputFolder.hpp"
#include "Plots.hpp"
#include "ProgressLine.hpp"
#include "Scene.hpp"
#include "StopOnSignals.hpp"
#include "Study.hpp"

namespace ancf::cli {

namespace {

/// MPI when launched by mpirun (an Open MPI or PMI environment), otherwise one process.
struct Ranks {
  int rank = 0, size = 1;
  bool mpi = false;
  Ranks() {
#ifdef ANCF_HAVE_MPI
    if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK")) {
      int provided = 0;
      MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
      MPI_Comm_rank(MPI_COMM_WORLD, &rank);
      MPI_Comm_size(MPI_COMM_WORLD, &size);
      mpi = true;
    }
#endif
  }
  ~Ranks() {
#ifdef ANCF_HAVE_MPI
    if (mpi) MPI_Finalize();
#endif
  }
  /// Rank 0's text on every rank.
  std::string broadcast(std::string text) const {
#ifdef ANCF_HAVE_MPI
    if (!mpi) return text;
    long n = static_cast<long>(text.size());
    MPI_Bcast(&n, 1, MPI_LONG, 0, MPI_COMM_WORLD);
    text.resize(static_cast<size_t>(n));
    MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
#endif
    return text;
  }
  /// Every rank's text, on rank 0 (in rank order).
  std::vector<std::string> gather(const std::string& text) const {
#ifdef ANCF_HAVE_MPI
    if (mpi) {
      int n = static_cast<int>(text.size());
      std::vector<int> sizes(static_cast<size_t>(size)), offsets(static_cast<size_t>(size), 0);
      MPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
      std::string all;
      if (rank == 0) {
        for (int r = 1; r < size; ++r) offsets[r] = offsets[r - 1] + sizes[r - 1];
        all.resize(static_cast<size_t>(offsets[size - 1] + sizes[size - 1]));
      }
      MPI_Gatherv(text.data(), n, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
      std::vector<std::string> out;
      if (rank == 0)
        for (int r = 0; r < size; ++r) out.push_back(all.substr(offsets[r], sizes[r]));
      return out;
    }
#endif
    return {text};
  }
};

}  // namespace

const CommandSpec& studySpec() {
  static const CommandSpec spec{
      "ancf study",
      "scene",
      "speed against accuracy over swept settings (CSV, markdown, PNG)",
      {{"--sweep", "KEY=V1,V2,...",
        "A scene path, as --set takes it (quadrature.in_plane, mesh.nx, analysis.kind, analysis.dt, "
        "analysis.error_tol, analysis.jacobian, ...), and its values; repeatable (every combination runs). Paths "
        "joined by + take each value together: --sweep mesh.nx+mesh.ny=8,16,32 refines a square mesh in step.",
        Use::RequiredRepeatable},
       {"--set", "KEY=V", "Override a scene value by its JSON path for every case; repeatable.", Use::Repeatable},
       {"--reference", "FILE|auto",
        "The reference points.csv, or auto (the default): the finest setting of the sweep refined once more (dt and "
        "dt_max halved, tolerances / 10, mesh counts doubled, quadrature orders + 1, newton_max_iter at its largest; "
        "a choice of method (scheme, jacobian, kind, rho_inf, adaptive, element.formulation) at its first value). A "
        "sweep of anything else "
        "(a load, a material) has no finer value: then no reference is guessed, the study says so (stderr, study.md) "
        "and exits 3. A FILE must be a points.csv with one of the scene's tracked points, rows in the order of t "
        "that overlap the run, values within +-1e150 (exit 2 otherwise)."},
       {"--out", "DIR",
        "Write into DIR (default `out/study-<scene>`): study.csv (one row per case: the swept values, status, "
        "wall_seconds, steps, newton_iterations, tangent_evaluations, error_max, error_rms, error_final [m], "
        "energy_drift, pareto), study.md (the same table, the Pareto-optimal cases in bold), study.png (error_max "
        "against wall time, log-log, with the Pareto front; each point labelled by its swept values, or by its case "
        "number where there are more than 12 cases), and cases/NNN/ and reference/ (each run's points.csv, "
        "energy.csv, summary.json)."},
       {"--jobs", "N",
        "Run N cases at once on this machine, each with one thread (wall times then share the cores: use 1, the "
        "default, for timings)."},
       {"--yes", "",
        "Run a study of more than " + std::to_string(kStudyCaseLimit) +
            " cases (refused without it; the count is said first)."},
       {"--quiet", "", "No progress line on stderr (nor the count of cases)."}},
      "Runs SCENE for every combination of the swept settings; every case is validated before anything runs. Each "
      "case's tracked points are compared with a reference (--reference).",
      "Launched by mpirun (mpirun -n 4 ancf study ...) the cases are spread over the ranks and rank 0 writes the "
      "results. A failed case is reported in the table, not an error of the study."};
  return spec;
}

namespace {

/// The exit code of an error, as dispatch() in Cli.cpp gives it.
int exitCodeOf(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const SceneError&) { return BadScene; } catch (const NumericalError&) {
    return AnalysisFailed;
  } catch (const std::invalid_argument&) { return Usage; } catch (...) {
    return Internal;
  }
}

/// Rank 0's part before the cases: the folder claimed (OutputFolder: the lock, the previous
/// study's files removed, the manifest naming every case folder), the reference run or read.
struct StudyStart {
  std::unique_ptr<OutputFolder> folder;
  std::string refNote, refText;
  std::string unsound;  ///< why there is no sound reference (no errors computed); empty when there is
};

void startStudy(const StudyPlan& plan, const std::vector<StudyCase>& cases,
                const std::vector<std::string>& refOverrides, ProgressLine& progress, StudyStart& st) {
  // A given reference is checked before the folder is touched (issue 23, item 10).
  if (plan.reference != "auto") (void)readReference(plan, cases.front().overrides, st.refText);
  std::vector<CommandInput> inputs = {{"scene", plan.scenePath}};
  if (plan.reference != "auto") inputs.push_back({"reference", plan.reference});
  st.folder = std::make_unique<OutputFolder>(plan.outDir, "study of " + plan.scenePath, kStudyFileKinds, inputs);
  for (const char* f : {"study.csv", "study.md", "study.png"}) st.folder->add(f);
  const std::string refusal = plan.reference == "auto" ? autoReferenceRefusal(plan) : "";
  if (plan.reference == "auto" && refusal.empty()) st.folder->add("reference/");
  for (const StudyCase& c : cases) {
    char dir[32];
    std::snprintf(dir, sizeof dir, "cases/%03d/", c.index);
    st.folder->add(dir);
  }
  if (plan.reference != "auto") {
    st.refNote = "`" + plan.reference + "`";
  } else if (!refusal.empty()) {
    // Issue 23, item 21: no reference guessed for a setting without an order of fineness.
    st.unsound = "no automatic reference: " + refusal;
    st.refNote = "none, no errors computed: " + refusal;
  } else {
    progress.show("study: the reference run");
    StudyCase ref;
    ref.overrides = refOverrides;
    runStudyCase(plan, ref, plan.outDir + "/reference");
    std::string settings;
    for (size_t k = plan.sets.size(); k < refOverrides.size(); ++k) settings += " `" + refOverrides[k] + "`";
    st.refNote = "the finest setting refined once more," + settings + " (" + formatNumber(ref.summary.wallSeconds, 3) +
                 " s, " + runStatusName(ref.summary.status) + ")";
    if (ref.summary.ok()) st.refText = readTextFile(plan.outDir + "/reference/points.csv");
    else {
      st.refNote += ": " + ref.summary.message + "; no errors computed";
      st.unsound = "the reference run (" + settings.substr(1) + ") ended " + runStatusName(ref.summary.status) + ": " +
                   ref.summary.message + "; no errors computed";
    }
  }
}

/// This rank's cases compared with the reference, as JSON; {"error": …} where that failed.
Json compareCases(const StudyPlan& plan, std::vector<StudyCase>& cases, const std::vector<int>& mine,
                  const PointHistory& reference) {
  try {
    Json local = Json::array();
    for (int i : mine) {
      StudyCase& c = cases[i];
      char dir[32];
      std::snprintf(dir, sizeof dir, "/cases/%03d", c.index);
      if (c.summary.ok() && !reference.t.empty()) {
        const std::string pts = plan.outDir + dir + "/points.csv";
        compareWithReference(c, parsePointHistory(readTextFile(pts), pts), reference);
      }
      local.push_back(c.toJson());
    }
    return local;
  } catch (const std::exception& e) { return Json{{"error", e.what()}}; }
}

/// study.csv, study.md, study.png and the closing line, on rank 0.
void writeStudy(const StudyPlan& plan, std::vector<StudyCase>& cases, const std::string& refNote, const Ranks& ranks,
                std::ostream& out) {
  markPareto(cases);
  writeFileAtomically(plan.outDir + "/study.csv", studyCsv(plan, cases));
  writeFileAtomically(plan.outDir + "/study.md", studyMarkdown(plan, cases, refNote));
  std::vector<double> x, y, fx, fy;
  std::vector<const StudyCase*> front;
  for (const StudyCase& c : cases) {
    x.push_back(c.summary.wallSeconds);
    y.push_back(c.errorMax);
    if (c.pareto) front.push_back(&c);
  }
  std::sort(front.begin(), front.end(), [](auto* p, auto* q) { return p->summary.wallSeconds < q->summary.wallSeconds; });
  for (const StudyCase* c : front) fx.push_back(c->summary.wallSeconds), fy.push_back(c->errorMax);
  render::scatterPlotLogLog(
      plan.outDir + "/study.png", "Error against cost: " + std::filesystem::path(plan.scenePath).stem().string(),
      "wall time [s]", "largest error of the tracked points [m]", x, y, fx, fy, studyPointLabels(plan, cases));
  int ok = 0;
  for (const StudyCase& c : cases) ok += c.summary.ok();
  out << "study: " << cases.size() << " cases (" << ok << " completed, " << front.size() << " Pareto-optimal"
      << (ranks.mpi ? ", " + std::to_string(ranks.size) + " MPI ranks" : std::string()) << "); " << plan.outDir
      << "/study.csv, study.md, study.png\n";
}

}  // namespace

int studyCommand(const std::vector<std::string>& a, std::ostream& out, std::ostream& err) {
  if (wantsHelp(a)) return out << commandHelp(studySpec()), Ok;
  ParsedArgs opts;
  if (!parseArgs(studySpec(), a, 1, opts, err)) return Usage;
  StudyPlan plan;
  // A malformed --sweep is a usage error (exit 1), as every other malformed option (issue 23, item 17).
  try {
    std::set<std::string> keys;
    for (const std::string& s : opts.all("--sweep")) {
      plan.sweeps.push_back(parseSweep(s));
      for (const std::string& k : plan.sweeps.back().keys)
        if (!keys.insert(k).second) throw SceneError("--sweep " + k + " is given twice");
    }
  } catch (const SceneError& e) {
    err << "ancf study: " << e.what() << " (see 'ancf study --help')\n";
    return Usage;
  }
  plan.sets = opts.all("--set");
  plan.reference = opts.value("--reference", plan.reference);
  plan.outDir = opts.value("--out");
  plan.scenePath = opts.positionals.empty() ? "" : opts.positionals[0];
  int jobs = 1;
  const bool quiet = opts.has("--quiet");
  if (opts.has("--jobs") && !parseInt(opts.value("--jobs"), 1, 1024, jobs)) {
    err << "ancf study: --jobs takes a whole number from 1 to 1024, not \"" << opts.value("--jobs") << "\"\n";
    return Usage;
  }
  if (plan.scenePath.empty() || plan.sweeps.empty()) {
    err << "ancf study: give a scene and at least one --sweep KEY=V1,V2,... (see 'ancf study --help')\n";
    return Usage;
  }
  if (plan.outDir.empty()) plan.outDir = "out/study-" + std::filesystem::path(plan.scenePath).stem().string();
  // The count first, before the cases are made and validated (issue 23, item 11).
  const unsigned long long count = studyCaseCount(plan);
  std::string product;
  for (const StudySweep& sw : plan.sweeps) product += (product.empty() ? "" : " x ") + std::to_string(sw.values.size());
  if (count > kStudyCaseLimit && !opts.has("--yes")) {
    err << "ancf study: " << count << " cases (" << product << "), more than " << kStudyCaseLimit
        << ": give --yes to validate and run them all, or sweep fewer values\n";
    return Usage;
  }

  Ranks ranks;
  if (!quiet && ranks.rank == 0) err << "study: " << count << " cases (" << product << "); validating them\n";
  // Every rank validates the same cases: an error there ends every rank alike.
  std::vector<StudyCase> cases = studyCases(plan);  // every case validated before anything runs
  std::vector<std::string> refOverrides;
  if (plan.reference == "auto") {
    refOverrides = autoReferenceOverrides(plan);
    (void)loadSceneFile(plan.scenePath, refOverrides);
  }
  StopOnSignals signals;
  plan.stop = signals.flag();
  ProgressLine progress(!quiet && ranks.rank == 0);
  // Rank 0 claims the folder and has the reference; what it found (or its error) goes to every
  // rank, so that an error on rank 0 alone ends them all instead of leaving them waiting.
  StudyStart st;
  std::exception_ptr failure;
  if (ranks.rank == 0) try {
      startStudy(plan, cases, refOverrides, progress, st);
    } catch (...) { failure = std::current_exception(); }
  const Json start =
      Json::parse(ranks.broadcast(Json{{"code", failure ? exitCodeOf(failure) : 0}, {"reference", st.refText}}.dump(
          -1, ' ', false, Json::error_handler_t::replace)));
  if (failure) {
    progress.done();
    std::rethrow_exception(failure);
  }
  if (start["code"].get<int>() != 0) return start["code"].get<int>();  // rank 0 says why
  const std::string refText = start["reference"];
  const PointHistory reference =
      refText.empty() ? PointHistory{} : parsePointHistory(refText, "the reference points.csv");
  // This rank's cases.
  std::vector<int> mine;
  for (const StudyCase& c : cases)
    if (c.index % ranks.size == ranks.rank) mine.push_back(c.index);
  int finished = 0;
  runStudyCases(plan, cases, mine, jobs, [&](int) {
    ++finished;
    progress.show("study: " + std::to_string(finished) + "/" + std::to_string(mine.size()) + " cases" +
                  (ranks.mpi ? " on rank 0" : ""));
  });
  const std::vector<std::string> all = ranks.gather(compareCases(plan, cases, mine, reference).dump());
  progress.done();
  if (ranks.rank != 0) return Ok;
  for (size_t r = 0; r < all.size(); ++r) {
    const Json part = Json::parse(all[r]);
    if (part.is_object())
      throw std::runtime_error((ranks.mpi ? "rank " + std::to_string(r) + ": " : std::string()) +
                               part["error"].get<std::string>());
    for (const Json& j : part) cases[j["index"].get<int>()] = StudyCase::fromJson(j);
  }
  writeStudy(plan, cases, st.refNote, ranks, out);
  if (!st.unsound.empty()) {
    err << "ancf study: " << st.unsound << " (study.md says so too)\n";
    if (!signals.signal()) return AnalysisFailed;
  }
  if (signals.signal()) {
    int done = 0;
    for (const StudyCase& c : cases) done += c.summary.status != RunStatus::NotStarted;
    err << "ancf study: stopped by signal " << signals.signal() << " with " << done << " of " << cases.size()
        << " cases run (a stopped one ends \"stopped\"); study.csv and study.md in " << plan.outDir << " hold them\n";
    return 128 + signals.signal();
  }
  return Ok;
}

}  // namespace ancf::cli
