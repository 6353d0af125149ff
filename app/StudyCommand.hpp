// `ancf study SCENE --sweep KEY=V1,V2,… …`: the speed–accuracy trade of a scene, measured
// (core/run/Study.hpp), with study.csv, study.md and study.png; cases over local threads
// (--jobs) and, launched by mpirun, over MPI ranks.
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

namespace ancf::cli {

int studyCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

struct CommandSpec;
/// The options of `ancf study` (Options.hpp).
const CommandSpec& studySpec();

}  // namespace ancf::cli
