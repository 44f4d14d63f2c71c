#pragma once
// The analysis report as JSON (docs/design.md §5, schema in docs/schema/report.schema.json).
//
// Plane and image domains are written in document coordinates (x right, y down):
// positions and polylines as (x, y, 0), Jacobians converted from face-frame
// coordinates (e1 = +x, e2 = -y) by S J S with S = diag(1, -1); saddle
// directions are 3D world vectors already. Mesh domains are written in 3D as
// they are, Jacobians in the face frame.
#include <filesystem>

#include <nlohmann/json_fwd.hpp>

#include "vfd/core/document/report.hpp"

namespace vfd {

/// The report as a JSON document. Throws InvalidInputError when it holds a
/// non-finite number (JSON cannot represent it).
nlohmann::json reportToJson(const Report& report);

/// Reads a report written by reportToJson back into the same Report (its
/// "coordinates" key, "document" or "world", restores planar_document and the
/// face-frame Jacobians). Throws InvalidInputError ("<json path>: <problem>")
/// when a required value is missing or mistyped.
Report reportFromJson(const nlohmann::json& doc);

/// Writes reportToJson(report) atomically (pretty-printed). Throws IoError or
/// InvalidInputError.
void saveReport(const Report& report, const std::filesystem::path& path);

}  // namespace vfd
