#pragma once
// The `vfd hatch` pipeline, shared by `vfd hatch` and `vfd demo`: load the
// design, build its field on the mesh and apply its edits (design_run.hpp,
// the same path as `vfd design`; no analysis), hatch it (vfd_hatching) and
// write the still and/or the animated frames atomically.
#include <cstdint>
#include <filesystem>
#include <string>

#include "vfd/hatching/hatching.hpp"

namespace vfd::cli {

struct HatchRequest {
  /// The design document: a mesh domain, or a plane or photo domain, which
  /// is hatched flat (plane_hatching.hpp).
  std::filesystem::path design;
  /// Replaces a mesh domain's mesh path when given (refused for a plane).
  std::filesystem::path mesh;
  /// The still (.png); empty: not written.
  std::filesystem::path output;
  /// Folder for the animated frames (frame_0000.png, ...); empty: none.
  std::filesystem::path frames;
  int count = 0;
  /// Picture size, view, steps, style, cross-hatching (seed, threads and
  /// progress are set from the fields below).
  HatchOptions options;
  HatchPreset preset = HatchPreset::Pencil;
  /// --size was not given: a plane's picture takes the plane's aspect, with
  /// options.width pixels on its longer side.
  bool default_size = false;
  /// --view was given (refused for a plane).
  bool view_given = false;
  std::uint64_t seed = 1;
  int threads = 0;
  bool quiet = false;
};

struct HatchSummary {
  /// "<mesh>: F faces, WxH pencil, 64 steps: still OUT.png, N frames in DIR".
  std::string line;
};

/// Checks every input and output first (design, domain kind, mesh, view, output
/// names, --frames with --count), then runs. Throws InvalidInputError/IoError
/// naming the file (nothing is written then), or the run-time errors of the
/// modules.
HatchSummary runHatch(const HatchRequest& request);

}  // namespace vfd::cli
