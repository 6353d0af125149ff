// A folder belongs to one run or study (docs/reliability.md, "One run or study per folder").
// While it runs it holds the folder's lock (OutputLock), and it keeps DIR/.ancf-manifest, the
// list of every file it writes there, each name added before its file is made. A new run into
// the folder first removes exactly the files of the previous manifest, so nothing of an earlier
// run stays beside the new files (a stale checkpoint.json, pulls.csv, plots/, surface_NNNNN.vtp beyond the
// new series, cases/NNN of a bigger study). A folder that holds files of the kinds the new run
// writes which no manifest names (an older ancf's, or put there by hand) is refused, and so is
// an output that would overwrite or remove one of the command's inputs. A resumed run continues
// the manifest of its checkpoint's run, and is refused where the folder's files are another run's.
//
// The manifest is text, one line each: "# ancf manifest 1", "# run ID" (16 hex digits, also in
// the run's checkpoint.json), "# by WHAT", then one path per line relative to the folder; a
// path ending in "/" is a folder that belongs wholly to this one (a study's cases/NNN/).
#pragma once
#include <fstream>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "OutputLock.hpp"

namespace ancf {

/// An output that would overwrite or remove one of the command's inputs: a usage error.
class OutputIsAnInput : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// An input of a command: what it is ("the scene", "the reference") and its path.
struct CommandInput {
  std::string role, path;
};

/// Throws OutputIsAnInput where the output path names the same existing file as an input (a
/// link, a relative path, ./x and x alike). Every command checks each output file with this.
void refuseOverwritingInputs(const std::string& output, const std::vector<CommandInput>& inputs);

/// The kinds of files a writer owns in its folder, for the check of files that no manifest
/// names: plain names, "prefix*suffix" patterns, and "sub/" for everything under a subfolder.
extern const std::vector<std::string> kRunFileKinds;  ///< points.csv, energy.csv, summary.json, checkpoint.json, plots/
extern const std::vector<std::string> kVtkSeriesFileKinds;  ///< run.pvd, surface_*.vtp, nodes_*.vtp, bodies_*.vtp
extern const std::vector<std::string> kStudyFileKinds;      ///< study.csv, .md, .png, reference/, cases/

class OutputFolder {
 public:
  static constexpr const char* kManifest = ".ancf-manifest";

  /// A new run or study into dir (created): takes the lock, refuses (OutputIsAnInput) where a
  /// file it would overwrite or remove is an input, refuses (std::runtime_error, with the names)
  /// where dir holds files of `kinds` that the previous manifest does not name, then removes the
  /// previous manifest's files and starts its own manifest. `what` names the run in the lock
  /// and the manifest ("scene pendulum-1element").
  OutputFolder(const std::string& dir, const std::string& what, const std::vector<std::string>& kinds,
               const std::vector<CommandInput>& inputs);
  /// The folder of a checkpointed run, continued: takes the lock and checks that the folder's
  /// manifest is that of the checkpoint's run `run` (SceneError with a sentence otherwise; a
  /// checkpoint and a folder from before manifests, both without a run id, are accepted).
  static std::unique_ptr<OutputFolder> resume(const std::string& dir, const std::string& what, const std::string& run);

  /// Adds a path (relative to the folder; "sub/" for a folder of its own) to the manifest, before
  /// the file is made; a path already there is not repeated. Throws where it cannot be written.
  void add(const std::string& path);
  const std::string& dir() const { return dir_; }
  /// The run's identity: in the manifest and in its checkpoints.
  const std::string& run() const { return run_; }

 private:
  OutputFolder(const std::string& dir, const std::string& what);
  void start(const std::string& what);
  OutputLock lock_;
  std::string dir_, run_;
  std::set<std::string> names_;
  std::ofstream manifest_;
};

}  // namespace ancf
