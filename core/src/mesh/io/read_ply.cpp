// PLY reader: ascii, binary_little_endian and binary_big_endian. Reads vertex
// x y z (and vx vy vz, red green blue when present) and the face index list;
// every other element and property is skipped by its declared layout.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <string>

#include "mesh/io/raw_mesh.hpp"

namespace vfd::detail {

namespace {

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool scalarFromName(std::string_view name, Scalar& t) {
  struct Entry {
    const char* a;
    const char* b;
    Scalar t;
  };
  static constexpr Entry kTypes[] = {
      {"char", "int8", Scalar::Int8},        {"uchar", "uint8", Scalar::UInt8},
      {"short", "int16", Scalar::Int16},     {"ushort", "uint16", Scalar::UInt16},
      {"int", "int32", Scalar::Int32},       {"uint", "uint32", Scalar::UInt32},
      {"float", "float32", Scalar::Float32}, {"double", "float64", Scalar::Float64}};
  for (const auto& e : kTypes)
    if (name == e.a || name == e.b) {
      t = e.t;
      return true;
    }
  return false;
}

std::size_t scalarSize(Scalar t) {
  switch (t) {
    case Scalar::Int8:
    case Scalar::UInt8:
      return 1;
    case Scalar::Int16:
    case Scalar::UInt16:
      return 2;
    case Scalar::Int32:
    case Scalar::UInt32:
    case Scalar::Float32:
      return 4;
    case Scalar::Float64:
      return 8;
  }
  return 1;
}

bool isInteger(Scalar t) {
  return t != Scalar::Float32 && t != Scalar::Float64;
}

struct Property {
  std::string name;
  bool is_list = false;
  Scalar count_type = Scalar::UInt8;
  Scalar type = Scalar::Float32;
};

struct Element {
  std::string name;
  std::int64_t count = 0;
  std::vector<Property> props;
  int find(std::string_view prop) const {
    for (std::size_t i = 0; i < props.size(); ++i)
      if (props[i].name == prop) return static_cast<int>(i);
    return -1;
  }
};

enum class Format { Ascii, BinaryLittle, BinaryBig };

std::string plural(const std::string& element) {
  if (element == "vertex") return "vertices";
  if (element == "face") return "faces";
  return "\"" + element + "\" elements";
}

template <class T>
T loadAs(const char* p, bool swap) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  if (swap) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    std::reverse(b, b + sizeof(T));
    std::memcpy(&v, b, sizeof(T));
  }
  return v;
}

double decode(const char* p, Scalar t, bool swap) {
  switch (t) {
    case Scalar::Int8:
      return loadAs<std::int8_t>(p, false);
    case Scalar::UInt8:
      return loadAs<std::uint8_t>(p, false);
    case Scalar::Int16:
      return loadAs<std::int16_t>(p, swap);
    case Scalar::UInt16:
      return loadAs<std::uint16_t>(p, swap);
    case Scalar::Int32:
      return loadAs<std::int32_t>(p, swap);
    case Scalar::UInt32:
      return loadAs<std::uint32_t>(p, swap);
    case Scalar::Float32:
      return loadAs<float>(p, swap);
    case Scalar::Float64:
      return loadAs<double>(p, swap);
  }
  return 0;
}

// Roles of the vertex properties we keep.
struct VertexLayout {
  int xyz[3] = {-1, -1, -1};
  int vec[3] = {-1, -1, -1};
  int rgb[3] = {-1, -1, -1};
  bool hasVectors() const { return vec[0] >= 0 && vec[1] >= 0 && vec[2] >= 0; }
  bool hasColors() const { return rgb[0] >= 0 && rgb[1] >= 0 && rgb[2] >= 0; }
};

std::uint8_t toColorByte(double v, Scalar t) {
  if (!isInteger(t)) v *= 255.0;  // float colours are in [0, 1]
  if (!(v > 0)) return 0;
  return static_cast<std::uint8_t>(std::lround(std::min(v, 255.0)));
}

// Receives the values of one element row by row, for both encodings.
class RowSink {
 public:
  RowSink(RawMesh& raw, const Element& el, const VertexLayout& vl, int face_list)
      : raw_(raw),
        el_(el),
        vl_(vl),
        face_list_(face_list),
        is_vertex_(el.name == "vertex"),
        is_face_(el.name == "face") {}
  void scalar(int prop, double v) {
    if (!is_vertex_) return;
    for (int k = 0; k < 3; ++k) {
      if (prop == vl_.xyz[k]) p_[k] = v;
      if (prop == vl_.vec[k]) vec_[k] = v;
      if (prop == vl_.rgb[k]) rgb_[k] = toColorByte(v, el_.props[prop].type);
    }
  }
  bool wantsList(int prop) const { return is_face_ && prop == face_list_; }
  void listEntry(double v) { raw_.indices.push_back(static_cast<std::int64_t>(v)); }
  void endRow() {
    if (is_vertex_) {
      raw_.positions.push_back(p_);
      if (vl_.hasVectors()) raw_.vectors.push_back(vec_);
      if (vl_.hasColors()) raw_.colors.push_back(rgb_);
    } else if (is_face_) {
      raw_.endPolygon();
    }
  }

 private:
  RawMesh& raw_;
  const Element& el_;
  const VertexLayout& vl_;
  int face_list_;
  bool is_vertex_, is_face_;
  Vec3 p_{0, 0, 0}, vec_{0, 0, 0};
  Rgb8 rgb_{0, 0, 0};
};

}  // namespace

RawMesh readPly(std::string_view data) {
  LineScanner lines(data);
  std::string_view line;
  if (!lines.next(line) || line != "ply")
    throw InvalidInputError("not a PLY file (no \"ply\" magic line)");
  Format format = Format::Ascii;
  bool have_format = false, ended = false;
  std::vector<Element> elements;
  while (lines.next(line)) {
    std::string_view rest = line;
    const std::string_view key = nextToken(rest);
    const std::string at = "header line " + std::to_string(lines.lineNumber()) + ": ";
    if (key.empty() || key == "comment" || key == "obj_info") continue;
    if (key == "end_header") {
      ended = true;
      break;
    }
    if (key == "format") {
      const std::string_view f = nextToken(rest);
      if (f == "ascii")
        format = Format::Ascii;
      else if (f == "binary_little_endian")
        format = Format::BinaryLittle;
      else if (f == "binary_big_endian")
        format = Format::BinaryBig;
      else
        throw InvalidInputError(at + "unknown PLY format " + quoted(f));
      have_format = true;
    } else if (key == "element") {
      Element el;
      el.name = std::string(nextToken(rest));
      const std::string_view c = nextToken(rest);
      if (el.name.empty() || !parseInt(c, el.count) || el.count < 0)
        throw InvalidInputError(at + "bad element line " + quoted(line));
      elements.push_back(std::move(el));
    } else if (key == "property") {
      if (elements.empty()) throw InvalidInputError(at + "property before any element");
      Property p;
      std::string_view t = nextToken(rest);
      if (t == "list") {
        p.is_list = true;
        const std::string_view ct = nextToken(rest);
        if (!scalarFromName(ct, p.count_type) || !isInteger(p.count_type))
          throw InvalidInputError(at + "bad list count type " + quoted(ct));
        t = nextToken(rest);
      }
      if (!scalarFromName(t, p.type))
        throw InvalidInputError(at + "unknown property type " + quoted(t));
      p.name = std::string(nextToken(rest));
      if (p.name.empty()) throw InvalidInputError(at + "property without a name");
      elements.back().props.push_back(std::move(p));
    } else {
      throw InvalidInputError(at + "unexpected " + quoted(key) +
                              " in PLY header (missing end_header?)");
    }
  }
  if (!ended) throw InvalidInputError("PLY header has no end_header line");
  if (!have_format) throw InvalidInputError("PLY header has no format line");

  const Element* vertex_el = nullptr;
  for (const auto& el : elements)
    if (el.name == "vertex") vertex_el = &el;
  if (!vertex_el) throw InvalidInputError("PLY file has no vertex element");
  VertexLayout vl;
  static constexpr const char* kXyz[3] = {"x", "y", "z"};
  static constexpr const char* kVec[3] = {"vx", "vy", "vz"};
  static constexpr const char* kRgb[3] = {"red", "green", "blue"};
  for (int k = 0; k < 3; ++k) {
    vl.xyz[k] = vertex_el->find(kXyz[k]);
    if (vl.xyz[k] < 0)
      throw InvalidInputError(std::string("PLY vertex element has no property ") + kXyz[k]);
    vl.vec[k] = vertex_el->find(kVec[k]);
    vl.rgb[k] = vertex_el->find(kRgb[k]);
    for (int idx : {vl.xyz[k], vl.vec[k], vl.rgb[k]})
      if (idx >= 0 && vertex_el->props[idx].is_list)
        throw InvalidInputError("PLY vertex property " + vertex_el->props[idx].name + " is a list");
  }
  int face_list = -1;
  for (const auto& el : elements) {
    if (el.name != "face") continue;
    face_list = el.find("vertex_indices");
    if (face_list < 0) face_list = el.find("vertex_index");
    if (face_list < 0 || !el.props[face_list].is_list)
      throw InvalidInputError("PLY face element has no vertex_indices list");
    if (!isInteger(el.props[face_list].type))
      throw InvalidInputError("PLY face vertex_indices list has a floating-point type");
  }

  RawMesh raw;
  const auto cap = static_cast<std::int64_t>(data.size());
  raw.positions.reserve(static_cast<std::size_t>(std::min(vertex_el->count, cap)));
  const std::size_t body = lines.position();

  if (format == Format::Ascii) {
    std::string_view rest = data.substr(body);
    for (const auto& el : elements) {
      if (el.props.empty()) continue;  // its rows hold nothing, however many it declares
      RowSink sink(raw, el, vl, face_list);
      for (std::int64_t row = 0; row < el.count; ++row) {
        auto truncated = [&] {
          return InvalidInputError("truncated ASCII PLY: " + std::to_string(row) + " of " +
                                   std::to_string(el.count) + " " + plural(el.name) + " read");
        };
        for (int pi = 0; pi < static_cast<int>(el.props.size()); ++pi) {
          const Property& p = el.props[pi];
          auto value = [&](Scalar t) {
            const std::string_view tok = nextToken(rest);
            if (tok.empty()) throw truncated();
            double v = 0;
            std::int64_t iv = 0;
            if (isInteger(t) ? !parseInt(tok, iv) : !parseDouble(tok, v))
              throw InvalidInputError("ASCII PLY " + el.name + " " + std::to_string(row) +
                                      ", property " + p.name + ": bad value " + quoted(tok));
            return isInteger(t) ? static_cast<double>(iv) : v;
          };
          if (!p.is_list) {
            sink.scalar(pi, value(p.type));
            continue;
          }
          const double n = value(p.count_type);
          if (n < 0)
            throw InvalidInputError("ASCII PLY " + el.name + " " + std::to_string(row) +
                                    ": negative list length");
          const bool keep = sink.wantsList(pi);
          for (std::int64_t j = 0; j < static_cast<std::int64_t>(n); ++j) {
            const double v = value(p.type);
            if (keep) sink.listEntry(v);
          }
        }
        sink.endRow();
      }
    }
    return raw;
  }

  const bool swap = (format == Format::BinaryBig) != (std::endian::native == std::endian::big);
  std::size_t pos = body;
  for (const auto& el : elements) {
    if (el.props.empty()) continue;  // its rows take no bytes, however many it declares
    RowSink sink(raw, el, vl, face_list);
    for (std::int64_t row = 0; row < el.count; ++row) {
      auto need = [&](std::size_t bytes) {
        if (data.size() - pos < bytes)
          throw InvalidInputError("truncated binary PLY: " + std::to_string(row) + " of " +
                                  std::to_string(el.count) + " " + plural(el.name) + " read");
      };
      for (int pi = 0; pi < static_cast<int>(el.props.size()); ++pi) {
        const Property& p = el.props[pi];
        if (!p.is_list) {
          need(scalarSize(p.type));
          sink.scalar(pi, decode(data.data() + pos, p.type, swap));
          pos += scalarSize(p.type);
          continue;
        }
        need(scalarSize(p.count_type));
        const double n = decode(data.data() + pos, p.count_type, swap);
        pos += scalarSize(p.count_type);
        if (n < 0)
          throw InvalidInputError("binary PLY " + el.name + " " + std::to_string(row) +
                                  ": negative list length");
        const std::size_t size = scalarSize(p.type);
        const auto count = static_cast<std::size_t>(n);
        need(count * size);
        if (sink.wantsList(pi))
          for (std::size_t j = 0; j < count; ++j)
            sink.listEntry(decode(data.data() + pos + j * size, p.type, swap));
        pos += count * size;
      }
      sink.endRow();
    }
  }
  return raw;
}

}  // namespace vfd::detail
