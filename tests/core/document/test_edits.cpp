#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "vfd/core/analysis/analysis.hpp"
#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/document/design_field.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/core/document/edits.hpp"
#include "vfd/core/document/report_io.hpp"
#include "vfd/core/editing/cancellation.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"
#include "vfd/core/utilities/rotation.hpp"

namespace vfd {
namespace {

// A plane design: a source feeding a saddle (turned so its incoming axis is
// horizontal) and a sink further away.
Design pairDesign() {
  Design d;
  d.domain.kind = Domain::Kind::Plane;
  d.domain.size = Vec2(256, 256);
  d.domain.resolution = 64;
  d.decay = 2e-4;
  Element src;
  src.type = ElementType::Source;
  src.at = Vec3(80, 128, 0);
  Element sad;
  sad.type = ElementType::Saddle;
  sad.at = Vec3(140, 128, 0);
  sad.rotation = kPi / 2;
  Element snk;
  snk.type = ElementType::Sink;
  snk.at = Vec3(210, 50, 0);
  d.elements = {src, sad, snk};
  return d;
}

Edit cancel(std::vector<Vec3> at) {
  Edit e;
  e.op = Edit::Op::Cancel;
  e.singularities = std::move(at);
  return e;
}

TEST(Edits, CancelThenFailedMoveLeavesTheField) {
  Design d = pairDesign();
  const DesignedField df = buildDesignField(d);
  const auto before = findSingularities(df.field);
  Edit move;
  move.op = Edit::Op::Move;
  move.singularities = {Vec3(210, 50, 0)};
  move.to = Vec3(300, 10, 0);  // outside the 256 x 256 domain
  d.edits = {cancel({Vec3(80, 128, 0), Vec3(140, 128, 0)}), move};
  const AppliedEdits out = applyEdits(df.field, d);
  ASSERT_EQ(out.results.size(), 2u);
  const EditRecord& c = out.results[0];
  EXPECT_TRUE(c.ok) << c.message;
  EXPECT_EQ(c.op, Edit::Op::Cancel);
  EXPECT_GT(c.region_faces, 0);
  EXPECT_GT(c.changed_vertices, 0);
  EXPECT_GE(c.milliseconds, 0.0);
  EXPECT_EQ(out.regions[0].size(), c.region_faces);
  const EditRecord& m = out.results[1];
  EXPECT_FALSE(m.ok);
  EXPECT_NE(m.message.find("edits[1] (move)"), std::string::npos) << m.message;
  EXPECT_NE(m.message.find("outside the domain"), std::string::npos) << m.message;
  EXPECT_TRUE(out.regions[1].empty());
  EXPECT_EQ(findSingularities(out.field).size() + 2, before.size());
  // The failed move left the field as the cancellation made it.
  const AppliedEdits only = applyEdits(df.field, [&] {
    Design c1 = d;
    c1.edits.resize(1);
    return c1;
  }());
  for (int v = 0; v < out.field.size(); ++v) ASSERT_EQ(out.field.value(v), only.field.value(v));
}

// A move is checked on the field turned so that the moved singularity is a source (§5.3); a
// refusal of a sink's move that names a source says so.
TEST(Edits, AFailedMoveOfAnAttractorSaysTheCheckRanOnTheTurnedField) {
  Design d;
  d.domain.kind = Domain::Kind::Plane;
  d.domain.size = Vec2(512, 512);
  d.domain.resolution = 128;
  Element snk, src, ctr;
  snk.type = ElementType::Sink;
  snk.at = Vec3(256, 256, 0);
  src.type = ElementType::Source;
  src.at = Vec3(100, 100, 0);
  ctr.type = ElementType::CcwCenter;
  ctr.at = Vec3(400, 150, 0);
  d.elements = {snk, src, ctr};
  Edit move;
  move.op = Edit::Op::Move;
  move.singularities = {Vec3(256, 256, 0)};
  move.to = Vec3(330, 330, 0);
  d.edits = {move};
  const DesignedField df = buildDesignField(d);
  const AppliedEdits out = applyEdits(df.field, d);
  ASSERT_EQ(out.results.size(), 1u);
  const EditRecord& m = out.results[0];
  ASSERT_FALSE(m.ok);
  EXPECT_NE(m.message.find("cannot move the attracting_focus"), std::string::npos) << m.message;
  EXPECT_NE(m.message.find("not that of a source (in the field turned so that the "
                           "attracting_focus is a source"),
            std::string::npos)
      << m.message;
}

TEST(Edits, RunInOrderAndReportPartners) {
  Design d = pairDesign();
  const DesignedField df = buildDesignField(d);
  Edit r1, r2;
  r1.op = r2.op = Edit::Op::Rotate;
  r1.angle = kPi / 2;
  r2.angle = -kPi / 2;
  Edit smooth;
  smooth.op = Edit::Op::Smooth;
  smooth.region.kind = RegionSpec::Kind::Disk;
  smooth.region.center = Vec3(200, 200, 0);
  smooth.region.radius = 30;
  d.edits = {r1, r2, smooth, cancel({Vec3(82, 126, 0)}), cancel({Vec3(1, 1, 0), Vec3(2, 2, 0)})};
  const AppliedEdits out = applyEdits(df.field, d);
  ASSERT_EQ(out.results.size(), 5u);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(out.results[i].ok) << out.results[i].message;
  int nonzero = 0;
  for (int v = 0; v < df.field.size(); ++v) nonzero += df.field.value(v) != Vec2::Zero();
  EXPECT_EQ(out.results[0].changed_vertices, nonzero);
  EXPECT_EQ(out.results[2].changed_vertices,
            static_cast<int>(interiorVertices(*df.mesh, out.regions[2]).size()));
  // One named singularity: the partner is the saddle, reported by position.
  ASSERT_TRUE(out.results[3].partner.has_value());
  const auto sings = findSingularities(df.field);
  const Singularity& saddle = sings[nearestSingularity(sings, *out.results[3].partner)];
  EXPECT_EQ(saddle.index, -1);
  EXPECT_NEAR((*out.results[3].partner - saddle.position).norm(), 0, 1e-9);
  // Two positions naming the same singularity fail and say so.
  EXPECT_FALSE(out.results[4].ok);
  EXPECT_NE(out.results[4].message.find("same singularity"), std::string::npos)
      << out.results[4].message;
}

// The report `vfd design` writes (milliseconds zeroed) for a field, its
// edits and their analysis.
std::string reportBytes(const DesignedField& df, std::vector<EditRecord> edits,
                        const FieldTopology& topology) {
  Report r;
  r.domain = summarize(*df.mesh);
  r.topology = topology;
  for (EditRecord& e : edits) e.milliseconds = 0;
  r.edits = std::move(edits);
  r.planar_document = false;
  r.polyline_tolerance = kReportPolylineTolerance * df.mesh->bboxDiagonal();
  return reportToJson(r).dump(1);
}

// A ten-element design on the bundled bunny (7,350 vertices after one
// subdivision) with cancellations, movements, a rotation and a failed
// cancellation: keeping the singularities across the edits (updated from the
// changed vertices only) and handing them to analyze gives the same report,
// byte for byte, as finding every singularity again before each edit and for
// the analysis.
TEST(Edits, SingularitiesKeptAcrossMeshEditsGiveTheSameReport) {
  const std::string path = std::string(VFD_SOURCE_DIR) + "/meshes/bunny_small.obj";
  const Mesh raw = loadMesh(path).mesh;
  Design d;
  d.domain.kind = Domain::Kind::Mesh;
  d.domain.path = path;
  const ElementType types[] = {ElementType::Source,   ElementType::Sink,      ElementType::Saddle,
                               ElementType::CwCenter, ElementType::CcwCenter, ElementType::Regular};
  for (int k = 0; k < 10; ++k) {
    Element e;
    e.type = types[k % 6];
    e.at = raw.position(k * 183 + 17);
    e.vector = Vec3(1.0, 0.3, 0.2);
    d.elements.push_back(e);
  }
  const DesignedField df = buildDesignField(d);
  ASSERT_EQ(df.mesh->numVertices(), 7350);
  const auto s = findSingularities(df.field);
  ASSERT_EQ(s.size(), 16u);
  auto pair = [&](int a, int b) { return cancel({s[a].position, s[b].position}); };
  auto move = [&](int a, const Vec3& by) {
    Edit e;
    e.op = Edit::Op::Move;
    e.singularities = {s[a].position};
    e.to = s[a].position + by;
    return e;
  };
  Edit rotate;
  rotate.op = Edit::Op::Rotate;
  rotate.angle = 0.4;
  rotate.region.kind = RegionSpec::Kind::Disk;
  rotate.region.center = s[11].position;
  rotate.region.radius = 0.6;
  d.edits = {pair(0, 1), move(5, Vec3(0.2, 0.1, 0)),  pair(8, 3),
             rotate,     move(14, Vec3(0.2, 0, 0.1)), pair(9, 13)};
  const AppliedEdits kept = applyEdits(df.field, d);
  ASSERT_TRUE(kept.singularities.has_value());
  const std::vector<bool> ok = {true, true, true, true, true, false};
  ASSERT_EQ(kept.results.size(), ok.size());
  for (size_t i = 0; i < ok.size(); ++i) EXPECT_EQ(kept.results[i].ok, ok[i]) << i;
  AnalysisOptions with_known;
  with_known.known_singularities = &*kept.singularities;
  const std::string incremental = reportBytes(df, kept.results, analyze(kept.field, with_known));

  // Each edit alone (applyEdit finds the singularities of the field it gets).
  VectorField field = df.field;
  std::vector<EditRecord> records;
  for (size_t i = 0; i < d.edits.size(); ++i) {
    AppliedEdits one = applyEdit(field, d.edits[i], static_cast<int>(i));
    field = std::move(one.field);
    records.push_back(one.results.front());
  }
  const std::string from_scratch = reportBytes(df, records, analyze(field));
  EXPECT_EQ(incremental, from_scratch);
  EXPECT_GT(incremental.size(), 1000u);
  EXPECT_LT(kept.singularities->size(), s.size());
}

// The README tutorial's field (a source, a saddle, a ccw center and a regular
// element on 600 x 400): the repelling focus at (127, 101) and the saddle at
// (296, 241) are joined by a separatrix about 225 px long, longer than the
// quarter diagonal (180 px) that N's separatrices are held to, and curved, so
// that the disks about the straight pair do not hold it; cancelling them
// must succeed (the tube about the traced orbit), as must the saddle with the
// focus at (466, 69). Each leaves the other focus exactly where it was.
TEST(Edits, TutorialPairsCancel) {
  Design d = parseDesign(R"({
    "version": 1,
    "domain": {"kind": "plane", "size": [600, 400]},
    "decay": 0.00005,
    "elements": [
      {"type": "source", "at": [120, 130]},
      {"type": "saddle", "at": [300, 200], "rotation": 0.4},
      {"type": "ccw_center", "at": [470, 100], "strength": 0.8},
      {"type": "regular", "at": [130, 340], "vector": [1, -0.3]}
    ]})");
  const DesignedField df = buildDesignField(d);
  const std::vector<Singularity> before = findSingularities(df.field);
  ASSERT_EQ(before.size(), 3u);
  const Vec3 source(127, 101, 0), saddle(296, 241, 0), focus(466, 69, 0);
  for (const auto& [plus, kept] : {std::pair{source, focus}, std::pair{focus, source}}) {
    d.edits = {cancel({plus, saddle})};
    const AppliedEdits out = applyEdits(df.field, d);
    ASSERT_EQ(out.results.size(), 1u);
    EXPECT_TRUE(out.results[0].ok) << out.results[0].message;
    const std::vector<Singularity> after = findSingularities(out.field);
    ASSERT_EQ(after.size(), 1u);
    const Singularity& k = before[nearestSingularity(before, kept)];
    EXPECT_EQ(after[0].type, k.type);
    EXPECT_EQ(after[0].point.face, k.point.face);
    EXPECT_EQ(after[0].position, k.position);
    EXPECT_GT(out.results[0].region_faces, 100);
  }
}

}  // namespace
}  // namespace vfd
