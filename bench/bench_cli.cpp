// Whole-process speed of the `vfd` command (issue 18): each iteration starts
// the built program and waits for it, so start-up, module loading, reading
// and writing are all in the time. Goals: `vfd --version` and `vfd --help`
// under 30 ms and 20 MiB peak; `vfd paint` of a 1280 x 850 photo in the
// impressionist style under 0.25 s.
//
// On a shared machine the wall time follows the load; cpu_ms (user + system
// time of the process, all threads, per run) is the steadier figure.
// Counters: peak_rss_MiB (largest resident set of any iteration, measured by
// the small helper vfd_bench_spawn), shared_objects (objects the dynamic
// loader mapped into the process, dlopen'ed modules included, counted once
// with LD_DEBUG=files) and, for paint, the in-process figures `vfd paint --report` states: run_ms
// (reading the photo to writing the painting) and paint_ms (the layers alone). The photo is the
// bundled still_life_coffee.jpg resized to 1280 x 850 and written as a JPEG; the design is a plane
// with a center and a regular element, scaled to the photo.
//
//   build/bench/vfd_bench_cli          (15 repetitions each; medians reported)
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vfd/images/image_io.hpp"
#include "vfd/images/resize.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct Run {
  double seconds = 0;
  double peak_rss_mib = 0;
  int exit_code = -1;
  double cpu_seconds = 0;  ///< user + system, all threads
};

/// Runs args through vfd_bench_spawn (spawn_rss.cpp), which times it and
/// reports its peak RSS; extraEnv is added to the environment.
Run runProcess(const std::vector<std::string>& args,
               const std::vector<std::string>& extraEnv = {}) {
  std::vector<std::string> all = {VFD_BENCH_SPAWN};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (const std::string& a : all) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<std::string> envStrings(extraEnv);
  for (char** e = environ; *e; ++e) envStrings.emplace_back(*e);
  std::vector<char*> envp;
  for (std::string& e : envStrings) envp.push_back(e.data());
  envp.push_back(nullptr);
  int pipeFds[2];
  Run run;
  if (pipe(pipeFds) != 0) return run;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipeFds[1], 1);
  posix_spawn_file_actions_addclose(&actions, pipeFds[0]);
  pid_t pid = 0;
  const bool spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data()) == 0;
  posix_spawn_file_actions_destroy(&actions);
  close(pipeFds[1]);
  std::string out;
  char buffer[256];
  for (ssize_t n; (n = read(pipeFds[0], buffer, sizeof buffer)) > 0;) out.append(buffer, n);
  close(pipeFds[0]);
  int status = 0;
  if (spawned) waitpid(pid, &status, 0);
  long rssKib = 0;
  if (std::sscanf(out.c_str(), "%lf %ld %d %lf", &run.seconds, &rssKib, &run.exit_code,
                  &run.cpu_seconds) != 4)
    run.exit_code = -1;
  run.peak_rss_mib = rssKib / 1024.0;
  return run;
}

/// Objects the dynamic loader maps into a run of args (the program itself
/// and the kernel's vDSO not counted).
int sharedObjects(const std::vector<std::string>& args) {
  const fs::path log = fs::temp_directory_path() / ("vfd_bench_ld_" + std::to_string(getpid()));
  runProcess(args, {"LD_DEBUG=files", "LD_DEBUG_OUTPUT=" + log.string()});
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(log.parent_path())) {
    if (entry.path().filename().string().rfind(log.filename().string(), 0) != 0) continue;
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line)) {
      const auto at = line.find("file=");
      if (at == std::string::npos) continue;
      const auto end = line.find_first_of(" \t[", at + 5);
      names.insert(line.substr(at + 5, end - at - 5));
    }
    fs::remove(entry.path());
  }
  return static_cast<int>(names.size());
}

void timeProcess(benchmark::State& state, const std::vector<std::string>& args) {
  Run worst;
  double cpu = 0;
  for (auto _ : state) {
    const Run r = runProcess(args);
    if (r.exit_code != 0) {
      state.SkipWithError(("exit code " + std::to_string(r.exit_code)).c_str());
      return;
    }
    state.SetIterationTime(r.seconds);
    worst.peak_rss_mib = std::max(worst.peak_rss_mib, r.peak_rss_mib);
    cpu += r.cpu_seconds;
  }
  state.counters["peak_rss_MiB"] = worst.peak_rss_mib;
  state.counters["cpu_ms"] = benchmark::Counter(cpu * 1e3, benchmark::Counter::kAvgIterations);
  state.counters["shared_objects"] = sharedObjects(args);
}

void BM_VfdVersion(benchmark::State& state) {
  timeProcess(state, {VFD_CLI_PATH, "--version"});
}
void BM_VfdHelp(benchmark::State& state) {
  timeProcess(state, {VFD_CLI_PATH, "--help"});
}
void BM_VfdPaintHelp(benchmark::State& state) {
  timeProcess(state, {VFD_CLI_PATH, "paint", "--help"});
}

/// The 1280 x 850 photo and its design, made once.
struct PaintInputs {
  fs::path dir, photo, design, output, report;
  PaintInputs() {
    dir = fs::temp_directory_path() / ("vfd_bench_cli_" + std::to_string(getpid()));
    fs::create_directories(dir);
    photo = dir / "photo_1280x850.jpg";
    design = dir / "design.json";
    output = dir / "painting.png";
    report = dir / "report.json";
    const vfd::Image source =
        vfd::readImage(fs::path(VFD_SOURCE_DIR) / "images/samples/still_life_coffee.jpg");
    vfd::writeImage(photo, vfd::resize(source, 1280, 850));
    const nlohmann::json d = {
        {"version", 1},
        {"domain", {{"kind", "plane"}, {"size", {1280, 850}}, {"resolution", 128}}},
        {"elements",
         {{{"type", "ccw_center"}, {"at", {450, 380}}},
          {{"type", "regular"}, {"at", {1000, 600}}, {"vector", {0.8, 0.6}}}}}};
    std::ofstream(design) << d.dump(2);
  }
  ~PaintInputs() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

void BM_VfdPaint1280x850Impressionist(benchmark::State& state) {
  static const PaintInputs in;
  const std::vector<std::string> args = {
      VFD_CLI_PATH,    "paint", in.photo.string(),  "--design", in.design.string(), "--style",
      "impressionist", "-o",    in.output.string(), "--report", in.report.string(), "--quiet"};
  timeProcess(state, args);
  // In-process figures of the last run, from its report: run_ms from
  // reading the photo to writing the painting, paint_ms the layers alone.
  std::ifstream report(in.report);
  const nlohmann::json r = nlohmann::json::parse(report, nullptr, false);
  if (!r.is_object()) return;
  state.counters["run_ms"] = r.value("milliseconds", 0.0);
  double layers = 0;
  for (const auto& l : r.value("layers", nlohmann::json::array()))
    layers += l.value("milliseconds", 0.0);
  state.counters["paint_ms"] = layers;
}

constexpr int kRepetitions = 15;

BENCHMARK(BM_VfdVersion)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(4)
    ->Repetitions(kRepetitions)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_VfdHelp)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(4)
    ->Repetitions(kRepetitions)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_VfdPaintHelp)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(4)
    ->Repetitions(kRepetitions)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_VfdPaint1280x850Impressionist)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(kRepetitions)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
