#include "design_run.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <sstream>

#include "cli_common.hpp"
#include "vfd/core/analysis/analysis.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/core/document/edits.hpp"
#include "vfd/core/document/report_io.hpp"
#include "vfd/core/document/singularity_roles.hpp"
#include "vfd/core/field/sample_grid.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"
#include "vfd/core/mesh/subdivision.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/render/mesh_picture.hpp"
#include "vfd/render/region_outline.hpp"

namespace vfd::cli {

namespace fs = std::filesystem;

Design loadDesignInput(const fs::path& file) {
  requireInputFile(file);
  Design design = loadDesign(file);
  if (design.domain.kind != Domain::Kind::Plane) {
    const fs::path p = design.resolvedPath();
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
      throw IoError(inFile(
          file, "domain.path: " + std::string(fs::exists(p, ec) ? "not a file" : "no such file") +
                    " \"" + p.string() + "\""));
  }
  return design;
}

namespace {

/// Progress of one stage mapped into [from, to] of the whole run.
ProgressFn stage(const ProgressFn& progress, double from, double to) {
  if (!progress) return {};
  return [progress, from, to](double f, const std::string& what) {
    progress(from + (to - from) * f, what);
  };
}

/// A mesh domain without elements: the mesh as the document asks for it
/// (loaded, repaired, subdivided) carrying the zero field.
DesignedField meshDomainOnly(const Design& design, std::vector<std::string>& warnings) {
  MeshLoadResult loaded = loadMesh(design.resolvedPath());
  for (const MeshWarning& w : loaded.warnings) warnings.push_back(w.message);
  SubdivisionResult sub = subdivide(loaded.mesh, design.domain.subdivide);
  DesignedField d;
  d.mesh = std::make_shared<const Mesh>(std::move(sub.mesh));
  d.field = VectorField(d.mesh);
  d.decay = design.decay.value_or(defaultDecay(d.mesh->bboxDiagonal()));
  return d;
}

DesignedField buildField(const Design& design, const DesignRunOptions& options) {
  DesignFieldOptions field_options;
  field_options.threads = options.threads;
  field_options.cache = options.field_cache;
  field_options.image_size = [](const fs::path& photo) {
    const ImageFileSpec spec = readImageSpec(photo);
    return Vec2(spec.width, spec.height);
  };
  if (options.domain_mesh && design.domain.kind == Domain::Kind::Mesh)
    return buildMeshDesignField(design, options.domain_mesh, field_options);
  if (options.domain_mesh)
    return buildPlanarDesignField(design, options.domain_mesh, options.domain_size, field_options);
  return buildDesignField(design, field_options);
}

/// Edits recorded as not carried out (the field is left as it was).
std::vector<EditRecord> unappliedEdits(const Design& design, const std::string& why) {
  std::vector<EditRecord> results;
  for (const Edit& e : design.edits) {
    EditRecord r;
    r.op = e.op;
    r.ok = false;
    r.message = why;
    results.push_back(r);
  }
  return results;
}

}  // namespace

DesignRun runDesign(const Design& design, const fs::path& file, const DesignRunOptions& options) {
  DesignRun run;
  run.design = design;
  run.file = file;
  const std::vector<fs::path> named = {design.resolvedPath()};
  withFile(file, named, [&] {
    report(options.progress, 0.0, "building the field");
    run.threads = options.threads;
    const bool domain_only = design.domain.kind == Domain::Kind::Mesh && design.elements.empty();
    if (domain_only && options.domain_mesh) {
      run.designed.mesh = options.domain_mesh;
      run.designed.field = VectorField(options.domain_mesh);
      run.designed.decay = design.decay.value_or(defaultDecay(options.domain_mesh->bboxDiagonal()));
    } else {
      run.designed =
          domain_only ? meshDomainOnly(design, run.warnings) : buildField(design, options);
    }
    std::optional<std::vector<Singularity>> edited_singularities;
    if (!design.edits.empty()) {
      if (domain_only) {
        run.report.edits =
            unappliedEdits(design, "not applied: a design with no elements has a zero field");
        run.edit_regions.assign(design.edits.size(), FaceRegion(run.designed.mesh->numFaces()));
      } else {
        ApplyEditsOptions edit_options;
        edit_options.singularities.threads = options.threads;
        edit_options.progress = stage(options.progress, 0.2, 0.3);
        AppliedEdits edited = applyEdits(run.designed.field, design, edit_options);
        run.designed.field = std::move(edited.field);
        run.report.edits = std::move(edited.results);
        run.edit_regions = std::move(edited.regions);
        edited_singularities = std::move(edited.singularities);
      }
    }
    run.report.domain = summarize(*run.designed.mesh);
    run.report.planar_document = design.domain.kind != Domain::Kind::Mesh;
    run.report.polyline_tolerance = kReportPolylineTolerance * run.designed.mesh->bboxDiagonal();
    if (design.method == Method::Smoothest && !domain_only)
      run.report.blend = BlendRecord{run.designed.blend_dropped, run.designed.max_blend_angle};
    if (!domain_only && options.analyze) {  // the zero field has nothing to analyse
      AnalysisOptions analysis;
      analysis.threads = options.threads;
      analysis.progress = stage(options.progress, 0.3, 1.0);
      // The edits kept the singularities up to date with the same options.
      if (edited_singularities) analysis.known_singularities = &*edited_singularities;
      run.report.topology = analyze(run.designed.field, analysis);
      const Mesh& m = *run.designed.mesh;
      RoleOptions roles;
      roles.decay = run.designed.decay;
      const double radius = defaultDesignedRadius(m, roles.decay);
      run.report.roles = classifySingularities(
          m, run.report.topology.singularities,
          followEdits(placeElements(design, m), design, run.report.edits, m, radius), roles);
    }
    report(options.progress, 1.0, "done");
  });
  return run;
}

namespace {

bool hasExtension(const fs::path& p, const char* ext) {
  std::string e = p.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == ext;
}

/// The field sampled at every pixel of the plane/image domain as a float
/// EXR: channel 0 = vx, channel 1 = vy (document pixels per unit time, y down;
/// zero outside the domain).
void writeFieldExr(const DesignRun& run, const fs::path& path) {
  const Vec2 size = run.designed.size;
  const int w = std::max(1, static_cast<int>(std::lround(size.x())));
  const int h = std::max(1, static_cast<int>(std::lround(size.y())));
  SampleGridOptions options;
  options.threads = run.threads;
  const FieldGrid grid = sampleFieldGrid(run.designed.field, w, h, options);
  Image image(w, h, 2, Encoding::Linear);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      image.at(x, y, 0) = grid.at(x, y).x();
      image.at(x, y, 1) = grid.at(x, y).y();
    }
  WriteOptions write;
  write.depth = BitDepth::Float;
  writeImage(path, image, write);
}

/// The domain mesh with the field's per-vertex vectors (3D, world
/// coordinates: document coordinates with z = 0 on plane/image domains).
void writeFieldPly(const DesignRun& run, const fs::path& path) {
  SavePlyOptions options;
  const VectorField& field = run.designed.field;
  options.vectors.reserve(field.size());
  for (int v = 0; v < field.size(); ++v) options.vectors.push_back(field.valueWorld(v));
  savePly(path, *run.designed.mesh, options);
}

}  // namespace

void checkOutputKinds(const Design& design, const DesignOutputs& outputs) {
  if (!outputs.field.empty()) {
    if (hasExtension(outputs.field, ".exr")) {
      if (design.domain.kind == Domain::Kind::Mesh)
        throw InvalidInputError(
            outputs.field.string() +
            ": an EXR field needs a plane or image domain (use .ply on meshes)");
    } else if (!hasExtension(outputs.field, ".ply")) {
      throw InvalidInputError(outputs.field.string() + ": --field writes .exr or .ply files");
    }
  }
  if (!outputs.picture.empty()) {
    const fs::path& p = outputs.picture;
    if (!hasExtension(p, ".png") && !hasExtension(p, ".jpg") && !hasExtension(p, ".jpeg") &&
        !hasExtension(p, ".tif") && !hasExtension(p, ".tiff") && !hasExtension(p, ".exr"))
      throw InvalidInputError(p.string() + ": --picture writes .png, .jpg, .tif or .exr files");
  }
  if (outputs.show_regions && outputs.picture.empty())
    throw InvalidInputError("--show-regions: outlines regions on a picture; give --picture P.png");
  if (!outputs.report.empty() && !hasExtension(outputs.report, ".json"))
    throw InvalidInputError(outputs.report.string() + ": --report writes a .json file");
}

void writeDesignOutputs(const DesignRun& run, const DesignOutputs& outputs) {
  if (!outputs.field.empty()) {
    if (hasExtension(outputs.field, ".exr"))
      writeFieldExr(run, outputs.field);
    else
      writeFieldPly(run, outputs.field);
  }
  if (!outputs.picture.empty()) {
    PictureOptions options = outputs.picture_options;
    options.threads = run.threads;
    MeshPictureOptions mesh_options = outputs.mesh_picture;
    mesh_options.threads = run.threads;
    if (outputs.show_regions) {
      const Mesh& mesh = *run.designed.mesh;
      for (size_t i = 0; i < run.edit_regions.size(); ++i) {
        if (run.edit_regions[i].empty()) continue;
        RegionOutline outline =
            regionOutline(mesh, run.edit_regions[i], regionOutlineColor(static_cast<int>(i)));
        options.regions.push_back(outline);
        mesh_options.regions.push_back(std::move(outline));
      }
    }
    if (run.design.domain.kind == Domain::Kind::Mesh)
      writeImage(outputs.picture,
                 meshFieldPicture(run.designed.field, run.report.topology, mesh_options));
    else
      writeImage(outputs.picture, fieldPicture(run.designed.field, run.report.topology, options));
  }
  if (!outputs.report.empty()) saveReport(run.report, outputs.report);
}

std::string singularityCounts(const FieldTopology& topology) {
  std::map<std::string, int> counts;
  for (const auto& sing : topology.singularities) ++counts[toString(sing.type)];
  std::ostringstream s;
  s << topology.singularities.size()
    << (topology.singularities.size() == 1 ? " singularity" : " singularities");
  if (!counts.empty()) {
    s << " (";
    bool first = true;
    for (const auto& [type, n] : counts) {
      s << (first ? "" : ", ") << n << " " << type;
      first = false;
    }
    s << ")";
  }
  s << ", index sum " << topology.index_sum;
  return s.str();
}

std::string summaryLine(const DesignRun& run) {
  std::ostringstream s;
  const Domain& d = run.design.domain;
  switch (d.kind) {
    case Domain::Kind::Plane:
      s << "plane " << d.size.x() << " x " << d.size.y();
      break;
    case Domain::Kind::Image:
      s << "image " << d.path;
      break;
    case Domain::Kind::Mesh:
      s << "mesh " << d.path;
      break;
  }
  const DomainSummary& m = run.report.domain;
  s << ": " << m.vertices << " vertices, " << m.faces << " faces, Euler characteristic "
    << m.euler_characteristic << ", " << m.boundary_loops
    << (m.boundary_loops == 1 ? " boundary loop" : " boundary loops") << "; "
    << run.design.elements.size() << (run.design.elements.size() == 1 ? " element" : " elements")
    << ", " << singularityCounts(run.report.topology) << ", "
    << run.report.topology.separatrices.size() << " separatrices";
  if (const auto& r = run.report.roles)
    s << "; " << r->designed_count << " designed, " << r->extra_count << " extra (at least "
      << r->forced_extra << " forced by the topology)";
  if (run.report.blend && !run.report.blend->dropped.empty()) {
    s << "; blend dropped for element";
    const std::vector<int>& dropped = run.report.blend->dropped;
    s << (dropped.size() == 1 ? " " : "s ");
    for (size_t i = 0; i < dropped.size(); ++i) s << (i ? ", " : "") << dropped[i];
  }
  int failed = 0;
  for (const auto& e : run.report.edits) failed += e.ok ? 0 : 1;
  if (!run.report.edits.empty())
    s << "; " << run.report.edits.size() - failed << " of " << run.report.edits.size()
      << " edits applied";
  return s.str();
}

}  // namespace vfd::cli
