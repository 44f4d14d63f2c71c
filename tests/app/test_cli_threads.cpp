// `--threads N` means N (issue 16): a `vfd design` run on a mesh with edits
// (it loads CHOLMOD and with it the BLAS) never has more than N threads alive
// at once beside the main thread's one helper at most, and `--threads 1` and
// `--threads 2` write the same report. The threads are counted from
// /proc/<pid>/task of the running command, polled until it exits: a thread
// pool that lives as long as the process (OpenBLAS starts one when it is
// loaded) is always seen; a short-lived worker may slip between two polls,
// so the count is a lower bound and the test can only fail for a real excess.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <regex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "test_support.hpp"

namespace vfd::test {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

int liveThreads(pid_t pid) {
  std::error_code ec;
  int n = 0;
  for (fs::directory_iterator it("/proc/" + std::to_string(pid) + "/task", ec), end;
       !ec && it != end; it.increment(ec))
    ++n;
  return n;
}

struct WatchedRun {
  int exit_code = -1;
  int max_threads = 0;
};

// Runs `vfd args...` with stdout and stderr discarded, counting its threads.
WatchedRun runWatched(const std::vector<std::string>& args) {
  std::vector<std::string> all{VFD_CLI_PATH};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  WatchedRun run;
  int status = 0;
  for (;;) {
    run.max_threads = std::max(run.max_threads, liveThreads(pid));
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return run;
}

std::string masked(const fs::path& report) {
  return std::regex_replace(readFile(report), std::regex(R"("milliseconds": [0-9.eE+-]+)"),
                            "\"milliseconds\": 0");
}

TEST(CliThreads, ThreadsOneMeansOneWorkerAtMostAndTheSameReportAsTwo) {
  const TempDir dir("threads");
  const std::string mesh = (sourceDir() / "meshes/bunny_small.obj").string();
  json doc = {{"version", 1},
              {"domain", {{"kind", "mesh"}, {"path", mesh}, {"subdivide", 1}}},
              {"elements", json::parse(R"([
                {"type": "source", "at": [-0.2, 8.6, -0.6]},
                {"type": "sink", "at": [-3.1, 2.1, -0.3]},
                {"type": "ccw_center", "at": [3.5, 3.0, -0.75]},
                {"type": "saddle", "at": [0.7, 3.6, 3.7]},
                {"type": "saddle", "at": [-2.0, 5.0, 2.5]}])")}};
  writeFile(dir / "plain.json", doc.dump());
  ASSERT_EQ(runVfd({"design", "-q", (dir / "plain.json").string(), "--report",
                    (dir / "plain_report.json").string()})
                .exit_code,
            0);
  const json plain = json::parse(readFile(dir / "plain_report.json"));
  const json& s = plain["singularities"];
  ASSERT_GE(s.size(), 3u);
  // Edits that load the solvers: a cancellation of the first +1/-1 pair, a
  // smoothing and a reflection in disks about two singularities.
  int plus = -1, minus = -1;
  for (size_t i = 0; i < s.size(); ++i) {
    const std::string t = s[i]["type"];
    if (plus < 0 && t != "saddle") plus = static_cast<int>(i);
    if (minus < 0 && t == "saddle") minus = static_cast<int>(i);
  }
  ASSERT_GE(plus, 0);
  ASSERT_GE(minus, 0);
  doc["edits"] = json::array(
      {{{"op", "cancel"}, {"singularities", {s[plus]["position"], s[minus]["position"]}}},
       {{"op", "smooth"}, {"region", {{"disk", {{"center", s[0]["position"]}, {"radius", 1.0}}}}}},
       {{"op", "reflect"},
        {"axis", 0.3},
        {"region", {{"disk", {{"center", s[1]["position"]}, {"radius", 1.0}}}}}}});
  writeFile(dir / "edits.json", doc.dump());
  int limit[3] = {0, 2, 3};  // --threads N: at most N + 1 threads seen
  std::string reports[3];
  for (int n : {1, 2}) {
    SCOPED_TRACE(testing::Message() << "--threads " << n);
    const fs::path report = dir / ("report" + std::to_string(n) + ".json");
    const WatchedRun run = runWatched({"design", "--threads", std::to_string(n), "-q",
                                       (dir / "edits.json").string(), "--report", report.string()});
    ASSERT_EQ(run.exit_code, 0);
    EXPECT_GE(run.max_threads, 1);
    EXPECT_LE(run.max_threads, limit[n]);
    reports[n] = masked(report);
    const json r = json::parse(reports[n]);
    ASSERT_EQ(r["edits"].size(), 3u);
    for (const json& e : r["edits"]) EXPECT_TRUE(e["ok"].get<bool>()) << e.dump();
  }
  EXPECT_EQ(reports[1], reports[2]);
}

// The image commands at --threads 1: painterly's workers, ours and
// OpenBLAS's (loaded with the solvers of the design) start no worker beside
// the main thread's one at most. Bundled inputs only.
TEST(CliThreads, PaintHatchAndTexsynthAtThreadsOneStartOneWorkerAtMost) {
  const TempDir dir("threads_images");
  const fs::path photo = sourceDir() / "images/samples/cat_chelsea.png";
  const fs::path exemplar = sourceDir() / "images/samples/grass_gray.png";
  const std::string mesh = (sourceDir() / "meshes/bunny_small.obj").string();
  writeFile(dir / "mesh.json", json{{"version", 1},
                                    {"domain", {{"kind", "mesh"}, {"path", mesh}}},
                                    {"elements", json::parse(R"([
                                      {"type": "source", "at": [-0.2, 8.6, -0.6]},
                                      {"type": "ccw_center", "at": [3.5, 3.0, -0.75]}])")}}
                                   .dump());
  writeFile(dir / "plane.json",
            json{{"version", 1},
                 {"domain", {{"kind", "plane"}, {"size", {256, 256}}, {"resolution", 64}}},
                 {"elements", json::parse(R"([
                                       {"type": "source", "at": [80, 100]},
                                       {"type": "ccw_center", "at": [180, 150]}])")}}
                .dump());
  const std::vector<std::pair<std::string, std::vector<std::string>>> runs = {
      {"paint",
       {"paint", "--threads", "1", "-q", "--direction", "gradient", photo.string(), "-o",
        (dir / "paint.png").string()}},
      {"hatch",
       {"hatch", "--threads", "1", "-q", "--design", (dir / "mesh.json").string(), "--size",
        "256x256", "-o", (dir / "hatch.png").string()}},
      {"texsynth",
       {"texsynth", "--threads", "1", "-q", "--design", (dir / "plane.json").string(), "--exemplar",
        exemplar.string(), "--size", "96x96", "-o", (dir / "texsynth.png").string()}}};
  for (const auto& [name, args] : runs) {
    SCOPED_TRACE(name);
    const WatchedRun run = runWatched(args);
    ASSERT_EQ(run.exit_code, 0);
    EXPECT_GE(run.max_threads, 1);
    EXPECT_LE(run.max_threads, 2);
    EXPECT_GT(fs::file_size(dir / (name + ".png")), 1000u);
  }
}

}  // namespace
}  // namespace vfd::test
