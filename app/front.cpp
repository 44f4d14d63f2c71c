#include "front.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli_parse.hpp"
#include "vfd/core/utilities/module_loader.hpp"

namespace vfd::cli {

namespace {

struct CommandEntry {
  const char* name;
  const char* summary;
  int order;
};

// {"name", "summary", order}, generated from app/CMakeLists.txt.
constexpr CommandEntry kCommands[] = {
#include "vfd_commands.inc"
};

/// Restarts this program with glibc's malloc asking for transparent huge
/// pages (the tunable glibc.malloc.hugetlb=1, read only at start-up), unless
/// the environment already sets that tunable. A command touches tens of MiB of
/// fresh image buffers; with 2 MiB pages the kernel takes ~500 times fewer
/// page faults, which on a virtual machine is most of what reading a photo or
/// painting it costs (a 1280 x 850 paint: 10 000 faults become ~2 500, ~80 ms
/// less; bench/bench_cli.cpp). Returns only when the restart is not done.
void restartWithHugePages(char** argv) {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables && std::strstr(tunables, "glibc.malloc.hugetlb")) return;
  std::string value = "glibc.malloc.hugetlb=1";
  if (tunables && *tunables) value = std::string(tunables) + ":" + value;
  if (::setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  ::execv("/proc/self/exe", argv);  // returns only on failure (e.g. no /proc)
  if (tunables)
    ::setenv("GLIBC_TUNABLES", tunables, 1);
  else
    ::unsetenv("GLIBC_TUNABLES");
}

/// The thread pools of libraries read their size from the environment when
/// they are loaded, so it is set here, before a command's module (and with it
/// CHOLMOD and the BLAS) is loaded, unless the user set it: OpenBLAS starts
/// (cores - 1) pool threads in its constructor, which later calls can only
/// park. OpenBLAS is kept at one thread whatever --threads says: its threaded
/// products split sums by the thread count, and `--threads 1` and
/// `--threads 2` must give the same bytes (core's own parallel loops do).
/// OpenMP (CHOLMOD may use it) gets --threads N when N is given.
void limitLibraryThreads(int argc, char** argv) {
  ::setenv("OPENBLAS_NUM_THREADS", "1", 0);
  std::string n;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") break;
    if (a == "--threads" && i + 1 < argc) n = argv[i + 1];
    if (a.rfind("--threads=", 0) == 0) n = a.substr(10);
  }
  if (!n.empty() && n != "0" && n.find_first_not_of("0123456789") == std::string::npos)
    ::setenv("OMP_NUM_THREADS", n.c_str(), 0);
}

}  // namespace

int dispatch(int argc, char** argv) {
  // The same top-level parser as every module's (cli_common.cpp, run), so
  // usage errors read the same whichever side finds them.
  CLI::App app("", "vfd");
  configureTopLevel(app);
  std::vector<CommandEntry> commands(std::begin(kCommands), std::end(kCommands));
  std::stable_sort(commands.begin(), commands.end(),
                   [](const CommandEntry& a, const CommandEntry& b) { return a.order < b.order; });
  for (const CommandEntry& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.summary);
    sub->set_help_flag();   // `vfd NAME --help` is the module's
    sub->prefix_command();  // everything after the name is the module's
  }
  if (const int code = parseCommandLine(app, argc, argv); code >= 0) return code;
  const std::string name = app.get_subcommands().front()->get_name();
  restartWithHugePages(argv);
  limitLibraryThreads(argc, argv);
  using Main = int (*)(int, char**);
  Main main = nullptr;
  try {
    main = reinterpret_cast<Main>(moduleSymbol("libvfd_cmd_" + name + ".so", "vfd_command_main"));
  } catch (const std::exception& e) {
    printError(e.what());
    return 1;
  }
  return main(argc, argv);
}

}  // namespace vfd::cli
