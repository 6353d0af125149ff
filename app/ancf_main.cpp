// Entry point of the `ancf` command line; everything it does lives in Cli.cpp.
#include <csignal>
#include <iostream>

#include "Cli.hpp"

int main(int argc, char** argv) {
  // Past a file size limit (ulimit -f) a write fails with EFBIG ("File too large", exit 4 with
  // complete files) instead of killing the program by SIGXFSZ mid-row (issue 23, item 16).
  std::signal(SIGXFSZ, SIG_IGN);
  std::vector<std::string> args(argv + 1, argv + argc);
  return ancf::cli::run(args, std::cin, std::cout, std::cerr);
}
