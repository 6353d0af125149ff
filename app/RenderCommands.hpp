// The headless rendering side of the `ancf` command line: `ancf render` (PNG or movie) and the
// `--vtk DIR` / `--plots` outputs of `ancf run`.
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

#include "Run.hpp"

namespace ancf::cli {

/// `ancf render SCENE (--png FILE | --movie FILE) [options]`.
int renderCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
struct CommandSpec;
/// The options of `ancf render` (Options.hpp).
const CommandSpec& renderSpec();

/// Outputs of `ancf run` that need render/: VTK series and PNG plots.
struct RunExtras {
  std::string vtkDir;  ///< empty: none
  bool plots = false;
};

/// Runs the scene with the extras attached (from a checkpoint where from is given), each folder
/// claimed first (OutputFolder: the lock, the manifest, the scene never overwritten); plots go
/// to OUTDIR/plots.
RunSummary runWithExtras(const Scene& sc, const RunOptions& base, const RunExtras& extras, std::ostream& err,
                         const Checkpoint* from = nullptr);

}  // namespace ancf::cli
