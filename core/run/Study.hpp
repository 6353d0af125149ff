// `ancf study`: the trade of speed for accuracy, measured. A scene is run over the cartesian
// product of settings (scene paths with values, e.g. quadrature.in_plane = 2, 3, 5), each case
// validated by the scene rules before anything runs, and each case's tracked points compared
// with a reference run: by default the finest setting of the sweep refined once more
// (refinementRules below), or a given points.csv. The Pareto-optimal cases (no other case both
// faster and more accurate) are marked.
#pragma once
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "RunSummary.hpp"
#include "Scene.hpp"
#include "SceneSpec.hpp"
#include "Stop.hpp"

namespace ancf {

/// The whole text of a file (a scene, a points.csv); throws SceneError naming it where it
/// cannot be opened.
std::string readTextFile(const std::string& path);

/// One swept setting: a scene path and its values (as --set would read them), or several paths
/// that take the same value together ("mesh.nx+mesh.ny": a square mesh refined in step).
struct StudySweep {
  std::string key;                ///< as given: one path, or the paths joined by '+'
  std::vector<std::string> keys;  ///< the scene paths each case sets to its value
  std::vector<std::string> values;
};

/// "KEY=V1,V2,…" or "KEY1+KEY2+…=V1,V2,…" (the keys paired: every case gives each of them the
/// same value); throws SceneError naming the argument where it is malformed.
StudySweep parseSweep(const std::string& argument);

struct StudyPlan {
  std::string scenePath;
  std::vector<StudySweep> sweeps;
  std::vector<std::string> sets;   ///< fixed overrides of every case, "path=value"
  std::string reference = "auto";  ///< "auto", or a points.csv to compare with
  std::string outDir;
  /// Polled by every case's run (a stopped case ends "stopped") and before each case starts
  /// (cases not started stay "not_started").
  StopFlag stop = nullptr;
};

struct StudyCase {
  int index = 0;
  std::vector<std::string> values;     ///< one per sweep
  std::vector<std::string> overrides;  ///< the plan's sets, then the swept values
  RunSummary summary;
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  double errorMax = kNone;    ///< max over rows and points of |r − r_ref| [m]
  double errorRms = kNone;    ///< RMS of |r − r_ref| over rows and points [m]
  double errorFinal = kNone;  ///< max over points of |r − r_ref| at the last row [m]
  bool pareto = false;
  Json toJson() const;
  static StudyCase fromJson(const Json& j);
};

/// The cases of the plan (cartesian product of the sweeps, the first varying slowest; the
/// paired keys of one sweep move together), each one loaded and validated: a case that the
/// rules refuse throws SceneError naming the case, and so does a scene path swept twice or a
/// mesh sweep of a scene placed by element or node index (see autoReferenceOverrides).
std::vector<StudyCase> studyCases(const StudyPlan& plan);

/// The overrides of the automatic reference: every swept setting at its finest value, refined
/// once more (dt, dt_max, error_tol halved or divided by 10; mesh counts doubled; quadrature
/// orders one more, within their ranges; a setting without an order of fineness (a scheme, a
/// Jacobian policy) at its first value); each key of a paired sweep by its own rule. Throws
/// SceneError for a sweep that changes the mesh of a scene whose tracked points or loads are
/// placed by element or node index (they would land elsewhere on the new mesh).
std::vector<std::string> autoReferenceOverrides(const StudyPlan& plan);

/// Empty where the automatic reference is sound; otherwise the sentence why it is not: a
/// swept setting with several values that is neither ordered by fineness (refinementRules) nor
/// a choice of method (scheme, jacobian, kind, ...), e.g. a load or a material: the reference
/// would be one of the cases' problems, not a finer one.
std::string autoReferenceRefusal(const StudyPlan& plan);

/// The number of cases of the plan (the product of the sweeps' value counts; saturated at 2^62).
unsigned long long studyCaseCount(const StudyPlan& plan);
/// More cases than this are refused unless asked for (--yes).
constexpr unsigned long long kStudyCaseLimit = 10000;

/// Tracked points of a run: the header and rows of points.csv.
struct PointHistory {
  std::vector<std::string> columns;  ///< NAME_x, NAME_y, NAME_z, … (without t)
  std::vector<double> t;
  std::vector<std::vector<double>> rows;
};
PointHistory parsePointHistory(const std::string& csvText, const std::string& source);

/// Throws SceneError naming source where a reference cannot give errors for the scene's cases:
/// none of the scene's tracked points among its columns, no rows, times out of order, a value
/// beyond ±1e150 (its squared distances would overflow), or times that do not overlap 0 to t_end.
void checkReference(const PointHistory& ref, const Scene& sc, const std::string& source);
/// plan.reference read (into text) and checked against the scene with these overrides: a
/// regular, non-empty points.csv that checkReference accepts; SceneError otherwise.
PointHistory readReference(const StudyPlan& plan, const std::vector<std::string>& overrides, std::string& text);

/// The errors of a case against the reference, interpolated linearly in t at the case's rows
/// (rows outside the reference's time span are skipped).
void compareWithReference(StudyCase& c, const PointHistory& run, const PointHistory& reference);

/// Mark the completed cases with a finite error that no other such case beats in both wall
/// time and error_max.
void markPareto(std::vector<StudyCase>& cases);

/// The label of each case's point in study.png: its swept values ("dt=1e-3 in_plane=4", each
/// key by its last name, paired keys joined by '+': "nx+ny=16") where there are at most kStudyValueLabels cases,
/// otherwise its case number as in study.csv ("3").
std::vector<std::string> studyPointLabels(const StudyPlan& plan, const std::vector<StudyCase>& cases);
constexpr size_t kStudyValueLabels = 12;

/// study.csv and study.md.
std::string studyCsv(const StudyPlan& plan, const std::vector<StudyCase>& cases);
std::string studyMarkdown(const StudyPlan& plan, const std::vector<StudyCase>& cases, const std::string& referenceNote);

/// Run one case into dir (points.csv, energy.csv, summary.json there); its summary is filled.
void runStudyCase(const StudyPlan& plan, StudyCase& c, const std::string& dir);

/// Run cases[i] for every i in indices on `jobs` threads (each with one OpenMP thread when
/// jobs > 1), into plan.outDir/cases/NNN; done(i) after each. Once plan.stop reads true, the
/// cases not yet started are left "not_started" with a message saying so.
void runStudyCases(const StudyPlan& plan, std::vector<StudyCase>& cases, const std::vector<int>& indices, int jobs,
                   const std::function<void(int)>& done = {});

}  // namespace ancf
