// The `ancf` command line: run, eval, validate, schema (and render, where built with VTK).
// Exit codes: 0 success, 1 usage error, 2 bad scene or request, 3 failed analysis,
// 4 other errors (a missing tool, a file that cannot be written, an internal error).
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

namespace ancf::cli {

enum Exit : int { Ok = 0, Usage = 1, BadScene = 2, AnalysisFailed = 3, Internal = 4 };

/// Run the command line with arguments (without the program name); output to out/err.
int run(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);

}  // namespace ancf::cli
