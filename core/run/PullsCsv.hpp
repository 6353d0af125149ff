// pulls.csv: the pull events of a run (solve/Pull.hpp), one a row, in time order:
//   t,event,element,xi,eta,target_x,target_y,target_z,k,c
// t [s], event start | move | release, the material point (element, ξ, η), the target [m, world
// frame], stiffness k [N/m] and damping c [N·s/m], every number with 17 significant digits so
// that a run replayed from the file (`ancf run --replay-pulls`) is bit-identical to the one
// recorded. Written only by runs that had pulls.
// edits.csv: the live edits of a run (run/LiveEdits.hpp), one a row, in time order:
//   t,edit,value_1,value_2,value_3
// edit gravity (g_x, g_y, g_z [m/s²]), load_scale (s, 0, 0) or damping (α [1/s], β [s], 0), 17
// significant digits (`ancf run --replay-edits`). Written only by runs that had edits.
#pragma once
#include <string>
#include <vector>

#include "Simulation.hpp"

namespace ancf {

/// The file's header line (without the newline).
extern const char* const kPullsCsvHeader;

/// Writes the events into path atomically; throws std::runtime_error where it cannot.
void writePullsCsv(const std::string& path, const std::vector<PullEvent>& events);

/// Reads a pulls.csv; throws SceneError with "path:line: ..." for a bad header, row, event name,
/// number, or events out of time order.
std::vector<PullEvent> readPullsCsv(const std::string& path);

/// edits.csv's header line (without the newline).
extern const char* const kEditsCsvHeader;

/// Writes the edits into path atomically; throws std::runtime_error where it cannot.
void writeEditsCsv(const std::string& path, const std::vector<LiveEdit>& edits);

/// Reads an edits.csv; throws SceneError with "path:line: ..." as readPullsCsv does.
std::vector<LiveEdit> readEditsCsv(const std::string& path);

/// Writes dir/pulls.csv when the run ends, if it had pulls, and dir/edits.csv, if it had edits.
class PullsOutput : public RunObserver {
 public:
  explicit PullsOutput(std::string dir) : dir_(std::move(dir)) {}
  void finished(const Simulation& sim, const RunSummary&) override;

 private:
  std::string dir_;
};

}  // namespace ancf
