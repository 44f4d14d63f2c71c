#pragma once
// A design document put over a photo (docs/design.md §6): `vfd paint PHOTO
// --design D.json` needs the designed field on the photo's pixels.
#include <filesystem>

#include "vfd/core/document/design.hpp"
#include "vfd/core/field/field_grid.hpp"

namespace vfd::painterly {

/// Largest relative difference between a plane domain's aspect ratio and the
/// photo's that fitDesignToPhoto accepts.
inline constexpr double kAspectTolerance = 0.01;

/// The design with document coordinates made the photo's pixels:
///  - image domain: its image must be `photo` itself or have the photo's
///    width and height (read from the file's header); the size becomes the
///    photo's.
///  - plane domain: its aspect ratio must match the photo's within
///    kAspectTolerance; it is scaled by s = (W / size.x, H / size.y): element
///    positions, region polygons, disk centres and radii, singularity
///    positions, decays (divided by s.x * s.y) and regular vectors (times
///    sqrt(s.x * s.y), so that they keep their weight against the linear
///    elements): the field is the plane's, scaled.
///  - mesh domain: rejected.
/// Throws InvalidInputError (mismatch, mesh domain) or IoError/
/// InvalidInputError from reading the domain image's header.
Design fitDesignToPhoto(const Design& design, int width, int height,
                        const std::filesystem::path& photo);

/// The designed field of a fitted design sampled at the photo's pixel centres
/// (buildDesignField + sampleFieldGrid: the design's elements; its edits are
/// applied by the CLI's design pipeline, which `vfd paint` uses when there are any).
/// Throws what buildDesignField throws.
FieldGrid photoField(const Design& fitted, int width, int height, int threads = 0);

}  // namespace vfd::painterly
