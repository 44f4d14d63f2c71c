#pragma once
// Reading, validating and writing the design document (docs/design.md §4, schema in
// docs/schema/design.schema.json).
//
// Validation rejects everything the schema rejects (unknown keys, wrong types,
// missing required keys, version != 1, non-positive decay/strength/scale/radius,
// malformed regions, wrong array lengths) and also non-finite numbers (1e999
// parses as infinity). Every error is an InvalidInputError whose message starts
// with the JSON path of the offending value, e.g.
//   elements[3].type: unknown type "sorce" (expected source, sink, ...)
// Checks that need the domain itself (a position outside the plane, a zero
// regular vector, a missing mesh) happen where the domain is built.
#include <filesystem>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "vfd/core/document/design.hpp"

namespace vfd {

/// Largest accepted `resolution` (cells along the longer side of a plane or
/// image domain) and `subdivide` level: beyond these the domain mesh would not
/// fit in memory, so the document is rejected up front.
inline constexpr int kMaxDomainResolution = 8192;
inline constexpr int kMaxSubdivide = 6;

/// Validates a parsed JSON value as a design document. base_dir becomes
/// Design::base_dir (relative paths in the document resolve against it).
/// Throws InvalidInputError("<json path>: <problem>").
Design designFromJson(const nlohmann::json& doc, const std::filesystem::path& base_dir = {});

/// Parses JSON text and validates it. Syntax errors are reported as
/// "line L, column C: <problem>". Throws InvalidInputError.
Design parseDesign(const std::string& text, const std::filesystem::path& base_dir = {});

/// Reads and validates a design document file; base_dir is the file's folder.
/// Messages are prefixed with the file name as given ("d.json: elements[0]...").
/// Throws IoError (cannot read the file) or InvalidInputError.
Design loadDesign(const std::filesystem::path& path);

/// The design as a JSON document that designFromJson turns back into the same
/// Design. Points are written with two components on plane/image domains and
/// three on mesh domains; optional values are written when they differ from
/// their defaults. Throws InvalidInputError when the design holds values the
/// document cannot represent (non-finite numbers).
nlohmann::json designToJson(const Design& design);

/// The document's text exactly as saveDesign writes it into the design's own
/// folder (base_dir): designToJson pretty-printed, with a trailing newline. Two
/// designs are the same document exactly when their texts are equal.
std::string designToText(const Design& design);

/// Writes the document atomically (pretty-printed, trailing newline). A
/// relative domain path is rewritten relative to the target's folder so that
/// it keeps naming the same file. Throws IoError or InvalidInputError.
void saveDesign(const Design& design, const std::filesystem::path& path);

}  // namespace vfd
