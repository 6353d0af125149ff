// `ancf bench`: the element kernels, the solvers and the thread scaling timed on this machine
// (core/run/Bench.hpp).
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

namespace ancf::cli {

int benchCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
struct CommandSpec;
/// The options of `ancf bench` (Options.hpp).
const CommandSpec& benchSpec();

}  // namespace ancf::cli
