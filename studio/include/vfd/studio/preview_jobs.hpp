#pragma once
// The studio's previews (paper §7: the applications on the current field):
// painterly rendering of the design's photo, pencil hatching and texture
// synthesis of its mesh or plane. computePreview makes the picture the
// command line makes for the same design and settings (`vfd paint`, `vfd
// hatch`, `vfd texsynth`, byte for byte once written as PNG); PreviewWorker
// runs it off the UI thread, one job at a time, a new request cancelling the
// running job (the apps' cancel flags, core/utilities/cancel_flag.hpp) and
// replacing a pending one, with progress the UI reads every frame.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "design_run.hpp"
#include "vfd/core/utilities/cancel_flag.hpp"
#include "vfd/core/utilities/progress.hpp"
#include "vfd/hatching/hatch_style.hpp"
#include "vfd/images/image.hpp"
#include "vfd/render/rasterizer.hpp"

namespace vfd::studio {

enum class PreviewKind { Paint, Hatch, Texsynth };

/// "painterly", "hatching", "texture synthesis".
const char* toString(PreviewKind kind);

/// How a preview is made; the defaults are the command line's (an option not
/// named here takes the command's default).
struct PreviewSettings {
  PreviewKind kind = PreviewKind::Paint;
  /// Paint: the photo. Empty: an image domain's own photo (a plane needs one;
  /// the studio offers the bundled sample, bundledPreviewPhoto()). A photo
  /// whose aspect differs from a plane's is cropped about its centre to the
  /// plane's aspect (the command line refuses it instead).
  std::filesystem::path photo;
  /// Paint: the style preset (painterly/style.hpp).
  std::string style = "impressionist";
  /// Hatch: picture size; texsynth: the planar output's size (0 x 0: the
  /// domain's size, as `vfd texsynth` without --size) or the surface
  /// render's size.
  int width = 512;
  int height = 512;
  HatchPreset preset = HatchPreset::Pencil;
  bool cross = false;
  int steps = 64;
  /// Mesh domains: the view of the hatching and of the synthesis' render
  /// (`--view`); empty: the command's default view.
  std::optional<CameraOptions> camera;
  /// Texsynth: the exemplar file; empty: the generated stripes
  /// (texsynth/stripe_exemplar.hpp, 64 x 64, period 16).
  std::filesystem::path exemplar;
  /// Texsynth on a mesh: points of the finest level (`--points`).
  int points = 20000;
  std::uint64_t seed = 1;
  /// Worker threads of the job (the UI and the analysis keep the rest).
  int threads = 1;
};

struct PreviewRequest {
  /// The analysis the preview is made from: its design, document file and
  /// edited field (Snapshot::run).
  std::shared_ptr<const cli::DesignRun> run;
  /// The document revision of `run` (shown with the result).
  std::uint64_t revision = 0;
  PreviewSettings settings;
};

/// The preview's picture (sRGB). Throws InvalidInputError when the domain
/// does not suit the kind (painterly on a mesh, a plane without a photo) or an
/// input file is bad, IoError, CancelledError once `cancel` is set.
Image computePreview(const PreviewRequest& request, const ProgressFn& progress = {},
                     const CancelFlag* cancel = nullptr);

/// images/samples/still_life_coffee.jpg of the source tree (empty when absent).
std::filesystem::path bundledPreviewPhoto();

enum class PreviewState { Idle, Queued, Running, Done, Cancelled, Failed };
const char* toString(PreviewState state);

/// A finished job.
struct PreviewOutcome {
  std::uint64_t job = 0;
  PreviewState state = PreviewState::Done;
  double ms = 0;
};

struct PreviewStatus {
  /// The newest job's number (1, 2, ...; 0: none yet) and state.
  std::uint64_t job = 0;
  PreviewState state = PreviewState::Idle;
  /// Progress of the running job in [0, 1] and its stage label.
  double fraction = 0;
  std::string stage;
  /// The newest finished picture (kept while a newer job runs), its job, the
  /// revision it shows and its wall time.
  std::shared_ptr<const Image> image;
  std::uint64_t image_job = 0;
  std::uint64_t image_revision = 0;
  double image_ms = 0;
  /// Why the newest job failed (one line).
  std::string error;
};

class PreviewWorker {
 public:
  PreviewWorker();
  /// Cancels the running job and joins the thread.
  ~PreviewWorker();
  PreviewWorker(const PreviewWorker&) = delete;
  PreviewWorker& operator=(const PreviewWorker&) = delete;

  /// Queues a job and returns its number: a running job is cancelled (it ends
  /// Cancelled within the app's bound) and a queued one dropped (Cancelled).
  std::uint64_t request(PreviewRequest request);
  /// Cancels the running and the queued job (no-op when idle).
  void cancel();
  PreviewStatus status() const;
  /// The last finished jobs, oldest first (at most 16).
  std::deque<PreviewOutcome> outcomes() const;
  /// Blocks until no job is queued or running.
  void waitIdle();

 private:
  void loop();
  void finish(std::uint64_t job, PreviewState state, double ms);

  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::optional<PreviewRequest> pending_;
  std::uint64_t pending_job_ = 0;
  std::uint64_t running_job_ = 0;
  std::uint64_t next_job_ = 0;
  CancelFlag cancel_{false};
  bool stop_ = false;
  PreviewStatus status_;
  std::deque<PreviewOutcome> outcomes_;
  std::thread thread_;
};

}  // namespace vfd::studio
