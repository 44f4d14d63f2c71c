#include "vfd/studio/analysis_worker.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <utility>
#include <vector>

#include "vfd/core/document/design_field_cache.hpp"
#include "vfd/core/field/sample_grid.hpp"
#include "vfd/render/display_field.hpp"

namespace vfd::studio {

namespace {

bool sameDomain(const Design& a, const Design& b) {
  return a.domain.kind == b.domain.kind && a.domain.size == b.domain.size &&
         a.domain.resolution == b.domain.resolution && a.domain.subdivide == b.domain.subdivide &&
         a.resolvedPath() == b.resolvedPath();
}

void sampleFlowGrid(Snapshot& s, int threads) {
  const cli::DesignRun& run = *s.run;
  if (run.design.domain.kind == Domain::Kind::Mesh) return;
  const Vec2 size = run.designed.size;
  const double longer = std::max(size.x(), size.y());
  const int w =
      std::max(1, static_cast<int>(std::lround(Snapshot::kFlowGridSize * size.x() / longer)));
  const int h =
      std::max(1, static_cast<int>(std::lround(Snapshot::kFlowGridSize * size.y() / longer)));
  SampleGridOptions options;
  options.threads = threads;
  // The flow follows the direction; only the field's zeros slow it
  // (render/display_field.hpp).
  s.grid = sampleFieldGrid(displayField(run.designed.field), w, h, options);
  std::vector<float> lengths;
  lengths.reserve(s.grid.data.size());
  for (std::size_t k = 0; k < s.grid.data.size(); ++k)
    if (s.grid.valid[k]) lengths.push_back(s.grid.data[k].norm());
  if (lengths.empty()) return;
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  s.grid_median = lengths[lengths.size() / 2];
}

}  // namespace

AnalysisWorker::AnalysisWorker(int threads) : threads_(threads), thread_([this] { loop(); }) {}

AnalysisWorker::~AnalysisWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void AnalysisWorker::submit(std::uint64_t revision, Design design, std::filesystem::path file) {
  {
    std::lock_guard lock(mutex_);
    pending_ = Request{revision, std::move(design), std::move(file)};
  }
  wake_.notify_all();
}

std::shared_ptr<const Snapshot> AnalysisWorker::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

void AnalysisWorker::waitIdle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return !pending_ && !running_; });
}

bool AnalysisWorker::busy() const {
  std::lock_guard lock(mutex_);
  return pending_.has_value() || running_;
}

void AnalysisWorker::loop() {
  std::shared_ptr<const cli::DesignRun> previous;  // its domain mesh is reused
  // The unchanged elements' polar maps and the smoothest factorisation of
  // that mesh, kept across drags (the same field as without).
  DesignFieldCache cache;
  for (;;) {
    Request request;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || pending_.has_value(); });
      if (stop_) return;
      request = std::move(*pending_);
      pending_.reset();
      running_ = true;
    }
    auto snapshot = std::make_shared<Snapshot>();
    snapshot->revision = request.revision;
    const auto start = std::chrono::steady_clock::now();
    try {
      cli::DesignRunOptions options;
      options.threads = threads_;
      // A drag changes elements, not the domain: keep its grid or mesh.
      if (previous && sameDomain(previous->design, request.design)) {
        options.domain_mesh = previous->designed.mesh;
        options.domain_size = previous->designed.size;
      }
      options.field_cache = &cache;
      snapshot->run = std::make_shared<const cli::DesignRun>(
          cli::runDesign(request.design, request.file, options));
      const auto grid_start = std::chrono::steady_clock::now();
      sampleFlowGrid(*snapshot, threads_);
      previous = snapshot->run;
      snapshot->grid_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - grid_start)
              .count();
    } catch (const std::exception& e) {
      snapshot->error = e.what();
    }
    snapshot->ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    {
      std::lock_guard lock(mutex_);
      latest_ = std::move(snapshot);
      running_ = false;
    }
    idle_.notify_all();
  }
}

}  // namespace vfd::studio
