// The `vfd` command line (docs/design.md §6). Subcommands register themselves from
// their own files (cmd_*.cpp); see cli_common.hpp.
#include "cli_common.hpp"
#include "vfd/core/utilities/process_memory.hpp"

int main(int argc, char** argv) {
  vfd::keepFreedMemoryForReuse();
  return vfd::cli::run(argc, argv);
}
