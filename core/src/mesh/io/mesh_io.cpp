// loadMesh: read the file, parse it with the reader of its format, repair and
// check the polygon soup (repair.hpp), build the Mesh. savePly.
#include "vfd/core/mesh/io/mesh_io.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cstring>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "mesh/io/raw_mesh.hpp"
#include "mesh/io/repair.hpp"
#include "vfd/core/utilities/atomic_file.hpp"

namespace vfd {

namespace fs = std::filesystem;

const char* toString(MeshWarningKind kind) {
  switch (kind) {
    case MeshWarningKind::WeldedVertices:
      return "welded-vertices";
    case MeshWarningKind::RepeatedVertexFace:
      return "repeated-vertex-face";
    case MeshWarningKind::ZeroAreaFace:
      return "zero-area-face";
    case MeshWarningKind::DuplicateFace:
      return "duplicate-face";
    case MeshWarningKind::Reoriented:
      return "reoriented";
    case MeshWarningKind::InsideOut:
      return "inside-out";
    case MeshWarningKind::NonManifoldVertex:
      return "non-manifold-vertex";
    case MeshWarningKind::UnreferencedVertices:
      return "unreferenced-vertices";
    case MeshWarningKind::MultipleComponents:
      return "multiple-components";
  }
  return "unknown";
}

bool MeshLoadResult::has(MeshWarningKind kind) const {
  return std::any_of(warnings.begin(), warnings.end(),
                     [kind](const MeshWarning& w) { return w.kind == kind; });
}

namespace {

using detail::RawMesh;
using Tri = Eigen::Vector3i;

std::string readFile(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw IoError(path.string() + ": no such file");
  if (fs::is_directory(path, ec)) throw IoError(path.string() + ": is a folder, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string() + ": cannot open for reading");
  std::string data;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size > 0) {
    data.resize(static_cast<std::size_t>(size));
    in.seekg(0, std::ios::beg);
    in.read(data.data(), size);
  }
  if (!in) throw IoError(path.string() + ": read error");
  return data;
}

enum class FileFormat { Obj, Ply, Off };

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

FileFormat detectFormat(const fs::path& path, std::string_view data) {
  const std::string ext = lower(path.extension().string());
  if (ext == ".obj") return FileFormat::Obj;
  if (ext == ".ply") return FileFormat::Ply;
  if (ext == ".off") return FileFormat::Off;
  if (data.substr(0, 4) == "ply\n" || data.substr(0, 5) == "ply\r\n") return FileFormat::Ply;
  std::string_view probe = data.substr(0, 64);
  const std::string_view first = detail::nextToken(probe);
  if (first.size() >= 3 && first.substr(first.size() - 3) == "OFF") return FileFormat::Off;
  if (first == "v" || first == "#" || first == "o" || first == "g" || first == "mtllib")
    return FileFormat::Obj;
  throw IoError(path.string() + ": unknown mesh format (expected .obj, .ply or .off)");
}

}  // namespace

MeshLoadResult loadMesh(const fs::path& path, const MeshLoadOptions& options) {
  const std::string name = path.string();
  const std::string data = readFile(path);
  MeshLoadResult result;
  try {
    std::string_view probe = data;
    if (detail::nextToken(probe).empty()) throw InvalidInputError("empty file");
    RawMesh raw;
    switch (detectFormat(path, data)) {
      case FileFormat::Obj:
        raw = detail::readObj(data);
        break;
      case FileFormat::Ply:
        raw = detail::readPly(data);
        break;
      case FileFormat::Off:
        raw = detail::readOff(data);
        break;
    }
    if (raw.positions.empty() && raw.numPolygons() == 0)
      throw InvalidInputError("no vertices and no faces");
    if (raw.numPolygons() == 0)
      throw InvalidInputError("no faces (" + std::to_string(raw.positions.size()) + " vertices)");
    if (raw.positions.size() > static_cast<std::size_t>(std::numeric_limits<int>::max() / 4))
      throw InvalidInputError("too many vertices (" + std::to_string(raw.positions.size()) + ")");
    detail::RepairedMesh repaired = detail::repairMesh(raw, options);
    result.warnings = std::move(repaired.warnings);
    if (!raw.vectors.empty())
      for (int v : repaired.source) result.vectors.push_back(raw.vectors[v]);
    if (!raw.colors.empty())
      for (int v : repaired.source) result.colors.push_back(raw.colors[v]);
    result.mesh = Mesh(std::move(repaired.positions), std::move(repaired.triangles), options.build);
  } catch (const InvalidInputError& e) {
    throw InvalidInputError(name + ": " + e.what());
  } catch (const IoError& e) {
    const std::string what = e.what();
    if (what.rfind(name, 0) == 0) throw;
    throw IoError(name + ": " + what);
  }
  return result;
}

// ---- PLY writer

namespace {

template <class T>
void putLE(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(T));
  out.append(b, sizeof(T));
}

void appendDouble(std::string& out, double v) {
  char buf[32];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  out.append(buf, ptr);
}

}  // namespace

void savePly(const fs::path& path, const Mesh& mesh, const SavePlyOptions& options) {
  const std::size_t n = static_cast<std::size_t>(mesh.numVertices());
  if (!options.vectors.empty() && options.vectors.size() != n)
    throw InvalidInputError(path.string() + ": " + std::to_string(options.vectors.size()) +
                            " vectors for " + std::to_string(n) + " vertices");
  if (!options.colors.empty() && options.colors.size() != n)
    throw InvalidInputError(path.string() + ": " + std::to_string(options.colors.size()) +
                            " colours for " + std::to_string(n) + " vertices");
  if (!options.uv.empty() && options.uv.size() != n)
    throw InvalidInputError(path.string() + ": " + std::to_string(options.uv.size()) +
                            " texture coordinates for " + std::to_string(n) + " vertices");
  const bool vec = !options.vectors.empty(), col = !options.colors.empty(),
             tex = !options.uv.empty();
  std::string out;
  out += "ply\nformat ";
  out += options.binary ? "binary_little_endian" : "ascii";
  out += " 1.0\ncomment vfdesign\nelement vertex " + std::to_string(n) +
         "\nproperty double x\nproperty double y\nproperty double z\n";
  if (vec) out += "property double vx\nproperty double vy\nproperty double vz\n";
  if (col) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (tex) out += "property float u\nproperty float v\n";
  out += "element face " + std::to_string(mesh.numFaces()) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
  out.reserve(out.size() + n * (24 + (vec ? 24 : 0) + (col ? 3 : 0) + (tex ? 8 : 0)) +
              static_cast<std::size_t>(mesh.numFaces()) * 13);
  for (std::size_t v = 0; v < n; ++v) {
    const Vec3& p = mesh.position(static_cast<int>(v));
    if (options.binary) {
      for (int k = 0; k < 3; ++k) putLE(out, p[k]);
      if (vec)
        for (int k = 0; k < 3; ++k) putLE(out, options.vectors[v][k]);
      if (col) out.append(reinterpret_cast<const char*>(options.colors[v].data()), 3);
      if (tex)
        for (int k = 0; k < 2; ++k) putLE(out, static_cast<float>(options.uv[v][k]));
    } else {
      for (int k = 0; k < 3; ++k) {
        if (k) out += ' ';
        appendDouble(out, p[k]);
      }
      if (vec)
        for (int k = 0; k < 3; ++k) {
          out += ' ';
          appendDouble(out, options.vectors[v][k]);
        }
      if (col)
        for (int k = 0; k < 3; ++k) out += ' ' + std::to_string(options.colors[v][k]);
      if (tex)
        for (int k = 0; k < 2; ++k) {
          out += ' ';
          appendDouble(out, static_cast<float>(options.uv[v][k]));
        }
      out += '\n';
    }
  }
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const Tri& t = mesh.face(f);
    if (options.binary) {
      out += static_cast<char>(3);
      for (int c = 0; c < 3; ++c) putLE<std::int32_t>(out, t[c]);
    } else {
      out += "3 " + std::to_string(t[0]) + ' ' + std::to_string(t[1]) + ' ' + std::to_string(t[2]) +
             '\n';
    }
  }
  writeAtomically(path, [&](const fs::path& tmp) {
    std::ofstream file(tmp, std::ios::binary);
    file.write(out.data(), static_cast<std::streamsize>(out.size()));
    file.close();
    if (!file) throw IoError(path.string() + ": cannot write");
  });
}

}  // namespace vfd
