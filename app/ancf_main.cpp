// Entry point of the `ancf` command line; everything it does lives in Cli.cpp.
#include <iostream>

#include "Cli.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return ancf::cli::run(args, std::cin, std::cout, std::cerr);
}
