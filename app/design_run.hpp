#pragma once
// The `vfd design` pipeline, shared by `vfd design` and `vfd demo`: load and
// validate the document, build its domain (and, as the modules land, the
// field, its edits and its analysis), then write the requested outputs.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "vfd/core/document/design.hpp"
#include "vfd/core/document/design_field.hpp"
#include "vfd/core/document/design_field_cache.hpp"
#include "vfd/core/document/report.hpp"
#include "vfd/core/editing/region.hpp"
#include "vfd/core/mesh/mesh.hpp"
#include "vfd/core/utilities/progress.hpp"
#include "vfd/render/field_picture.hpp"
#include "vfd/render/mesh_picture.hpp"

namespace vfd::cli {

/// Output files of a design run; empty paths are not written.
struct DesignOutputs {
  std::filesystem::path report;   ///< --report R.json
  std::filesystem::path field;    ///< --field F.exr (plane/image) or F.ply (any domain)
  std::filesystem::path picture;  ///< --picture P.png
  /// Picture drawing options (seed and threads come from the common options).
  PictureOptions picture_options;
  /// Mesh-domain picture options (view from --view).
  MeshPictureOptions mesh_picture;
  /// --show-regions: outline on the picture the region each successful edit
  /// changed, edit i in regionOutlineColor(i).
  bool show_regions = false;
};

/// Checks what the outputs' names allow before any work: --field must end in
/// .exr (plane/image domains) or .ply, --picture in .png/.jpg/.tif/.exr on a
/// plane/image domain, --report in .json; --show-regions needs --picture.
/// Throws InvalidInputError naming the file.
void checkOutputKinds(const Design& design, const DesignOutputs& outputs);

struct DesignRunOptions {
  /// Worker threads for field building and analysis (0 = all cores).
  int threads = 0;
  /// Progress over the whole run.
  ProgressFn progress;
  /// Analyse the edited field (the report's topology); commands that only
  /// consume the field (vfd hatch) skip it.
  bool analyze = true;
  /// The domain mesh (and on plane/image domains the size: DesignedField::mesh
  /// and ::size) of an earlier run of a design with the same domain. The
  /// field is built on it instead of on a new grid or a newly loaded and
  /// subdivided mesh, with the same result (the mesh depends on the domain
  /// only); the studio reuses it on every drag.
  std::shared_ptr<const Mesh> domain_mesh = nullptr;
  Vec2 domain_size = Vec2::Zero();
  /// Optional: polar maps and factorisations kept across runs on domain_mesh
  /// (DesignFieldOptions::cache); the studio keeps one per worker.
  DesignFieldCache* field_cache = nullptr;
};

struct DesignRun {
  Design design;
  /// The design document's file (the name errors are reported against).
  std::filesystem::path file;
  /// The domain mesh and the designed field on it (after the edits).
  DesignedField designed;
  Report report;
  /// Per edit (document order): the faces of the region it changed, empty
  /// when it failed or was not applied.
  std::vector<FaceRegion> edit_regions;
  /// Repairs made while loading the domain (one line each, naming the file).
  std::vector<std::string> warnings;
  /// Worker threads (for sampling the outputs).
  int threads = 0;
};

/// Loads and validates a design document and checks that the domain's file
/// (photo or mesh) exists. Throws InvalidInputError/IoError naming the file.
Design loadDesignInput(const std::filesystem::path& file);

/// Builds the domain and the field, applies the edits and analyses the
/// result. Errors are prefixed with the document's file name. Throws
/// InvalidInputError (domain-dependent checks: an element outside the domain,
/// a zero regular vector, ...), IoError, or the run-time errors of the modules.
DesignRun runDesign(const Design& design, const std::filesystem::path& file,
                    const DesignRunOptions& options = {});

/// Writes the outputs atomically (the caller has run checkOutputs).
void writeDesignOutputs(const DesignRun& run, const DesignOutputs& outputs);

/// "3 singularities (1 saddle, 1 sink, 1 source), index sum 1".
std::string singularityCounts(const FieldTopology& topology);

/// One-line human summary of a run ("plane 512 x 512: 16641 vertices, ...").
std::string summaryLine(const DesignRun& run);

}  // namespace vfd::cli
