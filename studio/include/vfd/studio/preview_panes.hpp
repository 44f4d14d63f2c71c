#pragma once
// The window's three preview panes (painterly, hatching, texture synthesis):
// whether each is open, its settings and its worker. The pane's buttons, the
// View menu and script steps ({"preview": "hatching", ...}) all go through
// these calls, so the tests drive them as a click does.
#include <array>
#include <cstdint>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "vfd/studio/analysis_worker.hpp"
#include "vfd/studio/preview_jobs.hpp"

namespace vfd::studio {

class PreviewPanes {
 public:
  PreviewPanes();

  bool& open(PreviewKind kind) { return open_[index(kind)]; }
  PreviewSettings& settings(PreviewKind kind) { return settings_[index(kind)]; }
  PreviewWorker& worker(PreviewKind kind) { return workers_[index(kind)]; }

  /// Opens the pane and requests its preview of the snapshot's design and
  /// field (the "Render" button). Returns the job number, or 0 with `message`
  /// saying why nothing was requested (no finished analysis yet, or the
  /// analysis failed).
  std::uint64_t render(PreviewKind kind, const Snapshot* snapshot);
  /// Why the last render() requested nothing (empty after a request).
  const std::string& message(PreviewKind kind) const { return messages_[index(kind)]; }

  /// Applies a script's settings object to a pane ({"size": [w, h], "steps",
  /// "seed", "points", "style", "preset", "cross", "photo", "exemplar"}).
  /// Throws InvalidInputError naming the key.
  void applySettings(PreviewKind kind, const nlohmann::json& settings);

  static constexpr std::size_t index(PreviewKind kind) { return static_cast<std::size_t>(kind); }

 private:
  std::array<bool, 3> open_{};
  std::array<PreviewSettings, 3> settings_;
  std::array<std::string, 3> messages_;
  std::array<PreviewWorker, 3> workers_;
};

/// "painterly" | "hatching" | "texsynth" -> the kind; throws InvalidInputError.
PreviewKind previewKindFromString(const std::string& name);

}  // namespace vfd::studio
