// The design steps of `vfd demo`: a field designed on the plane, the same
// field edited (pair cancellation and movement, regions outlined), fields on
// the bundled meshes (Fig. 14 of the paper: a dipole from one source, a
// singularity-free torus from three regular elements), the bunny's field
// edited on the surface, and the meshes checked as domains.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "cli_common.hpp"
#include "demo.hpp"
#include "design_run.hpp"
#include "vfd/core/document/design_io.hpp"

namespace vfd::cli {
namespace {

/// A planar design with one element of most kinds, so that the field has a
/// source, a sink, a saddle and a center to find.
Design demoPlaneDesign() {
  Design d;
  d.domain.kind = Domain::Kind::Plane;
  d.domain.size = {640, 480};
  d.domain.resolution = 128;
  d.decay = 1.0 / (150.0 * 150.0);
  auto add = [&](ElementType type, double x, double y, double strength, double rotation = 0.0) {
    Element e;
    e.type = type;
    e.at = {x, y, 0};
    e.strength = strength;
    e.rotation = rotation;
    d.elements.push_back(e);
  };
  add(ElementType::Source, 130, 150, 1.0);
  add(ElementType::Saddle, 320, 230, 1.0, 0.4);
  add(ElementType::Sink, 520, 330, 1.0);
  add(ElementType::CcwCenter, 500, 110, 0.8);
  Element regular;
  regular.type = ElementType::Regular;
  regular.at = {140, 400, 0};
  regular.vector = {1.0, -0.3, 0};
  regular.decay = 1.0 / (100.0 * 100.0);
  d.elements.push_back(regular);
  return d;
}

/// Saves `design` as `doc`, reads it back as a user's file is read, checks
/// the outputs (names, and that none is one of the inputs: doc and
/// `inputs`), runs it and writes `outputs`. Every edit in a demo document
/// must apply: a failed one throws with its reason. `more` names the files a
/// step writes from the run besides `outputs` (checked here too).
DesignRun runDemoDocument(const DemoContext& ctx, const Design& design, const fs::path& doc,
                          const DesignOutputs& outputs, const std::vector<fs::path>& more = {},
                          const std::vector<fs::path>& inputs = {}, bool show_progress = true) {
  saveDesign(design, doc);
  const Design loaded = loadDesignInput(doc);
  checkOutputKinds(loaded, outputs);
  std::vector<fs::path> outs = more;
  for (const fs::path& p : {outputs.report, outputs.field, outputs.picture})
    if (!p.empty()) outs.push_back(p);
  std::vector<fs::path> ins = inputs;
  ins.push_back(doc);
  checkOutputs(outs, ins);
  DesignRun run =
      runDesign(loaded, doc, {ctx.common->threads, show_progress ? ctx.progress : ProgressFn{}});
  for (const auto& e : run.report.edits)
    if (!e.ok) throw SolverError("demo: " + e.message);
  writeDesignOutputs(run, outputs);
  return run;
}

/// Designs a field on the plane: the document, its report, the field as EXR
/// and two pictures (grey and coloured by curl).
std::vector<GalleryItem> planeDesignStep(const DemoContext& ctx) {
  const fs::path doc = ctx.out_dir / "plane_design.json";
  DesignOutputs outputs;
  outputs.report = ctx.out_dir / "plane_report.json";
  outputs.field = ctx.out_dir / "plane_field.exr";
  outputs.picture = ctx.out_dir / "plane_field.png";
  outputs.picture_options.seed = static_cast<std::uint32_t>(ctx.common->seed);
  const fs::path curl_picture = ctx.out_dir / "plane_field_curl.png";
  const DesignRun run = runDemoDocument(ctx, demoPlaneDesign(), doc, outputs, {curl_picture});
  DesignOutputs curl;
  curl.picture = curl_picture;
  curl.picture_options = outputs.picture_options;
  curl.picture_options.coloring = PictureOptions::Coloring::Curl;
  writeDesignOutputs(run, curl);
  return {{"Field design on the plane",
           "A source, a saddle, a sink, a counter-clockwise center and a regular element on a "
           "640 x 480 plane (vfd design plane_design.json --picture ...): " +
               summaryLine(run) +
               ". Dots mark the singularities the analysis found (source green, sink red, saddle "
               "yellow with its eigen-directions, foci with a white core); incoming separatrices "
               "are green, outgoing red. Elements interact: next to the sink the center becomes "
               "a focus. The second picture is coloured by curl (blue clockwise, red "
               "counter-clockwise).",
           {"plane_field.png", "plane_field_curl.png", doc.filename().string(),
            outputs.report.filename().string(), outputs.field.filename().string()}}};
}

/// Checks the bundled meshes as domains: vertices, faces, Euler
/// characteristic and boundary loops of each after one level of subdivision.
std::vector<GalleryItem> meshDomainStep(const DemoContext& ctx) {
  const fs::path meshes = ctx.samples_root / "meshes";
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(meshes, ec)) {
    const std::string ext = e.path().extension().string();
    if (ext == ".obj" || ext == ".ply" || ext == ".off") files.push_back(e.path());
  }
  if (files.empty()) return {};
  std::sort(files.begin(), files.end());
  GalleryItem item{"Mesh domains",
                   "The bundled meshes as design domains (vfd design on "
                   "{\"domain\": {\"kind\": \"mesh\", ...}, \"elements\": []}):",
                   {}};
  for (size_t i = 0; i < files.size(); ++i) {
    Design d;
    d.domain.kind = Domain::Kind::Mesh;
    d.domain.path = fs::absolute(files[i]).string();
    const std::string stem = files[i].stem().string();
    const fs::path report = ctx.out_dir / ("mesh_" + stem + "_report.json");
    DesignOutputs outputs;
    outputs.report = report;
    checkOutputs({report}, {files[i]});
    const DesignRun run = runDesign(d, files[i], {ctx.common->threads, {}});
    writeDesignOutputs(run, outputs);
    const DomainSummary& m = run.report.domain;
    item.description += " " + files[i].filename().string() + ": " + std::to_string(m.vertices) +
                        " vertices, " + std::to_string(m.faces) + " faces, Euler characteristic " +
                        std::to_string(m.euler_characteristic) + ", " +
                        std::to_string(m.boundary_loops) + " boundary loops" +
                        (i + 1 < files.size() ? ";" : ".");
    item.files.push_back(report.filename().string());
    vfd::report(ctx.progress, double(i + 1) / files.size(), "meshes");
  }
  return {item};
}

/// The singularity of `type` nearest to `near` in a run's analysis.
const Singularity& nearestOfType(const DesignRun& run, SingularityType type, const Vec3& near) {
  const Singularity* best = nullptr;
  for (const auto& s : run.report.topology.singularities)
    if (s.type == type && (!best || (s.position - near).norm() < (best->position - near).norm()))
      best = &s;
  if (!best)
    throw SolverError(std::string("demo: the design has no ") + toString(type) + " to edit");
  return *best;
}

/// Edits the plane design (§5.3): cancels the saddle with the focus the
/// source element became and moves the focus near the sink element. The
/// singularities are named from the analysis of the unedited field.
std::vector<GalleryItem> planeEditStep(const DemoContext& ctx) {
  Design design = demoPlaneDesign();
  const DesignRun before = runDesign(design, "plane_design.json", {ctx.common->threads, {}});
  const Singularity& saddle = nearestOfType(before, SingularityType::Saddle, design.elements[1].at);
  const Singularity& repeller =
      nearestOfType(before, SingularityType::RepellingFocus, design.elements[0].at);
  const Singularity& attractor =
      nearestOfType(before, SingularityType::AttractingFocus, design.elements[2].at);
  Edit cancel;
  cancel.op = Edit::Op::Cancel;
  cancel.singularities = {saddle.position, repeller.position};
  Edit move;
  move.op = Edit::Op::Move;
  move.singularities = {attractor.position};
  move.to = Vec3(450, 400, 0);
  design.edits = {cancel, move};
  const fs::path doc = ctx.out_dir / "plane_edited_design.json";
  DesignOutputs outputs;
  outputs.report = ctx.out_dir / "plane_edited_report.json";
  outputs.picture = ctx.out_dir / "plane_edited.png";
  outputs.picture_options.seed = static_cast<std::uint32_t>(ctx.common->seed);
  outputs.show_regions = true;
  const DesignRun run = runDemoDocument(ctx, design, doc, outputs);
  return {{"Editing on the plane",
           "The same design after two edits (vfd design plane_edited_design.json --picture ... "
           "--show-regions): the saddle and the repelling focus are cancelled inside an isolating "
           "block with the trivial Conley index, then the attracting focus is moved to (450, 400) "
           "(§5.3). Outlines show each edit's region; outside them the field is bit-for-bit the "
           "one above: " +
               summaryLine(run) + ".",
           {"plane_edited.png", doc.filename().string(), outputs.report.filename().string()}}};
}

struct MeshScene {
  std::string stem;  ///< output names: mesh_<stem>.png, ...
  std::string mesh;  ///< file in <samples>/meshes
  double decay;      ///< the document's decay
  std::vector<Element> elements;
  MeshPictureOptions view;
  std::string caption;
};

Element meshElement(ElementType type, const Vec3& at, const Vec3& vector = Vec3::Zero()) {
  Element e;
  e.type = type;
  e.at = at;
  e.vector = vector;
  return e;
}

std::vector<MeshScene> meshScenes() {
  std::vector<MeshScene> scenes;
  MeshScene bunny{"bunny_source",
                  "bunny_small.obj",
                  0.01,
                  {meshElement(ElementType::Source, {-1.5, 5, 1.5})},
                  {},
                  "one source on the bunny's cheek, its vectors parallel-transported along "
                  "geodesics from a geodesic polar map (§6.1); the flow drains into sinks at the "
                  "ear tips and feet"};
  scenes.push_back(bunny);
  // Three regular elements along the outer equator of the torus (R = 1,
  // r = 0.25), pointing along the ring.
  MeshScene torus{"torus_regular",
                  "torus.obj",
                  0.3,
                  {},
                  {},
                  "three regular elements along the ring of the torus: a field without "
                  "singularities, as the torus's Euler characteristic 0 allows (Fig. 14)"};
  for (int k = 0; k < 3; ++k) {
    const double a = 2 * std::acos(-1.0) * k / 3;
    torus.elements.push_back(meshElement(ElementType::Regular,
                                         {1.25 * std::cos(a), 1.25 * std::sin(a), 0},
                                         {-std::sin(a), std::cos(a), 0}));
  }
  torus.view.camera.azimuth = 30 * std::acos(-1.0) / 180;  // its axis is z, the view's up y
  torus.view.camera.elevation = 50 * std::acos(-1.0) / 180;
  scenes.push_back(torus);
  return scenes;
}

/// Designs fields on bundled meshes and draws them (headless CPU renderer).
std::vector<GalleryItem> meshFieldStep(const DemoContext& ctx) {
  GalleryItem item{"Fields on surfaces", "", {}};
  const std::vector<MeshScene> scenes = meshScenes();
  for (size_t i = 0; i < scenes.size(); ++i) {
    const MeshScene& sc = scenes[i];
    const fs::path mesh = ctx.samples_root / "meshes" / sc.mesh;
    if (!fs::exists(mesh)) continue;
    Design d;
    d.domain.kind = Domain::Kind::Mesh;
    d.domain.path = fs::absolute(mesh).string();
    d.decay = sc.decay;
    d.elements = sc.elements;
    const fs::path doc = ctx.out_dir / ("mesh_" + sc.stem + "_design.json");
    DesignOutputs outputs;
    outputs.report = ctx.out_dir / ("mesh_" + sc.stem + "_report.json");
    outputs.picture = ctx.out_dir / ("mesh_" + sc.stem + ".png");
    outputs.mesh_picture = sc.view;
    const DesignRun run = runDemoDocument(ctx, d, doc, outputs, {}, {mesh}, false);
    item.description += (i ? " " : "") + std::string(1, char(std::toupper(sc.caption[0]))) +
                        sc.caption.substr(1) + " (" + singularityCounts(run.report.topology) + ").";
    item.files.push_back(outputs.picture.filename().string());
    item.files.push_back(doc.filename().string());
    item.files.push_back(outputs.report.filename().string());
    vfd::report(ctx.progress, double(i + 1) / scenes.size(), "surfaces");
  }
  if (item.files.empty()) return {};
  return {item};
}

/// One source on the bunny and on the cow under both design methods, side by
/// side: the paper's sum of basis fields (every extra singularity sits where
/// the geodesic distance from the element has a critical point) and the
/// smoothest field, which has only the source and the sink chi = 2 forces.
std::vector<GalleryItem> methodComparisonStep(const DemoContext& ctx) {
  struct Site {
    const char* stem;
    const char* mesh;
    Vec3 at;
    double azimuth_degrees;
  };
  const std::vector<Site> sites{{"bunny", "bunny_small.obj", {-1.5, 5, 1.5}, 0},
                                {"cow", "cow.obj", {-0.428879, 0.139937, 0}, 0}};
  GalleryItem item{"Paper method and smoothest method", "", {}};
  for (size_t i = 0; i < sites.size(); ++i) {
    const Site& site = sites[i];
    const fs::path mesh = ctx.samples_root / "meshes" / site.mesh;
    if (!fs::exists(mesh)) continue;
    std::string counts;
    for (const Method method : {Method::Paper, Method::Smoothest}) {
      Design d;
      d.domain.kind = Domain::Kind::Mesh;
      d.domain.path = fs::absolute(mesh).string();
      d.method = method;
      d.elements = {meshElement(ElementType::Source, site.at)};
      const std::string stem = std::string("methods_") + site.stem + "_" + toString(method);
      const fs::path doc = ctx.out_dir / (stem + "_design.json");
      DesignOutputs outputs;
      outputs.report = ctx.out_dir / (stem + "_report.json");
      outputs.picture = ctx.out_dir / (stem + ".png");
      outputs.mesh_picture.camera.azimuth = site.azimuth_degrees * std::acos(-1.0) / 180;
      const DesignRun run = runDemoDocument(ctx, d, doc, outputs, {}, {mesh}, false);
      std::ostringstream c;
      c << toString(method) << ": " << run.report.topology.singularities.size() << " singularities";
      if (const auto& r = run.report.roles)
        c << " (" << r->extra_count << " extra; the topology forces " << r->forced_extra << ")";
      counts += (counts.empty() ? "" : ", ") + c.str();
      item.files.push_back(outputs.picture.filename().string());
      item.files.push_back(doc.filename().string());
      item.files.push_back(outputs.report.filename().string());
    }
    item.description +=
        std::string(i ? " " : "") + "One source on the " + site.stem + " (" + counts + ").";
  }
  if (item.files.empty()) return {};
  item.description +=
      " The paper's field (\"method\": \"paper\", §6.1) drains into a sink at every tip and "
      "needs a saddle between each two; the smoothest field (\"method\": \"smoothest\", a "
      "trivial connection) has the designed source and the one sink the sphere-like surface "
      "forces, nothing else.";
  vfd::report(ctx.progress, 1.0, "methods");
  return {item};
}

/// Edits the bunny's one-source field on the surface: two saddle-sink
/// cancellations (on the face and at the hind foot) and a move of the
/// source down the cheek, named from the analysis of the unedited field.
/// Pictures from the front-left and from the front show the outlined regions.
std::vector<GalleryItem> meshEditStep(const DemoContext& ctx) {
  const MeshScene sc = meshScenes().front();
  const fs::path mesh = ctx.samples_root / "meshes" / sc.mesh;
  if (!fs::exists(mesh)) return {};
  Design design;
  design.domain.kind = Domain::Kind::Mesh;
  design.domain.path = fs::absolute(mesh).string();
  design.decay = sc.decay;
  design.elements = sc.elements;
  const DesignRun before = runDesign(design, mesh, {ctx.common->threads, {}});
  auto cancel = [&](const Vec3& saddle, const Vec3& sink) {
    Edit e;
    e.op = Edit::Op::Cancel;
    e.singularities = {nearestOfType(before, SingularityType::Saddle, saddle).position,
                       nearestOfType(before, SingularityType::Sink, sink).position};
    return e;
  };
  Edit move;
  move.op = Edit::Op::Move;
  move.singularities = {nearestOfType(before, SingularityType::Source, sc.elements[0].at).position};
  move.to = Vec3(-0.5, 4.2, 2.6);
  design.edits = {cancel({-4.35, 5.14, 0.17}, {-4.7, 6.55, 0.8}),
                  cancel({2.49, 0.35, -0.32}, {2.93, 0.48, -0.2}), move};
  const fs::path doc = ctx.out_dir / "mesh_bunny_edited_design.json";
  DesignOutputs outputs;
  outputs.report = ctx.out_dir / "mesh_bunny_edited_report.json";
  outputs.picture = ctx.out_dir / "mesh_bunny_edited.png";
  outputs.show_regions = true;
  outputs.mesh_picture.camera.azimuth = -70 * std::acos(-1.0) / 180;
  outputs.mesh_picture.camera.elevation = 15 * std::acos(-1.0) / 180;
  const fs::path front = ctx.out_dir / "mesh_bunny_edited_front.png";
  const DesignRun run = runDemoDocument(ctx, design, doc, outputs, {front}, {mesh});
  DesignOutputs front_view;
  front_view.picture = front;
  front_view.show_regions = true;
  writeDesignOutputs(run, front_view);
  return {{"Editing on a surface",
           "The bunny's one-source field edited on the surface (vfd design "
           "mesh_bunny_edited_design.json --picture ... --show-regions --view -70,15): the saddle "
           "and the sink on the face and those at the hind foot are cancelled, and the source is "
           "moved down the cheek (§5.3 with the rotations of §6 carried in each tangent plane). "
           "Outlines show each edit's region; outside them the field is bit-for-bit the one "
           "above: " +
               summaryLine(run) + ".",
           {"mesh_bunny_edited.png", "mesh_bunny_edited_front.png", doc.filename().string(),
            outputs.report.filename().string()}}};
}

[[maybe_unused]] const bool plane_registered =
    registerDemoStep({"plane design", 10, planeDesignStep});
[[maybe_unused]] const bool edit_registered =
    registerDemoStep({"plane editing", 15, planeEditStep});
[[maybe_unused]] const bool surface_registered = registerDemoStep({"surfaces", 40, meshFieldStep});
[[maybe_unused]] const bool methods_registered =
    registerDemoStep({"design methods", 42, methodComparisonStep});
[[maybe_unused]] const bool surface_edit_registered =
    registerDemoStep({"surface editing", 45, meshEditStep});
[[maybe_unused]] const bool mesh_registered =
    registerDemoStep({"mesh domains", 50, meshDomainStep});

}  // namespace
}  // namespace vfd::cli
