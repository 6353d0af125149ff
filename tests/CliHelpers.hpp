// The CLI run in process by the tests: its exit code and what it printed.
#pragma once
#include <sstream>
#include <string>
#include <vector>

#include "Cli.hpp"

namespace ancf::test {

struct CliResult {
  int code;
  std::string out, err;
};

/// `ancf ARGS` with input on stdin, in this process (cli::run).
inline CliResult ancfCli(const std::vector<std::string>& args, const std::string& input = "") {
  std::istringstream in(input);
  std::ostringstream out, err;
  const int code = cli::run(args, in, out, err);
  return {code, out.str(), err.str()};
}

}  // namespace ancf::test
