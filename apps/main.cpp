// omni3d: the command line. Thin: parses flags and calls the libraries.
#include <CLI/CLI.hpp>
#include <iostream>

#include "omni3d/io/error.h"

int main(int argc, char** argv) {
  CLI::App app{"omni3d: simulation and evaluation of omnidirectional stereo sensors"};
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
