// heed: the program. Everything lives in the libraries; this only hands over argv.
#include <iostream>

#include "cli/cli.hpp"

int main(int argc, char** argv) {
  heed::cli::Io io{std::cin, std::cout, std::cerr, 0, 1, 2};
  return heed::cli::run(argc, argv, io);
}
