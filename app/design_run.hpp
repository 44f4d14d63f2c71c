#pragma once
// The `vfd design` pipeline, shared by `vfd design` and `vfd demo`: load and
// validate the document, build its domain (and, as the modules land, the
// field, its edits and its analysis), then write the requested outputs.
#include <filesystem>
#include <string>

#include "vfd/core/design.hpp"
#include "vfd/core/mesh.hpp"
#include "vfd/core/progress.hpp"
#include "vfd/core/report.hpp"

namespace vfd::cli {

/// Output files of a design run; empty paths are not written.
struct DesignOutputs {
  std::filesystem::path report;   ///< --report R.json
  std::filesystem::path picture;  ///< --picture P.png
};

struct DesignRun {
  Design design;
  /// The design document's file (the name errors are reported against).
  std::filesystem::path file;
  /// The domain mesh the field lives on.
  Mesh mesh;
  Report report;
};

/// Loads and validates a design document and checks that the domain's file
/// (photo or mesh) exists. Throws InvalidInputError/IoError naming the file.
Design loadDesignInput(const std::filesystem::path& file);

/// Builds the domain and the analysis report. Errors are prefixed with the
/// document's file name. Throws InvalidInputError (domain-dependent checks),
/// IoError, or the run-time errors of the modules.
DesignRun runDesign(const Design& design, const std::filesystem::path& file,
                    const ProgressFn& progress = {});

/// Writes the outputs atomically (the caller has run checkOutputs).
void writeDesignOutputs(const DesignRun& run, const DesignOutputs& outputs);

/// One-line human summary of a run ("plane 512 x 512: 16641 vertices, ...").
std::string summaryLine(const DesignRun& run);

}  // namespace vfd::cli
