#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "test_support.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

void expectSameRegion(const RegionSpec& a, const RegionSpec& b) {
  EXPECT_EQ(a.kind, b.kind);
  ASSERT_EQ(a.polygon.size(), b.polygon.size());
  for (size_t i = 0; i < a.polygon.size(); ++i) EXPECT_EQ(a.polygon[i], b.polygon[i]);
  EXPECT_EQ(a.center, b.center);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.faces, b.faces);
}

/// Field-by-field, bit-exact comparison.
void expectSameDesign(const Design& a, const Design& b) {
  EXPECT_EQ(a.version, b.version);
  EXPECT_EQ(a.domain.kind, b.domain.kind);
  EXPECT_EQ(a.domain.size, b.domain.size);
  EXPECT_EQ(a.domain.resolution, b.domain.resolution);
  EXPECT_EQ(a.domain.path, b.domain.path);
  EXPECT_EQ(a.domain.subdivide, b.domain.subdivide);
  EXPECT_EQ(a.decay, b.decay);
  EXPECT_EQ(a.transport, b.transport);
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.smoothest.support_rings, b.smoothest.support_rings);
  ASSERT_EQ(a.elements.size(), b.elements.size());
  for (size_t i = 0; i < a.elements.size(); ++i) {
    SCOPED_TRACE("element " + std::to_string(i));
    const Element &x = a.elements[i], &y = b.elements[i];
    EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.at, y.at);
    EXPECT_EQ(x.strength, y.strength);
    EXPECT_EQ(x.rotation, y.rotation);
    EXPECT_EQ(x.scale, y.scale);
    EXPECT_EQ(x.decay, y.decay);
    EXPECT_EQ(x.vector, y.vector);
  }
  ASSERT_EQ(a.edits.size(), b.edits.size());
  for (size_t i = 0; i < a.edits.size(); ++i) {
    SCOPED_TRACE("edit " + std::to_string(i));
    const Edit &x = a.edits[i], &y = b.edits[i];
    EXPECT_EQ(x.op, y.op);
    EXPECT_EQ(x.angle, y.angle);
    EXPECT_EQ(x.axis, y.axis);
    expectSameRegion(x.region, y.region);
    ASSERT_EQ(x.singularities.size(), y.singularities.size());
    for (size_t k = 0; k < x.singularities.size(); ++k)
      EXPECT_EQ(x.singularities[k], y.singularities[k]);
    EXPECT_EQ(x.to, y.to);
  }
}

const char* kFullPlane = R"({
  "version": 1,
  "domain": {"kind": "plane", "size": [640, 480.5], "resolution": 96},
  "decay": 0.0005,
  "elements": [
    {"type": "source", "at": [256, 256], "strength": 1.5, "rotation": 0.25,
     "scale": [1.0, 2.0], "decay": 0.001},
    {"type": "sink", "at": [10.125, 20]},
    {"type": "saddle", "at": [300, 100, 0], "rotation": -1.0e-3},
    {"type": "cw_center", "at": [1, 2], "strength": 0.1},
    {"type": "ccw_center", "at": [3, 4], "scale": [0.5, 0.25]},
    {"type": "regular", "at": [100, 80], "vector": [1.0, 0.2]}
  ],
  "edits": [
    {"op": "rotate", "angle": 1.5708, "region": {"polygon": [[0,0],[256,0],[256,256]]}},
    {"op": "rotate", "angle": -0.5},
    {"op": "reflect", "axis": 0.7},
    {"op": "reflect", "region": {"faces": [1, 2, 3]}},
    {"op": "smooth", "region": {"disk": {"center": [300, 200], "radius": 60}}},
    {"op": "cancel", "singularities": [[120, 140], [180, 150]]},
    {"op": "cancel", "singularity": [120, 140]},
    {"op": "move", "singularity": [200, 300], "to": [400, 100]}
  ]
})";

TEST(DesignIo, ParsesEveryFieldOfTheDocument) {
  const Design d = parseDesign(kFullPlane, "/some/folder");
  EXPECT_EQ(d.base_dir, fs::path("/some/folder"));
  EXPECT_EQ(d.domain.kind, Domain::Kind::Plane);
  EXPECT_EQ(d.domain.size, Vec2(640, 480.5));
  EXPECT_EQ(d.domain.resolution, 96);
  ASSERT_TRUE(d.decay.has_value());
  EXPECT_EQ(*d.decay, 0.0005);
  ASSERT_EQ(d.elements.size(), 6u);
  EXPECT_EQ(d.elements[0].type, ElementType::Source);
  EXPECT_EQ(d.elements[0].strength, 1.5);
  EXPECT_EQ(d.elements[0].rotation, 0.25);
  EXPECT_EQ(d.elements[0].scale, Vec2(1.0, 2.0));
  EXPECT_EQ(d.elements[0].decay, 0.001);
  EXPECT_EQ(d.elements[1].at, Vec3(10.125, 20, 0));
  EXPECT_EQ(d.elements[1].strength, 1.0);  // defaults
  EXPECT_EQ(d.elements[1].rotation, 0.0);
  EXPECT_FALSE(d.elements[1].decay.has_value());
  EXPECT_EQ(d.elements[2].type, ElementType::Saddle);
  EXPECT_EQ(d.elements[3].type, ElementType::CwCenter);
  EXPECT_EQ(d.elements[4].type, ElementType::CcwCenter);
  EXPECT_EQ(d.elements[5].type, ElementType::Regular);
  EXPECT_EQ(d.elements[5].vector, Vec3(1.0, 0.2, 0));
  ASSERT_EQ(d.edits.size(), 8u);
  EXPECT_EQ(d.edits[0].op, Edit::Op::Rotate);
  EXPECT_EQ(d.edits[0].region.kind, RegionSpec::Kind::Polygon);
  EXPECT_EQ(d.edits[0].region.polygon.size(), 3u);
  EXPECT_EQ(d.edits[1].region.kind, RegionSpec::Kind::Whole);
  EXPECT_EQ(d.edits[2].axis, 0.7);
  EXPECT_EQ(d.edits[3].axis, 0.0);
  EXPECT_EQ(d.edits[3].region.faces, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(d.edits[4].region.kind, RegionSpec::Kind::Disk);
  EXPECT_EQ(d.edits[4].region.center, Vec3(300, 200, 0));
  EXPECT_EQ(d.edits[4].region.radius, 60.0);
  EXPECT_EQ(d.edits[5].singularities.size(), 2u);
  EXPECT_EQ(d.edits[6].singularities.size(), 1u);
  EXPECT_EQ(d.edits[7].op, Edit::Op::Move);
  EXPECT_EQ(d.edits[7].to, Vec3(400, 100, 0));
}

TEST(DesignIo, MinimalDocumentsTakeTheDefaults) {
  const Design d = parseDesign(R"({"version": 1, "domain": {"kind": "plane", "size": [8, 4]}})");
  EXPECT_EQ(d.domain.resolution, Domain{}.resolution);
  EXPECT_FALSE(d.decay.has_value());
  EXPECT_TRUE(d.elements.empty());
  EXPECT_TRUE(d.edits.empty());
  const Design m = parseDesign(R"({"version": 1.0, "domain": {"kind": "mesh", "path": "b.ply"}})");
  EXPECT_EQ(m.domain.kind, Domain::Kind::Mesh);
  EXPECT_EQ(m.domain.subdivide, 1);
  const Design i = parseDesign(
      R"({"version": 1, "domain": {"kind": "image", "path": "p.jpg", "resolution": 7}})");
  EXPECT_EQ(i.domain.kind, Domain::Kind::Image);
  EXPECT_EQ(i.domain.resolution, 7);
}

TEST(DesignIo, PlaneDocumentRoundTripsExactly) {
  const Design d = parseDesign(kFullPlane);
  const Design back = designFromJson(json::parse(designToJson(d).dump()));
  expectSameDesign(d, back);
  // Writing is stable: the second document equals the first.
  EXPECT_EQ(designToJson(back), designToJson(d));
}

TEST(DesignIo, MeshDocumentRoundTripsExactly) {
  Design d;
  d.domain.kind = Domain::Kind::Mesh;
  d.domain.path = "meshes/bunny.ply";
  d.domain.subdivide = 0;
  Element e;
  e.type = ElementType::Saddle;
  e.at = {0.1, -0.2, 1.0 / 3.0};  // not representable in few digits
  e.rotation = 3.141592653589793;
  e.decay = 1e-7;
  d.elements.push_back(e);
  Element r;
  r.type = ElementType::Regular;
  r.at = {0, 0, 1};
  r.vector = {0.0, 1e-300, -2.5};
  d.elements.push_back(r);
  Edit smooth;
  smooth.op = Edit::Op::Smooth;
  smooth.region.kind = RegionSpec::Kind::Disk;
  smooth.region.center = {0.5, 0.25, 0.0};  // z = 0 stays 3D on a mesh
  smooth.region.radius = 0.125;
  d.edits.push_back(smooth);
  const json doc = designToJson(d);
  EXPECT_EQ(doc["edits"][0]["region"]["disk"]["center"].size(), 3u);
  EXPECT_FALSE(doc.contains("transport"));
  expectSameDesign(d, designFromJson(json::parse(doc.dump())));
  for (const Transport t : {Transport::ShortestPath, Transport::VectorHeat}) {
    d.transport = t;
    const json with = designToJson(d);
    EXPECT_EQ(with["transport"], toString(t));
    EXPECT_EQ(designFromJson(json::parse(with.dump())).transport, t);
  }
  EXPECT_FALSE(doc.contains("method"));  // paper, the default, is not written
  EXPECT_EQ(designFromJson(doc).method, Method::Paper);
  d.method = Method::Smoothest;
  const json with_method = designToJson(d);
  EXPECT_EQ(with_method["method"], "smoothest");
  EXPECT_EQ(designFromJson(json::parse(with_method.dump())).method, Method::Smoothest);
  EXPECT_FALSE(with_method.contains("smoothest"));  // default options are not written
  d.smoothest.support_rings = 5;
  const json with_rings = designToJson(d);
  EXPECT_EQ(with_rings["smoothest"], json::parse(R"({"support_rings": 5})"));
  EXPECT_EQ(designFromJson(json::parse(with_rings.dump())).smoothest.support_rings, 5);
  d.method = Method::Paper;  // options of another method are not written
  EXPECT_FALSE(designToJson(d).contains("smoothest"));
  for (const char* kind :
       {R"({"kind": "plane", "size": [64, 32]})", R"({"kind": "image", "path": "p.png"})"}) {
    const Design planar = parseDesign(std::string(R"({"version": 1, "domain": )") + kind +
                                      R"(, "method": "smoothest", "smoothest": {"support_rings": 0},
                                          "elements": [{"type": "sink", "at": [3, 4]}]})");
    EXPECT_EQ(planar.method, Method::Smoothest);
    EXPECT_EQ(planar.smoothest.support_rings, 0);
    const Design again = designFromJson(json::parse(designToJson(planar).dump()));
    EXPECT_EQ(again.method, Method::Smoothest);
    EXPECT_EQ(again.smoothest.support_rings, 0);
    expectSameDesign(planar, again);
  }
  EXPECT_EQ(parseDesign(R"({"version": 1, "domain": {"kind": "mesh", "path": "m.ply"},
                            "method": "paper"})")
                .method,
            Method::Paper);
}

TEST(DesignIo, SaveAndLoadRoundTripAndRebaseRelativePaths) {
  const fs::path dir = fs::temp_directory_path() / ("vfd_design_io_" + std::to_string(::getpid()));
  fs::create_directories(dir / "sub");
  Design d = parseDesign(R"({"version": 1, "domain": {"kind": "mesh", "path": "meshes/m.ply"},
                             "elements": [{"type": "sink", "at": [1, 2, 3]}]})",
                         dir);
  saveDesign(d, dir / "d.json");
  const Design same = loadDesign(dir / "d.json");
  expectSameDesign(d, same);
  EXPECT_EQ(same.resolvedPath().lexically_normal(), (dir / "meshes/m.ply").lexically_normal());
  // Saved into another folder, the relative path still names the same file.
  saveDesign(d, dir / "sub" / "d.json");
  const Design moved = loadDesign(dir / "sub" / "d.json");
  EXPECT_EQ(moved.domain.path, "../meshes/m.ply");
  EXPECT_EQ(moved.resolvedPath().lexically_normal(), (dir / "meshes/m.ply").lexically_normal());
  fs::remove_all(dir);
}

TEST(DesignIo, SavingRefusesNonFiniteValues) {
  Design d;
  Element e;
  e.at = {std::numeric_limits<double>::infinity(), 0, 0};
  d.elements.push_back(e);
  try {
    designToJson(d);
    FAIL() << "expected InvalidInputError";
  } catch (const InvalidInputError& err) {
    EXPECT_EQ(std::string(err.what()).rfind("elements[0].at: ", 0), 0u) << err.what();
  }
}

struct BadCase {
  const char* text;
  const char* message;  // expected start of the message
};

/// A plane document with `elements` replaced by `el` (or other keys merged).
std::string planeWith(const std::string& extra) {
  return R"({"version": 1, "domain": {"kind": "plane", "size": [512, 512]})" +
         (extra.empty() ? std::string() : ", " + extra) + "}";
}

class DesignIoErrors : public testing::TestWithParam<BadCase> {};

TEST_P(DesignIoErrors, NamesTheJsonPathOfTheOffendingValue) {
  const BadCase& c = GetParam();
  try {
    parseDesign(c.text);
    FAIL() << "accepted: " << c.text;
  } catch (const InvalidInputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(c.message, 0), 0u)
        << "message: " << msg << "\nexpected start: " << c.message;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

const std::string kSorce =
    planeWith(R"("elements": [{"type": "source", "at": [1, 1]}, {"type": "sink", "at": [2, 2]},
   {"type": "saddle", "at": [3, 3]}, {"type": "sorce", "at": [4, 4]}])");
const std::string kHuge =
    planeWith(R"("elements": [{"type": "source", "at": [1, 1], "strength": 1e999}])");
const std::string kNaN =
    planeWith(R"("elements": [{"type": "source", "at": [1, 1], "strength": "NaN"}])");
const std::string kNegDecay = planeWith(R"("decay": -0.5)");
const std::string kZeroDecay =
    planeWith(R"("elements": [{"type": "sink", "at": [1, 1], "decay": 0}])");
const std::string kUnknownKey =
    planeWith(R"("elements": [{"type": "sink", "at": [1, 1], "strenght": 2}])");
const std::string kUnknownRoot = planeWith(R"("colour": "red")");
const std::string kAtString = planeWith(R"("elements": [{"type": "sink", "at": "middle"}])");
const std::string kAtLen = planeWith(R"("elements": [{"type": "sink", "at": [1, 2, 3, 4]}])");
const std::string kAtZ = planeWith(R"("elements": [{"type": "sink", "at": [1, 2, 3]}])");
const std::string kAtComponent = planeWith(R"("elements": [{"type": "sink", "at": [1, null]}])");
const std::string kNoAt = planeWith(R"("elements": [{"type": "sink"}])");
const std::string kNoType = planeWith(R"("elements": [{"at": [1, 1]}])");
const std::string kTypeNumber = planeWith(R"("elements": [{"type": 3, "at": [1, 1]}])");
const std::string kNoVector = planeWith(R"("elements": [{"type": "regular", "at": [1, 1]}])");
const std::string kScaleLen =
    planeWith(R"("elements": [{"type": "sink", "at": [1, 1], "scale": [1]}])");
const std::string kScaleNeg =
    planeWith(R"("elements": [{"type": "sink", "at": [1, 1], "scale": [1, -2]}])");
const std::string kStrengthZero =
    planeWith(R"("elements": [{"type": "sink", "at": [1, 1], "strength": 0}])");
const std::string kRotationBool =
    planeWith(R"("elements": [{"type": "sink", "at": [1, 1], "rotation": true}])");
const std::string kElementsObject = planeWith(R"("elements": {"type": "sink"})");
const std::string kElementNotObject = planeWith(R"("elements": [[1, 2]])");
const std::string kEditsObject = planeWith(R"("edits": {})");
const std::string kUnknownOp = planeWith(R"("edits": [{"op": "spin"}])");
const std::string kNoOp = planeWith(R"("edits": [{"angle": 1}])");
const std::string kRotateNoAngle = planeWith(R"("edits": [{"op": "rotate"}])");
const std::string kRotateExtra = planeWith(R"("edits": [{"op": "rotate", "angle": 1, "axis": 2}])");
const std::string kSmoothNoRegion = planeWith(R"("edits": [{"op": "smooth"}])");
const std::string kRegionTwo = planeWith(
    R"("edits": [{"op": "smooth", "region": {"faces": [1], "disk": {"center": [1, 1], "radius": 1}}}])");
const std::string kRegionEmpty = planeWith(R"("edits": [{"op": "smooth", "region": {}}])");
const std::string kRegionUnknown =
    planeWith(R"("edits": [{"op": "smooth", "region": {"circle": 3}}])");
const std::string kPolygonShort =
    planeWith(R"("edits": [{"op": "smooth", "region": {"polygon": [[0, 0], [1, 1]]}}])");
const std::string kDiskRadius = planeWith(
    R"("edits": [{"op": "smooth", "region": {"disk": {"center": [1, 1], "radius": -3}}}])");
const std::string kDiskNoCenter =
    planeWith(R"("edits": [{"op": "smooth", "region": {"disk": {"radius": 3}}}])");
const std::string kFacesNeg =
    planeWith(R"("edits": [{"op": "smooth", "region": {"faces": [0, -1]}}])");
const std::string kFacesFrac =
    planeWith(R"("edits": [{"op": "smooth", "region": {"faces": [0.5]}}])");
const std::string kFacesEmpty =
    planeWith(R"("edits": [{"op": "smooth", "region": {"faces": []}}])");
const std::string kCancelThree =
    planeWith(R"("edits": [{"op": "cancel", "singularities": [[1, 1], [2, 2], [3, 3]]}])");
const std::string kCancelBoth = planeWith(
    R"("edits": [{"op": "cancel", "singularities": [[1, 1], [2, 2]], "singularity": [1, 1]}])");
const std::string kCancelNone = planeWith(R"("edits": [{"op": "cancel"}])");
const std::string kMoveNoTo = planeWith(R"("edits": [{"op": "move", "singularity": [1, 1]}])");

const BadCase kBadCases[] = {
    {kSorce.c_str(), "elements[3].type: unknown type \"sorce\""},
    {kHuge.c_str(), "elements[0].strength: number is not finite"},
    {kNaN.c_str(), "elements[0].strength: expected a number, got a string \"NaN\""},
    {kNegDecay.c_str(), "decay: must be greater than 0, got -0.5"},
    {kZeroDecay.c_str(), "elements[0].decay: must be greater than 0"},
    {kUnknownKey.c_str(), "elements[0].strenght: unknown key"},
    {kUnknownRoot.c_str(), "colour: unknown key"},
    {kAtString.c_str(), "elements[0].at: expected an array, got a string"},
    {kAtLen.c_str(), "elements[0].at: expected 2 or 3 numbers, got 4"},
    {kAtZ.c_str(), "elements[0].at[2]: points on a plane or image domain have z = 0"},
    {kAtComponent.c_str(), "elements[0].at[1]: expected a number, got null"},
    {kNoAt.c_str(), "elements[0].at: missing required key"},
    {kNoType.c_str(), "elements[0].type: missing required key"},
    {kTypeNumber.c_str(), "elements[0].type: expected a string, got a number 3"},
    {kNoVector.c_str(), "elements[0].vector: missing required key"},
    {kScaleLen.c_str(), "elements[0].scale: expected 2 numbers, got 1"},
    {kScaleNeg.c_str(), "elements[0].scale[1]: must be greater than 0"},
    {kStrengthZero.c_str(), "elements[0].strength: must be greater than 0"},
    {kRotationBool.c_str(), "elements[0].rotation: expected a number, got a boolean"},
    {kElementsObject.c_str(), "elements: expected an array, got an object"},
    {kElementNotObject.c_str(), "elements[0]: expected an object, got an array"},
    {kEditsObject.c_str(), "edits: expected an array"},
    {kUnknownOp.c_str(), "edits[0].op: unknown op \"spin\""},
    {kNoOp.c_str(), "edits[0].op: missing required key"},
    {kRotateNoAngle.c_str(), "edits[0].angle: missing required key"},
    {kRotateExtra.c_str(), "edits[0].axis: unknown key in a rotate edit"},
    {kSmoothNoRegion.c_str(), "edits[0].region: missing required key"},
    {kRegionTwo.c_str(), "edits[0].region: a region has exactly one of"},
    {kRegionEmpty.c_str(), "edits[0].region: a region has exactly one of"},
    {kRegionUnknown.c_str(), "edits[0].region.circle: unknown key"},
    {kPolygonShort.c_str(), "edits[0].region.polygon: a polygon needs at least 3 points"},
    {kDiskRadius.c_str(), "edits[0].region.disk.radius: must be greater than 0"},
    {kDiskNoCenter.c_str(), "edits[0].region.disk.center: missing required key"},
    {kFacesNeg.c_str(), "edits[0].region.faces[1]: must be at least 0"},
    {kFacesFrac.c_str(), "edits[0].region.faces[0]: expected an integer"},
    {kFacesEmpty.c_str(), "edits[0].region.faces: needs at least one face index"},
    {kCancelThree.c_str(), "edits[0].singularities: expected 2 positions"},
    {kCancelBoth.c_str(), "edits[0].singularity: give either singularity or singularities"},
    {kCancelNone.c_str(), "edits[0].singularities: missing required key"},
    {kMoveNoTo.c_str(), "edits[0].to: missing required key"},
    {R"({"domain": {"kind": "plane", "size": [1, 1]}})", "version: missing required key"},
    {R"({"version": 2, "domain": {"kind": "plane", "size": [1, 1]}})",
     "version: unsupported version 2"},
    {R"({"version": "1", "domain": {"kind": "plane", "size": [1, 1]}})",
     "version: unsupported version \"1\""},
    {R"({"version": 1})", "domain: missing required key"},
    {R"({"version": 1, "domain": "plane"})", "domain: expected an object, got a string"},
    {R"({"version": 1, "domain": {"size": [1, 1]}})", "domain.kind: missing required key"},
    {R"({"version": 1, "domain": {"kind": "sphere"}})", "domain.kind: unknown kind \"sphere\""},
    {R"({"version": 1, "domain": {"kind": "plane"}})", "domain.size: missing required key"},
    {R"({"version": 1, "domain": {"kind": "plane", "size": [1, 2, 3]}})",
     "domain.size: expected 2 numbers"},
    {R"({"version": 1, "domain": {"kind": "plane", "size": [0, 2]}})",
     "domain.size[0]: must be greater than 0"},
    {R"({"version": 1, "domain": {"kind": "plane", "size": [1, 1], "resolution": 0}})",
     "domain.resolution: must be at least 1"},
    {R"({"version": 1, "domain": {"kind": "plane", "size": [1, 1], "resolution": 1e9}})",
     "domain.resolution: must be at most"},
    {R"({"version": 1, "domain": {"kind": "plane", "size": [1, 1], "resolution": 12.5}})",
     "domain.resolution: expected an integer"},
    {R"({"version": 1, "domain": {"kind": "plane", "size": [1, 1], "subdivide": 1}})",
     "domain.subdivide: unknown key in a plane domain"},
    {R"({"version": 1, "domain": {"kind": "mesh"}})", "domain.path: missing required key"},
    {R"({"version": 1, "domain": {"kind": "mesh", "path": ""}})", "domain.path: must not be empty"},
    {R"({"version": 1, "domain": {"kind": "mesh", "path": 7}})",
     "domain.path: expected a string, got a number 7"},
    {R"({"version": 1, "domain": {"kind": "mesh", "path": "m.ply", "subdivide": -1}})",
     "domain.subdivide: must be at least 0"},
    {R"({"version": 1, "domain": {"kind": "mesh", "path": "m.ply", "resolution": 3}})",
     "domain.resolution: unknown key in a mesh domain"},
    {R"({"version": 1, "domain": {"kind": "mesh", "path": "m.ply"}, "elements": [{"type": "sink", "at": [1, 2]}]})",
     "elements[0].at: a mesh domain needs 3D points"},
    {R"({"version": 1, "domain": {"kind": "image", "path": "p.png", "size": [3, 3]}})",
     "domain.size: unknown key in an image domain"},
    {R"([1, 2])", "document: expected an object, got an array"},
    {R"({"version": 1, "domain": {"kind": "plane", "size": [1, 1]}, })",
     "line 1, column 61: syntax error"},
    {"", "line 1, column 1: syntax error"},
    {R"({"version": 1, "domain": {"kind": "plane", "size": [1, 1e400]}})",
     "domain.size[1]: number is not finite"},
    {R"({"version": 1, "decay": 1, "domain": {"kind": "plane", "size": [1, 1]}, "decay": 2})",
     "decay: duplicate key"},
    {"{\n  \"version\": 1,\n  x\n}", "line 3, column 3: syntax error"},
    {R"({"version": 1, "domain": {"kind": "mesh", "path": "m.ply"}, "transport": "heat"})",
     "transport: unknown transport \"heat\" (expected shortest_path or vector_heat)"},
    {R"({"version": 1, "domain": {"kind": "mesh", "path": "m.ply"}, "transport": 1})",
     "transport: expected a string, got a number 1"},
    {R"({"version": 1, "domain": {"kind": "image", "path": "p.png"}, "transport": "vector_heat"})",
     "transport: only mesh domains carry fields by a transport (this domain is an image)"},
    {R"({"version": 1, "domain": {"kind": "mesh", "path": "m.ply"}, "method": "smooth"})",
     "method: unknown method \"smooth\" (expected paper or smoothest)"},
    {R"({"version": 1, "domain": {"kind": "mesh", "path": "m.ply"}, "method": ["paper"]})",
     "method: expected a string, got an array"},
    {R"({"version": 1, "domain": {"kind": "plane", "size": [1, 1]}, "smoothest": {}})",
     "smoothest: options of the smoothest method, but the document's method is paper (add "
     "\"method\": \"smoothest\")"},
    {R"({"version": 1, "domain": {"kind": "plane", "size": [1, 1]}, "method": "smoothest",
         "smoothest": {"support_rings": -1}})",
     "smoothest.support_rings: must be at least 0, got -1"},
    {R"({"version": 1, "domain": {"kind": "plane", "size": [1, 1]}, "method": "smoothest",
         "smoothest": {"support_rings": 17}})",
     "smoothest.support_rings: must be at most 16, got 17"},
    {R"({"version": 1, "domain": {"kind": "plane", "size": [1, 1]}, "method": "smoothest",
         "smoothest": {"support_rings": 1.5}})",
     "smoothest.support_rings: expected an integer, got a number 1.5"},
    {R"({"version": 1, "domain": {"kind": "mesh", "path": "m.ply"}, "method": "smoothest",
         "smoothest": {"rings": 2}})",
     "smoothest.rings: unknown key in the smoothest options (allowed: support_rings)"},
    {R"({"version": 1, "domain": {"kind": "mesh", "path": "m.ply"}, "method": "smoothest",
         "smoothest": [2]})",
     "smoothest: expected an object, got an array"},
};

INSTANTIATE_TEST_SUITE_P(BadDocuments, DesignIoErrors, testing::ValuesIn(kBadCases));

TEST(DesignIo, LoadNamesTheFile) {
  const fs::path dir =
      fs::temp_directory_path() / ("vfd_design_load_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path bad = dir / "bad.json";
  std::ofstream(bad) << kSorce;
  try {
    loadDesign(bad);
    FAIL();
  } catch (const InvalidInputError& e) {
    EXPECT_EQ(std::string(e.what()),
              bad.string() +
                  ": elements[3].type: unknown type \"sorce\" "
                  "(expected source, sink, saddle, cw_center, ccw_center or regular)");
  }
  EXPECT_THROW(loadDesign(dir / "missing.json"), IoError);
  EXPECT_THROW(loadDesign(dir), IoError);
  try {
    loadDesign(dir / "missing.json");
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir / "missing.json").string() + ": cannot open", 0),
              0u);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vfd
