#include "vfd/studio/preview_jobs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <utility>
#include <vector>

#include "colour_bytes.hpp"
#include "paint_run.hpp"
#include "vfd/core/field/sample_grid.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/hatching/hatching.hpp"
#include "vfd/hatching/plane_hatching.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/painterly/paint.hpp"
#include "vfd/painterly/reference.hpp"
#include "vfd/painterly/style.hpp"
#include "vfd/render/vertex_color_picture.hpp"
#include "vfd/texsynth/planar_synthesis.hpp"
#include "vfd/texsynth/stripe_exemplar.hpp"
#include "vfd/texsynth/surface_synthesis.hpp"

namespace vfd::studio {

namespace fs = std::filesystem;

namespace {

/// The centre of `photo` with the aspect width : height (the whole photo
/// when the aspects agree within painterly's tolerance).
Image cropToPreviewAspect(const Image& photo, double width, double height) {
  const double want = width / height, have = static_cast<double>(photo.width) / photo.height;
  if (std::abs(want - have) <= 0.005 * want) return photo;
  int w = photo.width, h = photo.height;
  if (have > want)
    w = std::max(1, static_cast<int>(std::lround(photo.height * want)));
  else
    h = std::max(1, static_cast<int>(std::lround(photo.width / want)));
  const int x0 = (photo.width - w) / 2, y0 = (photo.height - h) / 2, c = photo.channels;
  Image out(w, h, c, photo.encoding);
  for (int y = 0; y < h; ++y)
    std::copy_n(&photo.pixels[(static_cast<size_t>(y0 + y) * photo.width + x0) * c],
                static_cast<size_t>(w) * c, &out.pixels[static_cast<size_t>(y) * w * c]);
  return out;
}

Image paintPreview(const cli::DesignRun& run, const PreviewSettings& s, const ProgressFn& progress,
                   const CancelFlag* cancel) {
  const Design& design = run.design;
  if (design.domain.kind == Domain::Kind::Mesh)
    throw InvalidInputError("painterly paints a photo: the design's domain is a mesh");
  fs::path photo_path = s.photo;
  if (photo_path.empty() && design.domain.kind == Domain::Kind::Image)
    photo_path = design.resolvedPath();
  if (photo_path.empty()) throw InvalidInputError("painterly on a plane needs a photo");
  ReadOptions ro;
  ro.encoding = Encoding::SRGB;  // as `vfd paint`
  Image photo = readImage(photo_path, ro);
  if (design.domain.kind == Domain::Kind::Plane)
    photo = cropToPreviewAspect(photo, design.domain.size.x(), design.domain.size.y());
  throwIfCancelled(cancel, "paint");
  const painterly::StrokeGuide guide =
      cli::designStrokeGuide(design, run.file, photo_path, photo.width, photo.height,
                             painterly::Direction::Field, s.threads);
  painterly::PaintOptions o;
  o.style = painterly::preset(s.style);
  o.seed = s.seed;
  o.rules = painterly::rulesOf(painterly::Reference::Author);  // `vfd paint`'s default
  o.threads = s.threads;
  // paint() reports each layer's fraction under the layer's label: the pane
  // shows the painting's, layer by layer.
  const int layers = std::max<int>(1, static_cast<int>(o.style.brushes.size()));
  std::string layer_stage;
  int layer = -1;
  o.progress = [&](double f, const std::string& stage) {
    if (stage != layer_stage) {
      layer_stage = stage;
      ++layer;
    }
    if (progress) progress((std::max(layer, 0) + f) / layers, stage);
  };
  o.cancel = cancel;
  return painterly::paint(std::move(photo), guide, o).image;
}

Image hatchPreview(const cli::DesignRun& run, const PreviewSettings& s, const ProgressFn& progress,
                   const CancelFlag* cancel) {
  HatchOptions o;
  o.width = s.width;
  o.height = s.height;
  const bool mesh = run.design.domain.kind == Domain::Kind::Mesh;
  if (mesh && s.camera) o.camera = *s.camera;
  o.steps = s.steps;
  o.style = hatchStyle(s.preset);
  o.cross = s.cross;
  o.seed = static_cast<std::uint32_t>(s.seed);
  o.threads = s.threads;
  o.progress = progress;
  o.cancel = cancel;
  // A plane or photo is hatched flat, filling the picture (plane_hatching.hpp),
  // as `vfd hatch` hatches it.
  if (!mesh) return PlaneHatcher(run.designed.field, o).still();
  return Hatcher(run.designed.field, o).still();
}

Image texsynthPreview(const cli::DesignRun& run, const PreviewSettings& s,
                      const ProgressFn& progress, const CancelFlag* cancel) {
  const Image exemplar = s.exemplar.empty() ? texsynth::stripeExemplar() : readImage(s.exemplar);
  if (run.design.domain.kind == Domain::Kind::Mesh) {
    texsynth::SurfaceSynthesisOptions o;
    o.levels = 3;
    o.points = s.points;
    o.seed = s.seed;
    o.threads = s.threads;
    o.progress = progress;
    o.cancel = cancel;
    texsynth::checkSynthesisOptions(o, 0, exemplar.channels);
    const texsynth::SurfaceSynthesis result =
        texsynth::synthesizeSurface(exemplar, run.designed.field, o);
    VertexColorPictureOptions po;
    po.width = s.width;
    po.height = s.height;
    if (s.camera) po.camera = *s.camera;
    po.threads = s.threads;
    throwIfCancelled(cancel, "texsynth");
    return vertexColorPicture(*result.mesh,
                              cli::vertexColoursOf(cli::vertexColourBytes(
                                  result.colors, result.channels, exemplar.encoding)),
                              po);
  }
  int W = s.width, H = s.height;
  if (W <= 0 || H <= 0) {
    if (run.design.domain.kind == Domain::Kind::Image) {
      const ImageFileSpec spec = readImageSpec(run.design.resolvedPath());
      W = spec.width;
      H = spec.height;
    } else {
      W = static_cast<int>(std::lround(run.design.domain.size.x()));
      H = static_cast<int>(std::lround(run.design.domain.size.y()));
    }
  }
  texsynth::PlanarSynthesisOptions o;
  o.seed = s.seed;
  o.threads = s.threads;
  o.progress = progress;
  o.cancel = cancel;
  texsynth::checkSynthesisOptions(o, 1, exemplar.channels);
  SampleGridOptions so;
  so.threads = s.threads;
  const FieldGrid field = sampleFieldGrid(run.designed.field, W, H, so);
  return texsynth::synthesizePlanar(exemplar, field, o).image;
}

}  // namespace

const char* toString(PreviewKind kind) {
  switch (kind) {
    case PreviewKind::Paint:
      return "painterly";
    case PreviewKind::Hatch:
      return "hatching";
    case PreviewKind::Texsynth:
      return "texture synthesis";
  }
  return "?";
}

const char* toString(PreviewState state) {
  switch (state) {
    case PreviewState::Idle:
      return "idle";
    case PreviewState::Queued:
      return "queued";
    case PreviewState::Running:
      return "running";
    case PreviewState::Done:
      return "done";
    case PreviewState::Cancelled:
      return "cancelled";
    case PreviewState::Failed:
      return "failed";
  }
  return "?";
}

Image computePreview(const PreviewRequest& request, const ProgressFn& progress,
                     const CancelFlag* cancel) {
  if (!request.run) throw InvalidInputError("preview: the design has no analysis yet");
  const cli::DesignRun& run = *request.run;
  const PreviewSettings& s = request.settings;
  if (s.kind != PreviewKind::Paint && (s.width <= 0 || s.height <= 0) &&
      !(s.kind == PreviewKind::Texsynth && run.design.domain.kind != Domain::Kind::Mesh))
    throw InvalidInputError("preview: size " + std::to_string(s.width) + "x" +
                            std::to_string(s.height) + " must be positive");
  switch (s.kind) {
    case PreviewKind::Paint:
      return paintPreview(run, s, progress, cancel);
    case PreviewKind::Hatch:
      return hatchPreview(run, s, progress, cancel);
    case PreviewKind::Texsynth:
      return texsynthPreview(run, s, progress, cancel);
  }
  throw InvalidInputError("preview: unknown kind");
}

fs::path bundledPreviewPhoto() {
  const fs::path p = fs::path(VFD_STUDIO_SAMPLES_ROOT) / "images/samples/still_life_coffee.jpg";
  return fs::exists(p) ? p : fs::path();
}

PreviewWorker::PreviewWorker() : thread_([this] { loop(); }) {}

PreviewWorker::~PreviewWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    cancel_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

std::uint64_t PreviewWorker::request(PreviewRequest request) {
  std::uint64_t job = 0;
  {
    std::lock_guard lock(mutex_);
    job = ++next_job_;
    if (pending_) {
      outcomes_.push_back({pending_job_, PreviewState::Cancelled, 0.0});
      if (outcomes_.size() > 16) outcomes_.pop_front();
    }
    pending_ = std::move(request);
    pending_job_ = job;
    if (running_job_ != 0) cancel_ = true;
    status_.job = job;
    status_.state = PreviewState::Queued;
    status_.fraction = 0;
    status_.stage.clear();
    status_.error.clear();
  }
  wake_.notify_all();
  return job;
}

void PreviewWorker::cancel() {
  std::lock_guard lock(mutex_);
  if (pending_) {
    outcomes_.push_back({pending_job_, PreviewState::Cancelled, 0.0});
    if (outcomes_.size() > 16) outcomes_.pop_front();
    pending_.reset();
    if (running_job_ == 0) {
      status_.state = PreviewState::Cancelled;
      idle_.notify_all();
    }
  }
  if (running_job_ != 0) cancel_ = true;
}

PreviewStatus PreviewWorker::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

std::deque<PreviewOutcome> PreviewWorker::outcomes() const {
  std::lock_guard lock(mutex_);
  return outcomes_;
}

void PreviewWorker::waitIdle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return !pending_ && running_job_ == 0; });
}

void PreviewWorker::finish(std::uint64_t job, PreviewState state, double ms) {
  outcomes_.push_back({job, state, ms});
  if (outcomes_.size() > 16) outcomes_.pop_front();
  running_job_ = 0;
  // A newer queued job already owns the status.
  if (!pending_) {
    status_.state = state;
    status_.fraction = state == PreviewState::Done ? 1.0 : status_.fraction;
  }
}

void PreviewWorker::loop() {
  for (;;) {
    PreviewRequest request;
    std::uint64_t job = 0;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || pending_.has_value(); });
      if (stop_) return;
      request = std::move(*pending_);
      pending_.reset();
      job = pending_job_;
      running_job_ = job;
      cancel_ = false;
      status_.state = PreviewState::Running;
      status_.fraction = 0;
      status_.stage = "starting";
    }
    const auto start = std::chrono::steady_clock::now();
    const ProgressFn progress = [this, job](double fraction, const std::string& stage) {
      std::lock_guard lock(mutex_);
      if (status_.job != job) return;
      status_.fraction = std::clamp(fraction, 0.0, 1.0);
      status_.stage = stage;
    };
    std::shared_ptr<const Image> image;
    PreviewState state = PreviewState::Done;
    std::string error;
    try {
      image = std::make_shared<const Image>(computePreview(request, progress, &cancel_));
    } catch (const CancelledError&) {
      state = PreviewState::Cancelled;
    } catch (const std::exception& e) {
      state = PreviewState::Failed;
      error = e.what();
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    {
      std::lock_guard lock(mutex_);
      if (image) {
        status_.image = std::move(image);
        status_.image_job = job;
        status_.image_revision = request.revision;
        status_.image_ms = ms;
      }
      if (!pending_) status_.error = error;
      finish(job, state, ms);
    }
    idle_.notify_all();
  }
}

}  // namespace vfd::studio
