// `ancf plot`: a CSV file's columns against its first one, as a PNG line chart.
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

namespace ancf::cli {

int plotCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
struct CommandSpec;
/// The options of `ancf plot` (Options.hpp).
const CommandSpec& plotSpec();

}  // namespace ancf::cli
