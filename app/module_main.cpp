// The entry point of a command module (app/CMakeLists.txt, vfd_command): the
// front (front.cpp) calls it with the whole command line once it has read the
// command's name; the commands compiled into the module have registered
// themselves (cli_common.hpp) and run() parses, runs and reports as always.
#include "cli_common.hpp"

// The name is the module interface (front.cpp looks it up by name, with C
// linkage), not a project function: hence not camelBack.
// NOLINTNEXTLINE(readability-identifier-naming)
extern "C" __attribute__((visibility("default"))) int vfd_command_main(int argc, char** argv) {
  return vfd::cli::run(argc, argv);
}
