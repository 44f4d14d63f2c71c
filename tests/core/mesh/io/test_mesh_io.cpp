// Mesh loading (OBJ, PLY ascii/binary LE/BE, OFF), the bad-input corpus with
// its exact error categories and warnings, PLY round trips, real meshes.
#include <gtest/gtest.h>

#include <unistd.h>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <numbers>
#include <random>

#include "core/mesh_checks.hpp"
#include "test_support.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd {
namespace {

namespace fs = std::filesystem;
using test::expectConsistentAdjacency;
using test::gaussBonnetDefect;

class MeshIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vfd_mesh_io_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& bytes) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  fs::path dir_;
};

// ---- binary PLY writer for tests (any scalar types, either byte order)

template <class T>
void put(std::string& out, T v, bool big) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big != (std::endian::native == std::endian::big)) std::reverse(b, b + sizeof(T));
  out.append(b, sizeof(T));
}

const std::vector<Vec3> kTetra{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const std::vector<Eigen::Vector3i> kTetraFaces{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

void expectTetra(const Mesh& m) {
  ASSERT_EQ(m.numVertices(), 4);
  ASSERT_EQ(m.numFaces(), 4);
  for (int v = 0; v < 4; ++v) EXPECT_EQ(m.position(v), kTetra[v]);
  for (int f = 0; f < 4; ++f) EXPECT_EQ(m.face(f), kTetraFaces[f]);
  EXPECT_EQ(m.eulerCharacteristic(), 2);
}

TEST_F(MeshIo, ObjPolygonsNegativeIndicesAndSlashForms) {
  // A cube: quads with v, v/vt, v//vn, v/vt/vn references and negative indices.
  const auto p = write("cube.obj", R"(# cube
mtllib cube.mtl
o cube
v -1 -1 -1
v 1 -1 -1
v 1 1 -1
v -1 1 -1
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1   # trailing comment
vt 0 0
vn 0 0 1
s off
usemtl m
f 1 4 3 2
f 5/1 6/1 7/1 8/1
f 1//1 2//1 6//1 5//1
f 2/1/1 3/1/1 7/1/1 6/1/1
f -5 -1 -2 -6
f 4 1 5 8
)");
  const MeshLoadResult r = loadMesh(p);
  for (const auto& w : r.warnings) ADD_FAILURE() << w.message;
  EXPECT_EQ(r.mesh.numVertices(), 8);
  EXPECT_EQ(r.mesh.numFaces(), 12);
  EXPECT_EQ(r.mesh.eulerCharacteristic(), 2);
  EXPECT_TRUE(r.mesh.boundaryLoops().empty());
  EXPECT_NEAR(test::signedVolume(r.mesh), 8.0, 1e-12);
  expectConsistentAdjacency(r.mesh);
}

TEST_F(MeshIo, NonConvexPolygonsAreEarClipped) {
  // An L-shaped hexagon (area 3) and a U-shaped octagon (area 5), not in the xy plane.
  const auto p = write("l.obj", R"(v 0 0 0
v 2 0 0
v 2 1 0
v 1 1 0
v 1 2 0
v 0 2 0
v 0 0 5
v 3 0 5
v 3 2 5
v 2 2 5
v 2 1 5
v 1 1 5
v 1 2 5
v 0 2 5
f 3 4 5 6 1 2
f 13 14 7 8 9 10 11 12
)");
  const MeshLoadResult r = loadMesh(p);
  EXPECT_TRUE(r.has(MeshWarningKind::MultipleComponents));
  const Mesh& m = r.mesh;
  ASSERT_EQ(m.numFaces(), 4 + 6);
  double area_l = 0, area_u = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    EXPECT_NEAR(m.faceNormal(f).z(), 1.0, 1e-12) << "face " << f << " folds over";
    (m.position(m.face(f)[0]).z() == 0 ? area_l : area_u) += m.faceArea(f);
  }
  EXPECT_NEAR(area_l, 3.0, 1e-12);
  EXPECT_NEAR(area_u, 5.0, 1e-12);
  for (const auto& loop : m.boundaryLoops()) EXPECT_TRUE(loop.size() == 6 || loop.size() == 8);
}

// ---- inputs that once took the fuzzer's whole timeout (issue 18): each now costs about its
// size. (Speed itself is not timed here; these pin what the fast paths must still produce.)

// The comb: `teeth` spikes of height 10 along x over a flat back, counter-clockwise in z = z0,
// as OBJ lines; its area by the shoelace formula.
struct Comb {
  std::string obj;
  double area = 0;
};
Comb combObj(int teeth, double z0, int first_index) {
  std::vector<Vec2> p;
  for (int i = 0; i < 2 * teeth; ++i) p.emplace_back(i, i % 2 == 0 ? 1.0 : 10.0);
  p.emplace_back(2 * teeth - 1, -1.0);
  p.emplace_back(0, -1.0);
  std::reverse(p.begin(), p.end());  // counter-clockwise
  Comb c;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 &a = p[i], &b = p[(i + 1) % p.size()];
    c.area += 0.5 * (a.x() * b.y() - b.x() * a.y());
    c.obj += "v " + std::to_string(a.x()) + " " + std::to_string(a.y()) + " " + std::to_string(z0) +
             "\n";
  }
  // Start the face at a tooth tip, far from the ears near the back.
  c.obj += "f";
  for (std::size_t i = 0; i < p.size(); ++i)
    c.obj += " " + std::to_string(first_index + (i + teeth) % p.size());
  c.obj += "\n";
  return c;
}

TEST_F(MeshIo, AHugeNonConvexPolygonIsEarClipped) {
  const Comb comb = combObj(511, 0.0, 1);  // 1024 corners, 511 of them reflex
  const MeshLoadResult r = loadMesh(write("comb.obj", comb.obj));
  for (const auto& w : r.warnings) ADD_FAILURE() << w.message;
  const Mesh& m = r.mesh;
  ASSERT_EQ(m.numFaces(), 1022);
  double area = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    ASSERT_NEAR(m.faceNormal(f).z(), 1.0, 1e-12) << "face " << f << " folds over";
    area += m.faceArea(f);
  }
  EXPECT_NEAR(area, comb.area, 1e-9 * comb.area);
  ASSERT_EQ(m.boundaryLoops().size(), 1u);
  EXPECT_EQ(m.boundaryLoops()[0].size(), 1024u);
}

TEST_F(MeshIo, EarClippingHasAFileWideBudgetThenFans) {
  // 40 combs of 1024 corners, one per plane: the budget (1M corner tests + 16 per index)
  // ear-clips the first ones; later ones are fanned from their first corner, so they fold.
  std::string obj;
  for (int p = 0; p < 40; ++p) obj += combObj(511, p, 1 + 1024 * p).obj;
  const MeshLoadResult r = loadMesh(write("combs.obj", obj));
  const Mesh& m = r.mesh;
  std::vector<int> faces(40, 0), folded(40, 0);
  for (int f = 0; f < m.numFaces(); ++f) {
    const int plane = static_cast<int>(m.position(m.face(f)[0]).z());
    ++faces[plane];
    if (m.faceNormal(f).z() < 0) ++folded[plane];
  }
  for (int p : {0, 1}) {
    EXPECT_EQ(faces[p], 1022) << "comb " << p;
    EXPECT_EQ(folded[p], 0) << "comb " << p;
  }
  EXPECT_GT(folded[39], 0);
}

// A disc fanned from its centre: n triangles at one vertex.
std::string fanObj(int n, double z_rim = 0.0, int center = 1, int first_rim = 2) {
  std::string obj;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    obj += "v " + std::to_string(std::cos(t)) + " " + std::to_string(std::sin(t)) + " " +
           std::to_string(z_rim) + "\n";
  }
  for (int i = 0; i < n; ++i)
    obj += "f " + std::to_string(center) + " " + std::to_string(first_rim + i) + " " +
           std::to_string(first_rim + (i + 1) % n) + "\n";
  return obj;
}

TEST_F(MeshIo, AVertexOfHighValenceLoads) {
  const int n = 20000;
  // Every triangle of the fan, then its first three again (duplicates).
  std::string obj = "v 0 0 0\n" + fanObj(n);
  obj += "f 1 3 4\nf 3 4 1\nf 4 1 5\n";
  const MeshLoadResult r = loadMesh(write("fan.obj", obj));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].message, "dropped 3 duplicate faces (first: face 20001 repeats face 2)");
  const Mesh& m = r.mesh;
  EXPECT_EQ(m.numVertices(), n + 1);
  EXPECT_EQ(m.numFaces(), n);
  EXPECT_EQ(m.outgoing(0).size(), static_cast<std::size_t>(n));
  EXPECT_EQ(m.eulerCharacteristic(), 1);
  ASSERT_EQ(m.boundaryLoops().size(), 1u);
  EXPECT_EQ(m.boundaryLoops()[0].size(), static_cast<std::size_t>(n));
  expectConsistentAdjacency(m);
}

TEST_F(MeshIo, AHighValenceVertexOfTwoFansIsSplit) {
  // A flat disc and a cone over another rim, both fanned from vertex 1.
  const int n = 5000;
  const std::string obj = "v 0 0 0\n" + fanObj(n) + fanObj(n, 1.0, 1, 2 + n);
  const MeshLoadResult r = loadMesh(write("fans.obj", obj));
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_EQ(r.warnings[0].kind, MeshWarningKind::NonManifoldVertex);
  EXPECT_NE(r.warnings[0].message.find("first: vertex 1 with 2 fans"), std::string::npos)
      << r.warnings[0].message;
  EXPECT_EQ(r.warnings[1].kind, MeshWarningKind::MultipleComponents);
  EXPECT_EQ(r.mesh.numVertices(), 2 * n + 2);
  EXPECT_EQ(r.mesh.numComponents(), 2);
  expectConsistentAdjacency(r.mesh);
}

TEST_F(MeshIo, PlyElementsWithoutPropertiesHoldNoBytesHoweverManyTheyDeclare) {
  const std::string header =
      " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "element junk 999999999999999\nelement face 4\nproperty list uchar int vertex_indices\n"
      "element more_junk 999999999999999\nend_header\n";
  std::string ascii = "ply\nformat ascii" + header;
  for (const Vec3& p : kTetra)
    ascii +=
        std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + "\n";
  for (const auto& t : kTetraFaces)
    ascii += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
             "\n";
  expectTetra(loadMesh(write("a.ply", ascii)).mesh);
  std::string binary = "ply\nformat binary_little_endian" + header;
  for (const Vec3& p : kTetra)
    for (int k = 0; k < 3; ++k) put(binary, static_cast<float>(p[k]), false);
  for (const auto& t : kTetraFaces) {
    put(binary, std::uint8_t{3}, false);
    for (int k = 0; k < 3; ++k) put(binary, std::int32_t{t[k]}, false);
  }
  expectTetra(loadMesh(write("b.ply", binary)).mesh);
}

TEST_F(MeshIo, ObjCrlfAndPlusSigns) {
  const auto p = write("t.obj", "v +0 0 0\r\nv 1 0 0\r\nv 0 1e0 0\r\nf 1 2 3\r\n");
  const Mesh m = loadMesh(p).mesh;
  EXPECT_EQ(m.numFaces(), 1);
  EXPECT_EQ(m.position(2), Vec3(0, 1, 0));
}

TEST_F(MeshIo, PlyAsciiSkipsOtherPropertiesAndElements) {
  const auto p = write("t.ply", R"(ply
format ascii 1.0
comment extra vertex properties, a list property on vertices and an edge element
element vertex 4
property uchar flag
property double x
property float nx
property float y
property list uchar float weights
property float z
element edge 2
property int vertex1
property int vertex2
element face 4
property uchar kind
property list uchar uint vertex_indices
property float quality
end_header
7 0 9 0 2 0.5 0.5 0
7 1 9 0 0 0
7 0 9 1 3 1 2 3 0
7 0 9 0 1 0.25 1
0 1
2 3
1 3 0 2 1 0.5
1 3 0 1 3 0.5
1 3 0 3 2 0.5
1 3 1 2 3 0.5
)");
  expectTetra(loadMesh(p).mesh);
}

TEST_F(MeshIo, PlyFacesBeforeVerticesVertexIndexAndFloatColours) {
  const auto p = write("t.ply", R"(ply
format ascii 1.0
element face 1
property list uchar int vertex_index
element vertex 3
property float x
property float y
property float z
property float red
property float green
property float blue
end_header
3 0 1 2
0 0 0 1 0 0
1 0 0 0 0.5 0
0 1 0 0 0 1
)");
  const MeshLoadResult r = loadMesh(p);
  ASSERT_EQ(r.mesh.numFaces(), 1);
  ASSERT_EQ(r.colors.size(), 3u);
  EXPECT_EQ(r.colors[0], (Rgb8{255, 0, 0}));
  EXPECT_EQ(r.colors[1], (Rgb8{0, 128, 0}));
  EXPECT_EQ(r.colors[2], (Rgb8{0, 0, 255}));
  EXPECT_TRUE(r.vectors.empty());
}

// Binary PLY with the given coordinate type, count type and index type.
template <class Coord, class Count, class Index>
std::string binaryTetra(bool big, const char* coord, const char* count, const char* index) {
  std::string s =
      std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
      " 1.0\nelement vertex 4\nproperty " + coord + " x\nproperty short pad\nproperty " + coord +
      " y\nproperty " + coord +
      " z\nelement material 1\nproperty list int double m\n"
      "element face 4\nproperty list " +
      count + " " + index + " vertex_indices\nproperty list uchar float texcoord\nend_header\n";
  for (const Vec3& v : kTetra) {
    put<Coord>(s, static_cast<Coord>(v.x()), big);
    put<std::int16_t>(s, -3, big);
    put<Coord>(s, static_cast<Coord>(v.y()), big);
    put<Coord>(s, static_cast<Coord>(v.z()), big);
  }
  put<std::int32_t>(s, 2, big);
  put<double>(s, 1.5, big);
  put<double>(s, 2.5, big);
  for (const auto& f : kTetraFaces) {
    put<Count>(s, 3, big);
    for (int c = 0; c < 3; ++c) put<Index>(s, static_cast<Index>(f[c]), big);
    put<std::uint8_t>(s, 2, big);
    put<float>(s, 0.25f, big);
    put<float>(s, 0.75f, big);
  }
  return s;
}

TEST_F(MeshIo, PlyBinaryBothEndiansAnyTypes) {
  expectTetra(loadMesh(write("a.ply", binaryTetra<float, std::uint8_t, std::int32_t>(
                                          false, "float", "uchar", "int")))
                  .mesh);
  expectTetra(loadMesh(write("b.ply", binaryTetra<float, std::uint8_t, std::int32_t>(
                                          true, "float", "uchar", "int")))
                  .mesh);
  expectTetra(loadMesh(write("c.ply", binaryTetra<double, std::uint16_t, std::uint32_t>(
                                          true, "float64", "ushort", "uint")))
                  .mesh);
  expectTetra(loadMesh(write("d.ply", binaryTetra<std::int16_t, std::int32_t, std::uint16_t>(
                                          false, "short", "int", "ushort")))
                  .mesh);
  expectTetra(loadMesh(write("e.ply", binaryTetra<std::int8_t, std::uint8_t, std::uint8_t>(
                                          true, "char", "uint8", "uchar")))
                  .mesh);
}

TEST_F(MeshIo, OffWithCommentsColoursAndPolygons) {
  const auto p = write("t.off", R"(OFF
# a square pyramid with a quad base
5 5 8
0 0 0
1 0 0
1 1 0
0 1 0
0.5 0.5 1
4 0 3 2 1 255 0 0
3 0 1 4
3 1 2 4
3 2 3 4
3 3 0 4
)");
  const MeshLoadResult r = loadMesh(p);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.mesh.numFaces(), 6);
  EXPECT_EQ(r.mesh.eulerCharacteristic(), 2);
  EXPECT_GT(test::signedVolume(r.mesh), 0.0);
}

TEST_F(MeshIo, FormatIsSniffedWithoutExtension) {
  const auto p = write("noext", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(loadMesh(p).mesh.numFaces(), 1);
}

TEST_F(MeshIo, WeldingCanBeTurnedOff) {
  const fs::path p = test::testData() / "bad/meshes/seam_duplicates.obj";
  MeshLoadOptions no_weld;
  no_weld.weld = false;
  const MeshLoadResult r = loadMesh(p, no_weld);
  EXPECT_EQ(r.mesh.numVertices(), 6);
  EXPECT_EQ(r.mesh.numComponents(), 2);
  EXPECT_TRUE(r.has(MeshWarningKind::MultipleComponents));
  const MeshLoadResult w = loadMesh(p);
  EXPECT_EQ(w.mesh.numVertices(), 4);
  EXPECT_EQ(w.mesh.numComponents(), 1);
}

TEST_F(MeshIo, SavePlyRoundTripsExactly) {
  const Mesh m = makeTorus(1.0, 0.3, 12, 7);
  SavePlyOptions opts;
  for (int v = 0; v < m.numVertices(); ++v) {
    opts.vectors.push_back(m.vertexFrame(v).e1 * (0.1 + v) / 3.0);
    opts.colors.push_back({static_cast<std::uint8_t>(v % 256),
                           static_cast<std::uint8_t>(255 - v % 256),
                           static_cast<std::uint8_t>(v * 7 % 256)});
    // Texture coordinates (written after the colours; the reader skips them).
    opts.uv.push_back(Vec2(v / 128.0, 1 - v / 256.0));
  }
  for (bool binary : {true, false}) {
    opts.binary = binary;
    const fs::path p = dir_ / (binary ? "bin.ply" : "ascii.ply");
    savePly(p, m, opts);
    const MeshLoadResult r = loadMesh(p);
    EXPECT_TRUE(r.warnings.empty());
    EXPECT_EQ(r.mesh.positions(), m.positions()) << (binary ? "binary" : "ascii");
    EXPECT_EQ(r.mesh.faces(), m.faces());
    EXPECT_EQ(r.vectors, opts.vectors);
    EXPECT_EQ(r.colors, opts.colors);
  }
  // Without attributes nothing extra comes back; the temporary file is gone.
  savePly(dir_ / "plain.ply", m);
  const MeshLoadResult r = loadMesh(dir_ / "plain.ply");
  EXPECT_TRUE(r.vectors.empty());
  EXPECT_TRUE(r.colors.empty());
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) files += entry.is_regular_file();
  EXPECT_EQ(files, 3);
}

TEST_F(MeshIo, SavePlyRejectsWrongAttributeCounts) {
  const Mesh m = makeIcosphere(1.0, 0);
  SavePlyOptions opts;
  opts.vectors.assign(3, Vec3::Zero());
  EXPECT_THROW(savePly(dir_ / "x.ply", m, opts), InvalidInputError);
  opts.vectors.clear();
  opts.colors.assign(13, Rgb8{0, 0, 0});
  EXPECT_THROW(savePly(dir_ / "x.ply", m, opts), InvalidInputError);
  opts.colors.clear();
  opts.uv.assign(11, Vec2::Zero());
  EXPECT_THROW(savePly(dir_ / "x.ply", m, opts), InvalidInputError);
  EXPECT_FALSE(fs::exists(dir_ / "x.ply"));
  EXPECT_THROW(savePly(dir_ / "missing_folder" / "x.ply", m), IoError);
}

TEST_F(MeshIo, MissingOrUnreadableFilesAreIoErrors) {
  EXPECT_THROW(loadMesh(dir_ / "nope.obj"), IoError);
  EXPECT_THROW(loadMesh(dir_), IoError);
  try {
    loadMesh(dir_ / "nope.ply");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir_ / "nope.ply").string() + ": ", 0), 0u) << e.what();
  }
}

// ---- the bad-input corpus (tests/data/bad/meshes): exact categories

struct BadCase {
  std::string file;
  // "InvalidInputError", "IoError", or the warning kinds in order.
  std::string outcome;
  // Text the error or first warning message must contain.
  std::string mentions;
};

// tests/data/bad/meshes/expected.tsv
std::vector<BadCase> badCases() {
  std::ifstream in(test::testData() / "bad/meshes/expected.tsv");
  std::vector<BadCase> cases;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t t1 = line.find('\t'), t2 = line.find('\t', t1 + 1);
    if (t1 == std::string::npos || t2 == std::string::npos) {
      ADD_FAILURE() << "bad row in expected.tsv: " << line;
      continue;
    }
    cases.push_back({line.substr(0, t1), line.substr(t1 + 1, t2 - t1 - 1), line.substr(t2 + 1)});
  }
  return cases;
}

TEST(MeshBadCorpus, EveryFileHasItsExactCategory) {
  const fs::path dir = test::testData() / "bad/meshes";
  std::set<std::string> covered{"expected.tsv"};
  const std::vector<BadCase> cases = badCases();
  EXPECT_GE(cases.size(), 25u);
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.file);
    const fs::path p = dir / c.file;
    covered.insert(c.file);
    ASSERT_TRUE(fs::exists(p));
    if (c.outcome == "InvalidInputError" || c.outcome == "IoError") {
      std::string message, got = "no error";
      try {
        loadMesh(p);
      } catch (const InvalidInputError& e) {
        got = "InvalidInputError", message = e.what();
      } catch (const IoError& e) {
        got = "IoError", message = e.what();
      }
      EXPECT_EQ(got, c.outcome) << message;
      EXPECT_EQ(message.rfind(p.string() + ": ", 0), 0u) << message;
      // (after the path, which may itself contain the words)
      EXPECT_NE(message.find(c.mentions, p.string().size()), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      continue;
    }
    const MeshLoadResult r = loadMesh(p);
    if (c.outcome == "ok") {
      for (const auto& w : r.warnings) ADD_FAILURE() << w.message;
      EXPECT_EQ(std::to_string(r.mesh.numVertices()) + " vertices, " +
                    std::to_string(r.mesh.numFaces()) + " faces",
                c.mentions);
      expectConsistentAdjacency(r.mesh);
      continue;
    }
    std::string kinds;
    for (const auto& w : r.warnings)
      kinds += std::string(kinds.empty() ? "" : ",") + toString(w.kind);
    EXPECT_EQ(kinds, c.outcome) << (r.warnings.empty() ? "" : r.warnings[0].message);
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_NE(r.warnings[0].message.find(c.mentions), std::string::npos) << r.warnings[0].message;
    expectConsistentAdjacency(r.mesh);
  }
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_TRUE(covered.count(entry.path().filename().string()))
        << entry.path() << " has no row in expected.tsv";
}

TEST(MeshBadCorpus, RepairsGiveTheExpectedMeshes) {
  const fs::path dir = test::testData() / "bad/meshes";
  const Mesh tie = loadMesh(dir / "nonmanifold_vertex.obj").mesh;
  EXPECT_EQ(tie.numVertices(), 6);  // the shared vertex is split in two
  EXPECT_EQ(tie.numComponents(), 2);
  const Mesh sheets = loadMesh(dir / "touching_sheets.obj").mesh;
  EXPECT_EQ(sheets.numVertices(), 8);  // the coincident edge stays unwelded
  EXPECT_EQ(sheets.boundaryLoops().size(), 2u);
  const Mesh strip = loadMesh(dir / "inconsistent_orientation.obj").mesh;
  for (int f = 0; f < strip.numFaces(); ++f) EXPECT_EQ(strip.faceNormal(f), Vec3(0, 0, 1));
  const Mesh tetra = loadMesh(dir / "inside_out.off").mesh;
  EXPECT_GT(test::signedVolume(tetra), 0.0);
  const Mesh zero = loadMesh(dir / "zero_area_face.obj").mesh;
  EXPECT_EQ(zero.numFaces(), 2);
  EXPECT_EQ(zero.numVertices(), 4);
  MeshLoadOptions keep;
  keep.drop_unreferenced = false;
  EXPECT_EQ(loadMesh(dir / "unreferenced_vertex.obj", keep).mesh.numVertices(), 4);
}

// Truncating a good binary PLY at every byte gives an error, never a crash.
TEST_F(MeshIo, EveryTruncationOfABinaryPlyIsAnError) {
  savePly(dir_ / "full.ply", Mesh(kTetra, kTetraFaces));
  std::ifstream in(dir_ / "full.ply", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const fs::path p = write("cut.ply", bytes.substr(0, n));
    EXPECT_THROW(loadMesh(p), InvalidInputError) << n << " bytes";
  }
  expectTetra(loadMesh(write("cut.ply", bytes)).mesh);
}

// Random corruptions of valid files in every format either load or fail with
// InvalidInputError/IoError: never a crash or another exception (run under
// AddressSanitizer too).
TEST_F(MeshIo, CorruptedFilesLoadOrFailCleanly) {
  const Mesh m = makeIcosphere(1.0, 0);
  SavePlyOptions ascii;
  ascii.binary = false;
  savePly(dir_ / "src_bin.ply", m);
  savePly(dir_ / "src_ascii.ply", m, ascii);
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  std::string obj, off = "OFF\n12 20 0\n";
  for (const Vec3& p : m.positions()) {
    obj += "v " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
           std::to_string(p.z()) + "\n";
    off += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + "\n";
  }
  for (const auto& f : m.faces()) {
    obj += "f " + std::to_string(f[0] + 1) + "/1 " + std::to_string(f[1] + 1) + "//2 " +
           std::to_string(-12 + f[2]) + "\n";
    off += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) +
           "\n";
  }
  const std::vector<std::pair<std::string, std::string>> sources = {
      {"bin.ply", slurp(dir_ / "src_bin.ply")},
      {"ascii.ply", slurp(dir_ / "src_ascii.ply")},
      {"t.obj", obj},
      {"t.off", off}};
  for (const auto& [name, good] : sources)
    ASSERT_EQ(loadMesh(write(name, good)).mesh.numFaces(), 20) << name;
  std::mt19937 rng(20061);
  const std::string alphabet = "0123456789 -+.e\n/#nanif\xff";
  int loaded = 0, rejected = 0;
  for (const auto& [name, good] : sources) {
    for (int trial = 0; trial < 100; ++trial) {
      std::string bytes = good;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits && !bytes.empty(); ++e) {
        const std::size_t at = rng() % bytes.size();
        switch (rng() % 4) {
          case 0:
            bytes[at] = static_cast<char>(rng() % 256);
            break;
          case 1:
            bytes[at] = alphabet[rng() % alphabet.size()];
            break;
          case 2:
            bytes.erase(at, 1 + rng() % 16);
            break;
          default:
            bytes.insert(at, bytes.substr(rng() % bytes.size(), 1 + rng() % 16));
            break;
        }
      }
      const fs::path p = write(name, bytes);
      try {
        const MeshLoadResult r = loadMesh(p);
        expectConsistentAdjacency(r.mesh);
        ++loaded;
      } catch (const InvalidInputError&) {
        ++rejected;
      } catch (const IoError&) {
        ++rejected;
      }
    }
  }
  EXPECT_GT(loaded, 0);
  EXPECT_GT(rejected, 0);
}

// ---- real meshes: bundled samples (always) and the shared set (when present)

struct RealMesh {
  const char* file;
  int chi;
  int loops;
};

void expectRealMesh(const fs::path& p, const RealMesh& e) {
  SCOPED_TRACE(p.string());
  const MeshLoadResult r = loadMesh(p);
  for (const auto& w : r.warnings) ADD_FAILURE() << w.message;
  const Mesh& m = r.mesh;
  EXPECT_EQ(m.eulerCharacteristic(), e.chi);
  EXPECT_EQ(static_cast<int>(m.boundaryLoops().size()), e.loops);
  EXPECT_EQ(m.numComponents(), 1);
  expectConsistentAdjacency(m);
  EXPECT_NEAR(gaussBonnetDefect(m), 0.0, 1e-7 * m.numVertices());
  if (e.loops == 0) {
    EXPECT_GT(test::signedVolume(m), 0.0);
  }
}

TEST(MeshRealData, BundledSamples) {
  const fs::path dir = test::sourceDir() / "meshes";
  for (const RealMesh& e : {RealMesh{"cow.obj", 2, 0}, RealMesh{"bunny_small.obj", 2, 0},
                            RealMesh{"torus.obj", 0, 0}, RealMesh{"eight_genus2.obj", -2, 0}})
    expectRealMesh(dir / e.file, e);
}

TEST(MeshRealData, SharedMeshes) {
  VFD_REQUIRE_SHARED_DATA();
  const fs::path dir = test::sharedData() / "meshes";
  for (const RealMesh& e :
       {RealMesh{"bunny_closed.obj", 2, 0}, RealMesh{"torus.obj", 0, 0},
        RealMesh{"trefoil_knot.obj", 0, 0}, RealMesh{"eight_genus2.obj", -2, 0},
        RealMesh{"mask_7holes.obj", -5, 7}, RealMesh{"mannequin_head.obj", 1, 1},
        RealMesh{"fandisk.obj", 2, 0}, RealMesh{"cow.obj", 2, 0}})
    expectRealMesh(dir / e.file, e);
  const Mesh mask = loadMesh(dir / "mask_7holes.obj").mesh;
  std::size_t boundary = 0;
  for (const auto& loop : mask.boundaryLoops()) boundary += loop.size();
  EXPECT_EQ(boundary, 304u);  // MANIFEST.md: 7 loops, 304 boundary edges
  const Mesh head = loadMesh(dir / "mannequin_head.obj").mesh;
  EXPECT_EQ(head.boundaryLoops()[0].size(), 64u);
}

}  // namespace
}  // namespace vfd
