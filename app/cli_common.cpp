#include "cli_common.hpp"

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <iostream>
#include <new>
#include <numbers>
#include <set>
#include <sstream>

#include "cli_parse.hpp"
#include "vfd/core/utilities/atomic_file.hpp"
#include "vfd/core/utilities/thread_limit.hpp"

namespace vfd::cli {

namespace {

std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}

bool startsWithFile(const std::string& message, const fs::path& file) {
  if (file.empty()) return false;
  const std::string name = file.string() + ":";
  return message.compare(0, name.size(), name) == 0;
}

}  // namespace

bool registerCommand(Command command) {
  registry().push_back(std::move(command));
  return true;
}

std::vector<Command> commands() {
  std::vector<Command> c = registry();
  std::sort(c.begin(), c.end(), [](const Command& a, const Command& b) {
    return a.order != b.order ? a.order < b.order : a.name < b.name;
  });
  return c;
}

void addCommonOptions(CLI::App& sub, CommonOptions& options) {
  sub.add_option("--seed", options.seed, "Seed of every random choice (same seed, same bytes)")
      ->capture_default_str();
  sub.add_option("--threads", options.threads, "Worker threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub.add_flag("-q,--quiet", options.quiet, "No progress bar and no summary on stdout");
}

int exitCodeOf(const std::exception& e) {
  if (dynamic_cast<const InvalidInputError*>(&e) || dynamic_cast<const IoError*>(&e))
    return kExitBadInput;
  return kExitFailure;
}

std::string inFile(const fs::path& file, const std::string& message,
                   const std::vector<fs::path>& named) {
  if (startsWithFile(message, file)) return oneLine(message);
  for (const auto& n : named)
    if (startsWithFile(message, n)) return oneLine(message);
  return oneLine(file.string() + ": " + message);
}

void requireInputFile(const fs::path& file) {
  std::error_code ec;
  const auto status = fs::status(file, ec);
  if (!fs::exists(status)) throw IoError(file.string() + ": no such file");
  if (fs::is_directory(status)) throw IoError(file.string() + ": is a folder, not a file");
}

void checkOutputs(const std::vector<fs::path>& outputs, const std::vector<fs::path>& inputs) {
  std::set<fs::path> seen;
  for (const auto& out : outputs) {
    if (out.empty()) continue;
    const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
      throw IoError(out.string() + ": folder " + dir.string() + " does not exist");
    if (fs::is_directory(out, ec)) throw IoError(out.string() + ": is a folder");
    refuseOverwrite(out, inputs);
    for (const auto& in : inputs)  // also before the input exists as a file (lexically)
      if (!in.empty() &&
          fs::absolute(in).lexically_normal() == fs::absolute(out).lexically_normal())
        throw InvalidInputError(out.string() + ": refusing to overwrite an input file");
    if (!seen.insert(fs::absolute(out).lexically_normal()).second)
      throw InvalidInputError(out.string() + ": given for two different outputs");
  }
}

// ---------------------------------------------------------------- progress

ProgressBar::ProgressBar(bool quiet)
    : ProgressBar(stderr, !quiet && ::isatty(STDERR_FILENO) == 1, std::chrono::seconds(1)) {}

ProgressBar::ProgressBar(std::FILE* out, bool enabled, std::chrono::milliseconds delay)
    : out_(out),
      enabled_(enabled),
      delay_(delay),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressBar::~ProgressBar() {
  finish();
}

ProgressFn ProgressBar::callback() {
  return [this](double fraction, const std::string& stage) { update(fraction, stage); };
}

void ProgressBar::update(double fraction, const std::string& stage) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  // Only for work longer than a second, redrawn at most 10 times a second.
  if (now - start_ < delay_) return;
  if (drawn_ && now - last_draw_ < std::chrono::milliseconds(100) && fraction < 1.0) return;
  last_draw_ = now;
  const double f = std::clamp(fraction, 0.0, 1.0);
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(f * kWidth + 0.5);
  std::string bar = "\r[" + std::string(filled, '#') + std::string(kWidth - filled, '.') + "] ";
  char pct[8];
  std::snprintf(pct, sizeof pct, "%3d%%", static_cast<int>(f * 100 + 0.5));
  bar += pct;
  bar += " " + stage.substr(0, 40) + "\x1b[K";
  std::fputs(bar.c_str(), out_);
  std::fflush(out_);
  drawn_ = true;
}

void ProgressBar::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (drawn_) {
    std::fputs("\r\x1b[K", out_);
    std::fflush(out_);
    drawn_ = false;
  }
}

// ---------------------------------------------------------------- main

int run(int argc, char** argv) {
  CLI::App app("", "vfd");
  configureTopLevel(app);
  std::deque<CommonOptions> common;  // stable addresses
  std::vector<std::pair<CLI::App*, Action>> actions;
  for (const Command& c : commands()) {
    CLI::App* sub = app.add_subcommand(c.name, c.summary);
    common.emplace_back();
    addCommonOptions(*sub, common.back());
    actions.emplace_back(sub, c.setup(*sub, common.back()));
  }
  if (const int code = parseCommandLine(app, argc, argv); code >= 0) return code;
  for (size_t i = 0; i < actions.size(); ++i) {
    auto& [sub, action] = actions[i];
    if (!sub->parsed()) continue;
    // --threads N caps every thread count core resolves, the defaults too
    // (painterly's workers and OpenCV's pool in its paper filters are sized
    // from it, OpenImageIO's pools are capped per file).
    setThreadLimit(common[i].threads);
    try {
      action();
      return kExitOk;
    } catch (const std::bad_alloc&) {
      printError("out of memory");
      return kExitFailure;
    } catch (const std::exception& e) {
      printError(e.what());
      return exitCodeOf(e);
    }
  }
  return kExitOk;
}

CameraOptions parseView(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size() || !std::isfinite(v.back())) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InvalidInputError("--view: \"" + text + "\" is not azimuth,elevation[,distance]");
    }
  }
  if (v.size() < 2 || v.size() > 3 || !(std::abs(v[1]) < 90.0) || (v.size() == 3 && v[2] < 0))
    throw InvalidInputError("--view: \"" + text +
                            "\" needs azimuth,elevation[,distance] with |elevation| < 90 "
                            "degrees and distance >= 0");
  CameraOptions camera;
  camera.azimuth = v[0] * std::numbers::pi / 180.0;
  camera.elevation = v[1] * std::numbers::pi / 180.0;
  if (v.size() == 3) camera.distance_diagonals = v[2];
  return camera;
}

}  // namespace vfd::cli
