// pulls.csv: the pull events of a run (solve/Pull.hpp), one a row, in time order:
//   t,event,element,xi,eta,target_x,target_y,target_z,k,c
// t [s], event start | move | release, the material point (element, ξ, η), the target [m, world
// frame], stiffness k [N/m] and damping c [N·s/m], every number with 17 significant digits so
// that a run replayed from the file (`ancf run --replay-pulls`) is bit-identical to the one
// recorded. Written only by runs that had pulls.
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

/// Writes dir/pulls.csv when the run ends, if it had pulls.
class PullsOutput : public RunObserver {
 public:
  explicit PullsOutput(std::string dir) : dir_(std::move(dir)) {}
  void finished(const Simulation& sim, const RunSummary&) override;

 private:
  std::string dir_;
};

}  // namespace ancf
