#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "vfd/core/document/report_io.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd {
namespace {

using json = nlohmann::json;

/// A report with one of everything: a saddle (with directions), a source, a
/// separatrix ending at the source and one at each other kind of end, a
/// periodic orbit and edit results with and without a partner.
Report sampleReport(bool planar) {
  Report r;
  r.planar_document = planar;
  r.domain = {289, 512, 1, 1};
  Singularity saddle;
  saddle.id = 0;
  saddle.type = SingularityType::Saddle;
  saddle.index = -1;
  saddle.point.face = 17;
  saddle.point.bary = {0.25, 0.5, 0.25};
  saddle.position = {100.5, 40.25, 0};
  saddle.jacobian << 1.0, 2.0, 3.0, -1.0;  // face frame (e1 = +x, e2 = -y on the plane)
  saddle.eigenvalues[0] = {std::sqrt(7.0), 0};
  saddle.eigenvalues[1] = {-std::sqrt(7.0), 0};
  saddle.incoming = {0.6, -0.8, 0};
  saddle.outgoing = {0.8, 0.6, 0};
  Singularity source;
  source.id = 1;
  source.type = SingularityType::RepellingFocus;
  source.index = 1;
  source.point.face = 3;
  source.position = {10, 20, 0};
  source.jacobian << 1, -2, 2, 1;
  source.eigenvalues[0] = {1, 2};
  source.eigenvalues[1] = {1, -2};
  r.topology.singularities = {saddle, source};
  r.topology.index_sum = 0;
  for (int end = 0; end <= static_cast<int>(Separatrix::End::Stalled); ++end) {
    Separatrix s;
    s.saddle = 0;
    s.kind = end % 2 ? Separatrix::Kind::Incoming : Separatrix::Kind::Outgoing;
    s.points = {{100.5, 40.25, 0}, {90, 30, 0}, {10, 20, 0}};
    s.faces = {17, 9, 3};
    s.end = static_cast<Separatrix::End>(end);
    s.end_singularity = end == 0 ? 1 : -1;
    s.length = 120.75;
    r.topology.separatrices.push_back(s);
  }
  PeriodicOrbit orbit;
  orbit.attracting = true;
  orbit.points = {{1, 1, 0}, {2, 1, 0}, {2, 2, 0}};
  r.topology.periodic_orbits.push_back(orbit);
  EditRecord cancel;
  cancel.op = Edit::Op::Cancel;
  cancel.ok = true;
  cancel.partner = Vec3(180, 150, 0);
  cancel.region_faces = 40;
  cancel.changed_vertices = 31;
  cancel.milliseconds = 2.5;
  EditRecord move;
  move.op = Edit::Op::Move;
  move.ok = false;
  move.message = "no path to the target avoids other singularities";
  EditRecord arrived;
  arrived.op = Edit::Op::Move;
  arrived.ok = true;
  arrived.arrived_as = SingularityType::RepellingFocus;
  r.edits = {cancel, move, arrived};
  return r;
}

TEST(ReportIo, PlaneReportsUseDocumentCoordinates) {
  const json j = reportToJson(sampleReport(true));
  EXPECT_EQ(j["coordinates"], "document");
  EXPECT_EQ(j["domain"]["vertices"], 289);
  EXPECT_EQ(j["domain"]["euler_characteristic"], 1);
  const json& s = j["singularities"][0];
  EXPECT_EQ(s["type"], "saddle");
  EXPECT_EQ(s["index"], -1);
  EXPECT_EQ(s["face"], 17);
  EXPECT_EQ(s["position"], json::array({100.5, 40.25, 0.0}));
  // S J S with S = diag(1, -1): off-diagonal entries change sign.
  EXPECT_EQ(s["jacobian"], json::parse("[[1.0, -2.0], [-3.0, -1.0]]"));
  EXPECT_EQ(s["directions"]["incoming"], json::array({0.6, -0.8, 0.0}));
  EXPECT_EQ(s["directions"]["outgoing"], json::array({0.8, 0.6, 0.0}));
  EXPECT_DOUBLE_EQ(s["eigenvalues"][0][0].get<double>(), std::sqrt(7.0));
  // A focus keeps its complex eigenvalues; no directions for non-saddles.
  EXPECT_EQ(j["singularities"][1]["eigenvalues"], json::parse("[[1.0, 2.0], [1.0, -2.0]]"));
  EXPECT_FALSE(j["singularities"][1].contains("directions"));
  EXPECT_EQ(j["singularities"][1]["type"], "repelling_focus");
}

TEST(ReportIo, DocumentJacobianActsOnDocumentCoordinates) {
  // J maps face-frame displacements to face-frame vectors. In document
  // coordinates (y down) the written matrix must map the document
  // displacement of a point to the document vector there.
  const Mesh plane = makePlaneGrid(4, 4, 2, 2);
  const Frame& f = plane.faceFrame(0);
  ASSERT_NEAR(f.e2.y(), -1.0, 1e-15);
  Report r;
  Singularity s;
  s.type = SingularityType::Degenerate;
  s.jacobian << 0.3, -1.7, 0.4, 2.2;
  r.topology.singularities.push_back(s);
  const json j = reportToJson(r);
  Mat2 doc;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) doc(a, b) = j["singularities"][0]["jacobian"][a][b].get<double>();
  const Vec3 d3(1.5, -0.5, 0);  // a displacement in world = document coordinates
  const Vec2 frame_disp = f.toLocal(d3);
  const Vec3 world_vec = f.toWorld(s.jacobian * frame_disp);
  const Vec2 doc_vec = doc * Vec2(d3.x(), d3.y());
  EXPECT_NEAR(doc_vec.x(), world_vec.x(), 1e-12);
  EXPECT_NEAR(doc_vec.y(), world_vec.y(), 1e-12);
}

TEST(ReportIo, SeparatrixEndsAndEdits) {
  const json j = reportToJson(sampleReport(true));
  const json& seps = j["separatrices"];
  ASSERT_EQ(seps.size(), 5u);
  EXPECT_EQ(seps[0]["end"], json::parse(R"({"singularity": 1})"));
  EXPECT_EQ(seps[1]["end"], json::parse(R"({"boundary": true})"));
  EXPECT_EQ(seps[2]["end"], json::parse(R"({"loop": true})"));
  EXPECT_EQ(seps[3]["end"], json::parse(R"({"max_length": true})"));
  EXPECT_EQ(seps[4]["end"], json::parse(R"({"stalled": true})"));
  EXPECT_EQ(seps[1]["kind"], "incoming");
  EXPECT_EQ(seps[0]["points"].size(), 3u);
  EXPECT_EQ(j["periodic_orbits"][0]["attracting"], true);
  const json& edits = j["edits"];
  EXPECT_EQ(edits[0]["op"], "cancel");
  EXPECT_EQ(edits[0]["partner"], json::array({180.0, 150.0, 0.0}));
  EXPECT_EQ(edits[0]["changed_vertices"], 31);
  EXPECT_FALSE(edits[1].contains("partner"));
  EXPECT_EQ(edits[1]["ok"], false);
  EXPECT_EQ(edits[1]["message"], "no path to the target avoids other singularities");
  EXPECT_FALSE(edits[1].contains("arrived_as"));
  EXPECT_EQ(edits[2]["arrived_as"], "repelling_focus");
}

void expectSameReport(const Report& a, const Report& b) {
  EXPECT_EQ(a.planar_document, b.planar_document);
  EXPECT_EQ(a.domain.vertices, b.domain.vertices);
  EXPECT_EQ(a.domain.faces, b.domain.faces);
  EXPECT_EQ(a.domain.euler_characteristic, b.domain.euler_characteristic);
  EXPECT_EQ(a.domain.boundary_loops, b.domain.boundary_loops);
  ASSERT_EQ(a.topology.singularities.size(), b.topology.singularities.size());
  for (size_t i = 0; i < a.topology.singularities.size(); ++i) {
    const Singularity &x = a.topology.singularities[i], &y = b.topology.singularities[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.index, y.index);
    EXPECT_EQ(x.point.face, y.point.face);
    EXPECT_EQ(x.point.bary, y.point.bary);
    EXPECT_EQ(x.position, y.position);
    EXPECT_EQ(x.jacobian, y.jacobian);
    EXPECT_EQ(x.eigenvalues[0], y.eigenvalues[0]);
    EXPECT_EQ(x.eigenvalues[1], y.eigenvalues[1]);
    if (x.type == SingularityType::Saddle) {
      EXPECT_EQ(x.incoming, y.incoming);
      EXPECT_EQ(x.outgoing, y.outgoing);
    }
  }
  EXPECT_EQ(a.topology.index_sum, b.topology.index_sum);
  ASSERT_EQ(a.topology.separatrices.size(), b.topology.separatrices.size());
  for (size_t i = 0; i < a.topology.separatrices.size(); ++i) {
    const Separatrix &x = a.topology.separatrices[i], &y = b.topology.separatrices[i];
    EXPECT_EQ(x.saddle, y.saddle);
    EXPECT_EQ(x.kind, y.kind);
    EXPECT_EQ(x.points, y.points);
    EXPECT_EQ(x.end, y.end);
    EXPECT_EQ(x.end_singularity, y.end_singularity);
    EXPECT_EQ(x.length, y.length);
  }
  ASSERT_EQ(a.topology.periodic_orbits.size(), b.topology.periodic_orbits.size());
  ASSERT_EQ(a.edits.size(), b.edits.size());
  for (size_t i = 0; i < a.edits.size(); ++i) {
    EXPECT_EQ(a.edits[i].op, b.edits[i].op);
    EXPECT_EQ(a.edits[i].ok, b.edits[i].ok);
    EXPECT_EQ(a.edits[i].message, b.edits[i].message);
    EXPECT_EQ(a.edits[i].partner, b.edits[i].partner);
    EXPECT_EQ(a.edits[i].arrived_as, b.edits[i].arrived_as);
    EXPECT_EQ(a.edits[i].region_faces, b.edits[i].region_faces);
    EXPECT_EQ(a.edits[i].changed_vertices, b.edits[i].changed_vertices);
    EXPECT_EQ(a.edits[i].milliseconds, b.edits[i].milliseconds);
  }
}

TEST(ReportIo, RoundTripsOnPlanesAndMeshes) {
  for (bool planar : {true, false}) {
    SCOPED_TRACE(planar ? "plane" : "mesh");
    const Report r = sampleReport(planar);
    const json j = reportToJson(r);
    EXPECT_EQ(j["coordinates"], planar ? "document" : "world");
    if (!planar) {
      EXPECT_EQ(j["singularities"][0]["jacobian"], json::parse("[[1.0, 2.0], [3.0, -1.0]]"));
    }
    expectSameReport(r, reportFromJson(json::parse(j.dump())));
  }
}

// The smoothest method's blend record: written only when present, read back
// exactly; reports without it load without one.
TEST(ReportIo, BlendRecordRoundTrips) {
  Report r = sampleReport(true);
  EXPECT_FALSE(reportToJson(r).contains("blend"));
  EXPECT_FALSE(reportFromJson(reportToJson(r)).blend);
  r.blend = BlendRecord{{1, 3}, 0.7125};
  const json j = reportToJson(r);
  EXPECT_EQ(j["blend"], json::parse(R"({"dropped": [1, 3], "max_angle": 0.7125})"));
  const Report back = reportFromJson(json::parse(j.dump()));
  ASSERT_TRUE(back.blend);
  EXPECT_EQ(back.blend->dropped, (std::vector<int>{1, 3}));
  EXPECT_EQ(back.blend->max_angle, 0.7125);
  json bad = j;
  bad["blend"]["dropped"][1] = -2;
  try {
    reportFromJson(bad);
    FAIL();
  } catch (const InvalidInputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("blend.dropped[1]: must be at least 0", 0), 0u)
        << e.what();
  }
}

TEST(ReportIo, NonFiniteValuesAreRefusedWithTheirPath) {
  Report r = sampleReport(true);
  r.topology.separatrices[2].points[1].y() = std::numeric_limits<double>::quiet_NaN();
  try {
    reportToJson(r);
    FAIL();
  } catch (const InvalidInputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("separatrices[2].points[1][1]: ", 0), 0u) << e.what();
  }
}

TEST(ReportIo, ReadingNamesTheJsonPath) {
  json j = reportToJson(sampleReport(true));
  j["singularities"][1]["type"] = "swirl";
  EXPECT_THROW(
      {
        try {
          reportFromJson(j);
        } catch (const InvalidInputError& e) {
          EXPECT_EQ(std::string(e.what()).rfind("singularities[1].type: ", 0), 0u) << e.what();
          throw;
        }
      },
      InvalidInputError);
  j = reportToJson(sampleReport(true));
  j["separatrices"][0]["end"] = json::object();
  EXPECT_THROW(reportFromJson(j), InvalidInputError);
  j = reportToJson(sampleReport(true));
  j.erase("domain");
  EXPECT_THROW(reportFromJson(j), InvalidInputError);
}

TEST(ReportIo, PolylinesAreWrittenSimplifiedToTheStatedTolerance) {
  Report r = sampleReport(true);
  // A separatrix traced densely along a quarter circle of radius 100 (a point
  // every 0.01 radian), and a straight periodic-orbit run.
  Separatrix& s = r.topology.separatrices[0];
  s.points.clear();
  for (int i = 0; i <= 157; ++i)
    s.points.emplace_back(100 * std::cos(0.01 * i), 100 * std::sin(0.01 * i), 0);
  r.topology.periodic_orbits[0].points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  r.polyline_tolerance = 0.5;
  const json j = reportToJson(r);
  EXPECT_EQ(j["polyline_tolerance"], 0.5);
  // A chord of angle a is 100 a^2 / 8 from the arc: a <= 0.2 rad, so 1.57 rad
  // needs 8 to 16 chords (Douglas-Peucker halves, it does not place optimally).
  const json& pts = j["separatrices"][0]["points"];
  EXPECT_GE(pts.size(), 9u);
  EXPECT_LE(pts.size(), 17u);
  EXPECT_EQ(pts.front(), json::array({100.0, 0.0, 0.0}));
  EXPECT_EQ(j["separatrices"][0]["length"], 120.75);  // the traced length, not the chords'
  EXPECT_EQ(j["periodic_orbits"][0]["points"], json::parse("[[0, 0, 0], [3, 0, 0]]"));
  // Reading it back gives the tolerance and the written points.
  const Report back = reportFromJson(j);
  EXPECT_EQ(back.polyline_tolerance, 0.5);
  EXPECT_EQ(back.topology.separatrices[0].points.size(), pts.size());
  // Tolerance 0: every traced point.
  r.polyline_tolerance = 0;
  EXPECT_EQ(reportToJson(r)["separatrices"][0]["points"].size(), 158u);
  r.polyline_tolerance = -1;
  EXPECT_THROW(reportToJson(r), InvalidInputError);
}

TEST(ReportIo, ReportsWithoutATolerance) {
  json j = reportToJson(sampleReport(false));
  j.erase("polyline_tolerance");
  EXPECT_EQ(reportFromJson(j).polyline_tolerance, 0.0);
  j["polyline_tolerance"] = -0.1;
  EXPECT_THROW(reportFromJson(j), InvalidInputError);
}

}  // namespace
}  // namespace vfd
