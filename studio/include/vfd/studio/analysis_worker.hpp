#pragma once
// The studio's analysis runs off the UI thread: one worker builds the field
// of the newest submitted document, applies its edits and analyses it (the
// `vfd design` pipeline, so the view shows what the command line computes),
// then publishes an immutable Snapshot. Submitting replaces any request that
// has not started (the latest request wins); the UI takes the newest snapshot
// each frame and never waits, except in scripts and tests (waitIdle).
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "design_run.hpp"
#include "vfd/core/document/design.hpp"
#include "vfd/core/field/field_grid.hpp"

namespace vfd::studio {

struct Snapshot {
  /// The document revision it was computed from.
  std::uint64_t revision = 0;
  /// Field, edits and topology; null when the computation failed.
  std::shared_ptr<const cli::DesignRun> run;
  /// Why it failed (one line), empty on success.
  std::string error;
  /// Plane/image domains: the edited field sampled on a grid over the domain
  /// (longer side kFlowGridSize, the domain's aspect), what the flow view
  /// advects along (interpolated by the GPU); and the median length of its
  /// valid vectors.
  FieldGrid grid;
  double grid_median = 0.0;
  /// Wall time of the computation in milliseconds: all of it, and the share
  /// of the flow grid's sampling.
  double ms = 0.0;
  double grid_ms = 0.0;
  static constexpr int kFlowGridSize = 256;
};

class AnalysisWorker {
 public:
  /// `threads`: worker threads of the field building and analysis (0 = all).
  explicit AnalysisWorker(int threads = 0);
  ~AnalysisWorker();
  AnalysisWorker(const AnalysisWorker&) = delete;
  AnalysisWorker& operator=(const AnalysisWorker&) = delete;

  /// Requests the analysis of `design` (revisions increase). `file` names the
  /// document in error messages.
  void submit(std::uint64_t revision, Design design, std::filesystem::path file);
  /// The newest finished snapshot (null before the first).
  std::shared_ptr<const Snapshot> latest() const;
  /// Blocks until every submitted request is done.
  void waitIdle();
  /// True while a request is pending or running.
  bool busy() const;

 private:
  void loop();

  struct Request {
    std::uint64_t revision = 0;
    Design design;
    std::filesystem::path file;
  };
  int threads_ = 0;
  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::optional<Request> pending_;
  bool running_ = false;
  bool stop_ = false;
  std::shared_ptr<const Snapshot> latest_;
  std::thread thread_;
};

}  // namespace vfd::studio
