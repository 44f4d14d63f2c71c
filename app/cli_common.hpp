#pragma once
// Pieces every `vfd` subcommand shares: the command registry, the common
// options (--seed, --threads, --quiet), error handling with exit codes, input
// and output file checks, and the progress bar.
//
// Adding a subcommand: create app/cmd_<name>.cpp, add it to app/CMakeLists.txt
// and register it there with
//   [[maybe_unused]] const bool registered = vfd::cli::registerCommand(
//       {"name", "one-line summary", order, [](CLI::App& sub, const CommonOptions& common) {
//          ... sub.add_option(...) ...;
//          return [&common, ...] { ... do the work, throw on failure ... };
//        }});
// The action runs after parsing; it reports failures by throwing (see exit codes).
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/progress.hpp"
#include "vfd/render/rasterizer.hpp"

namespace vfd::cli {

namespace fs = std::filesystem;

/// Exit codes (docs/design.md §6).
inline constexpr int kExitOk = 0;
/// Failure at run time (SolverError, EditError, out of memory, ...).
inline constexpr int kExitFailure = 1;
/// Bad usage or bad input (CLI11 parse errors, InvalidInputError, IoError).
inline constexpr int kExitBadInput = 2;

/// Options every subcommand takes.
struct CommonOptions {
  /// Seed of every random choice: the same seed gives the same bytes.
  std::uint64_t seed = 1;
  /// Worker threads; 0 = all cores.
  int threads = 0;
  /// No progress bar and no summary on stdout.
  bool quiet = false;
};

/// Adds --seed, --threads and --quiet to a subcommand.
void addCommonOptions(CLI::App& sub, CommonOptions& options);

/// The work of a subcommand, run after the command line is parsed. Throws on
/// failure; main maps the exception to an exit code and one `error:` line.
using Action = std::function<void()>;
/// Adds the subcommand's options to `sub` and returns its action. `common`
/// outlives the action and is filled in by the time the action runs.
using Setup = std::function<Action(CLI::App& sub, const CommonOptions& common)>;

struct Command {
  std::string name;
  std::string summary;
  /// Position in `vfd --help` (smaller first).
  int order = 100;
  Setup setup;
};

/// Adds a subcommand to the registry (call from a namespace-scope initialiser
/// in the command's own file). Returns true.
bool registerCommand(Command command);
/// Registered subcommands sorted by order, then name.
std::vector<Command> commands();

/// Parses argv and runs the selected subcommand. Prints help/version to
/// stdout, and on failure exactly one line `error: <file>: <problem>` to
/// stderr. Returns the exit code.
int run(int argc, char** argv);

/// Exit code for an exception thrown by an action.
int exitCodeOf(const std::exception& e);

/// `message` as one line prefixed with `file: `, unless it already starts with
/// the name of that file or of one of `named` (messages from writers and loaders
/// name their own file).
std::string inFile(const fs::path& file, const std::string& message,
                   const std::vector<fs::path>& named = {});

/// Runs f; a vfd::Error it throws is rethrown as the same type with its message
/// passed through inFile(file, ..., named).
template <class F>
auto withFile(const fs::path& file, const std::vector<fs::path>& named, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InvalidInputError& e) {
    throw InvalidInputError(inFile(file, e.what(), named));
  } catch (const IoError& e) {
    throw IoError(inFile(file, e.what(), named));
  } catch (const SolverError& e) {
    throw SolverError(inFile(file, e.what(), named));
  } catch (const EditError& e) {
    throw EditError(inFile(file, e.what(), named));
  }
}

/// Parses --view "azimuth,elevation[,distance]": degrees (azimuth about +y
/// from +z towards +x, elevation above the xz-plane, |elevation| < 90) and the
/// eye's distance from the mesh's centre in bounding-box diagonals (0 or
/// absent: fit the mesh). Throws InvalidInputError naming --view.
CameraOptions parseView(const std::string& text);

/// Help text of --view (the same on every command that draws a mesh).
inline constexpr const char* kViewHelp =
    "Mesh domains: the view as azimuth,elevation[,distance] (degrees about +y from +z, above "
    "the xz-plane; distance in bounding-box diagonals, default: fit the mesh)";

/// Checks an input file exists and is a regular file: IoError "<file>: ..." otherwise.
void requireInputFile(const fs::path& file);

/// Checks the outputs before any work is done: each folder exists (IoError),
/// no output is one of the inputs (refuseOverwrite) or repeats another output
/// (InvalidInputError). Empty paths are skipped.
void checkOutputs(const std::vector<fs::path>& outputs, const std::vector<fs::path>& inputs);

/// A progress bar on stderr for work longer than a second. Draws nothing when
/// stderr is not a terminal or when quiet; erases itself when done.
class ProgressBar {
 public:
  explicit ProgressBar(bool quiet);
  /// Draws on `out` when `enabled`, once the work has run for `delay`.
  ProgressBar(std::FILE* out, bool enabled, std::chrono::milliseconds delay);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Callback for library functions (thread-safe).
  ProgressFn callback();
  /// Erases the bar (if drawn).
  void finish();

 private:
  void update(double fraction, const std::string& stage);

  std::FILE* out_ = stderr;
  bool enabled_ = false;
  bool drawn_ = false;
  std::chrono::milliseconds delay_{1000};
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::mutex mutex_;
};

}  // namespace vfd::cli
