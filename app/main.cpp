// The `vfd` command line (docs/design.md §6): this program only parses the command
// name and prints the version and the list of commands; each command is a
// module (app/CMakeLists.txt, vfd_command) loaded once its name is read, so
// `vfd --version` and `vfd --help` load no image, solver or GUI library.
#include "front.hpp"
#include "vfd/core/utilities/process_memory.hpp"

int main(int argc, char** argv) {
  vfd::keepFreedMemoryForReuse();
  return vfd::cli::dispatch(argc, argv);
}
