// `ancf modes`: free-vibration frequencies and mode shapes of a scene (core/solve/Modes).
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

namespace ancf::cli {

int modesCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
struct CommandSpec;
/// The options of `ancf modes` (Options.hpp).
const CommandSpec& modesSpec();

}  // namespace ancf::cli
