#include "vfd/core/document/design_io.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "document/json_check.hpp"
#include "vfd/core/utilities/atomic_file.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

using namespace json_check;

/// A point or vector: [x, y] or [x, y, z]. Plane and image domains take 2D
/// document coordinates (a third component must be 0); mesh domains 3D.
Vec3 point(const json& v, const std::string& path, Domain::Kind domain) {
  requireArray(v, path);
  if (v.size() < 2 || v.size() > 3)
    fail(path, "expected 2 or 3 numbers, got " + std::to_string(v.size()));
  Vec3 p = Vec3::Zero();
  for (size_t i = 0; i < v.size(); ++i) p[static_cast<int>(i)] = number(v[i], item(path, i));
  if (domain == Domain::Kind::Mesh && v.size() != 3)
    fail(path, "a mesh domain needs 3D points [x, y, z], got 2 numbers");
  if (domain != Domain::Kind::Mesh && v.size() == 3 && p.z() != 0.0)
    fail(item(path, 2), "points on a plane or image domain have z = 0, got " + fmt(p.z()));
  return p;
}

// ---------------------------------------------------------------- parts

Domain parseDomain(const json& v, const std::string& path) {
  requireObject(v, path);
  Domain d;
  const std::string kind =
      string(required(v, path, "kind", "plane, image or mesh"), child(path, "kind"));
  if (kind == "plane") {
    d.kind = Domain::Kind::Plane;
    checkKeys(v, path, {"kind", "size", "resolution"}, "a plane domain");
    const std::string sp = child(path, "size");
    const json& size = required(v, path, "size", "[width, height] in pixels");
    requireArray(size, sp);
    if (size.size() != 2)
      fail(sp, "expected 2 numbers [width, height], got " + std::to_string(size.size()));
    d.size = {positive(size[0], item(sp, 0)), positive(size[1], item(sp, 1))};
  } else if (kind == "image" || kind == "mesh") {
    const bool image = kind == "image";
    d.kind = image ? Domain::Kind::Image : Domain::Kind::Mesh;
    if (image)
      checkKeys(v, path, {"kind", "path", "resolution"}, "an image domain");
    else
      checkKeys(v, path, {"kind", "path", "subdivide"}, "a mesh domain");
    const std::string pp = child(path, "path");
    d.path = string(required(v, path, "path", image ? "the photo's file" : "the mesh's file"), pp);
    if (d.path.empty()) fail(pp, "must not be empty");
  } else {
    fail(child(path, "kind"),
         "unknown kind " + snippet(v["kind"]) + " (expected plane, image or mesh)");
  }
  if (const json* r = member(v, "resolution"))
    d.resolution = integer(*r, child(path, "resolution"), 1, kMaxDomainResolution);
  if (const json* s = member(v, "subdivide"))
    d.subdivide = integer(*s, child(path, "subdivide"), 0, kMaxSubdivide);
  return d;
}

struct TypeName {
  const char* name;
  ElementType type;
};
constexpr TypeName kElementTypes[] = {
    {"source", ElementType::Source},        {"sink", ElementType::Sink},
    {"saddle", ElementType::Saddle},        {"cw_center", ElementType::CwCenter},
    {"ccw_center", ElementType::CcwCenter}, {"regular", ElementType::Regular}};

Element parseElement(const json& v, const std::string& path, Domain::Kind domain) {
  requireObject(v, path);
  checkKeys(v, path, {"type", "at", "strength", "rotation", "scale", "decay", "vector"},
            "an element");
  Element e;
  const std::string tp = child(path, "type");
  const json& type =
      required(v, path, "type", "source, sink, saddle, cw_center, ccw_center or regular");
  const std::string name = string(type, tp);
  bool known = false;
  for (const auto& t : kElementTypes)
    if (name == t.name) e.type = t.type, known = true;
  if (!known)
    fail(tp, "unknown type " + snippet(type) +
                 " (expected source, sink, saddle, cw_center, ccw_center or regular)");
  e.at = point(required(v, path, "at", "the element's position"), child(path, "at"), domain);
  if (const json* s = member(v, "strength")) e.strength = positive(*s, child(path, "strength"));
  if (const json* r = member(v, "rotation")) e.rotation = number(*r, child(path, "rotation"));
  if (const json* s = member(v, "scale")) {
    const std::string sp = child(path, "scale");
    requireArray(*s, sp);
    if (s->size() != 2) fail(sp, "expected 2 numbers, got " + std::to_string(s->size()));
    e.scale = {positive((*s)[0], item(sp, 0)), positive((*s)[1], item(sp, 1))};
  }
  if (const json* d = member(v, "decay")) e.decay = positive(*d, child(path, "decay"));
  if (e.type == ElementType::Regular)
    e.vector = point(required(v, path, "vector", "a regular element needs its vector"),
                     child(path, "vector"), domain);
  else if (const json* vec = member(v, "vector"))
    e.vector = point(*vec, child(path, "vector"), domain);
  return e;
}

RegionSpec parseRegion(const json& v, const std::string& path, Domain::Kind domain) {
  requireObject(v, path);
  checkKeys(v, path, {"polygon", "disk", "faces"}, "a region");
  if (v.size() != 1)
    fail(path,
         "a region has exactly one of polygon, disk or faces, got " + std::to_string(v.size()));
  RegionSpec r;
  if (const json* poly = member(v, "polygon")) {
    const std::string pp = child(path, "polygon");
    requireArray(*poly, pp);
    if (poly->size() < 3)
      fail(pp, "a polygon needs at least 3 points, got " + std::to_string(poly->size()));
    r.kind = RegionSpec::Kind::Polygon;
    for (size_t i = 0; i < poly->size(); ++i)
      r.polygon.push_back(point((*poly)[i], item(pp, i), domain));
  } else if (const json* disk = member(v, "disk")) {
    const std::string dp = child(path, "disk");
    requireObject(*disk, dp);
    checkKeys(*disk, dp, {"center", "radius"}, "a disk");
    r.kind = RegionSpec::Kind::Disk;
    r.center =
        point(required(*disk, dp, "center", "the disk's centre"), child(dp, "center"), domain);
    r.radius = positive(required(*disk, dp, "radius", "the disk's radius"), child(dp, "radius"));
  } else {
    const json& faces = v["faces"];
    const std::string fp = child(path, "faces");
    requireArray(faces, fp);
    if (faces.empty()) fail(fp, "needs at least one face index");
    r.kind = RegionSpec::Kind::Faces;
    for (size_t i = 0; i < faces.size(); ++i)
      r.faces.push_back(integer(faces[i], item(fp, i), 0, std::numeric_limits<int>::max()));
  }
  return r;
}

Edit parseEdit(const json& v, const std::string& path, Domain::Kind domain) {
  requireObject(v, path);
  Edit e;
  const std::string op_path = child(path, "op");
  const json& op_value = required(v, path, "op", "rotate, reflect, smooth, cancel or move");
  const std::string op = string(op_value, op_path);
  auto region = [&](bool needed) {
    if (const json* r = member(v, "region")) {
      e.region = parseRegion(*r, child(path, "region"), domain);
    } else if (needed) {
      required(v, path, "region", op + " needs a region");
    }
  };
  if (op == "rotate") {
    e.op = Edit::Op::Rotate;
    checkKeys(v, path, {"op", "angle", "region"}, "a rotate edit");
    e.angle = number(required(v, path, "angle", "radians, counter-clockwise on screen"),
                     child(path, "angle"));
    region(false);
  } else if (op == "reflect") {
    e.op = Edit::Op::Reflect;
    checkKeys(v, path, {"op", "axis", "region"}, "a reflect edit");
    if (const json* a = member(v, "axis")) e.axis = number(*a, child(path, "axis"));
    region(false);
  } else if (op == "smooth") {
    e.op = Edit::Op::Smooth;
    checkKeys(v, path, {"op", "region"}, "a smooth edit");
    region(true);
  } else if (op == "cancel") {
    e.op = Edit::Op::Cancel;
    checkKeys(v, path, {"op", "singularities", "singularity"}, "a cancel edit");
    const json* pair = member(v, "singularities");
    const json* one = member(v, "singularity");
    if (pair && one)
      fail(child(path, "singularity"), "give either singularity or singularities, not both");
    if (pair) {
      const std::string sp = child(path, "singularities");
      requireArray(*pair, sp);
      if (pair->size() != 2)
        fail(sp, "expected 2 positions (the pair to cancel), got " + std::to_string(pair->size()));
      for (size_t i = 0; i < 2; ++i)
        e.singularities.push_back(point((*pair)[i], item(sp, i), domain));
    } else if (one) {
      e.singularities.push_back(point(*one, child(path, "singularity"), domain));
    } else {
      required(v, path, "singularities",
               "cancel names a pair [[x, y], [x, y]] or one singularity [x, y]");
    }
  } else if (op == "move") {
    e.op = Edit::Op::Move;
    checkKeys(v, path, {"op", "singularity", "to"}, "a move edit");
    e.singularities.push_back(
        point(required(v, path, "singularity", "the position of the singularity to move"),
              child(path, "singularity"), domain));
    e.to = point(required(v, path, "to", "the target position"), child(path, "to"), domain);
  } else {
    fail(op_path,
         "unknown op " + snippet(op_value) + " (expected rotate, reflect, smooth, cancel or move)");
  }
  return e;
}

/// SAX handler that builds the DOM like nlohmann's own parser while keeping
/// track of the JSON path, so that what only the parser sees (a number too
/// large for a double, a duplicate key) is reported with its path.
class PathTrackingSax {
 public:
  explicit PathTrackingSax(json& root) : dom_(root, true) {}

  // The method names are nlohmann's SAX interface (json::sax_parse calls them).
  // NOLINTBEGIN(readability-identifier-naming)

  bool null() { return done(dom_.null()); }
  bool boolean(bool b) { return done(dom_.boolean(b)); }
  bool number_integer(json::number_integer_t v) { return done(dom_.number_integer(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return done(dom_.number_unsigned(v)); }
  bool number_float(json::number_float_t v, const std::string& s) {
    return done(dom_.number_float(v, s));
  }
  bool string(std::string& s) { return done(dom_.string(s)); }
  bool binary(json::binary_t& b) { return done(dom_.binary(b)); }
  bool start_object(std::size_t n) {
    frames_.push_back({false, 0, {}, {}});
    return dom_.start_object(n);
  }
  bool key(std::string& k) {
    Frame& f = frames_.back();
    f.key = k;
    if (!f.keys.insert(k).second) fail(currentPath(), "duplicate key");
    return dom_.key(k);
  }
  bool end_object() {
    frames_.pop_back();
    return done(dom_.end_object());
  }
  bool start_array(std::size_t n) {
    frames_.push_back({true, 0, {}, {}});
    return dom_.start_array(n);
  }
  bool end_array() {
    frames_.pop_back();
    return done(dom_.end_array());
  }
  template <class Exception>
  bool parse_error(std::size_t pos, const std::string& token, const Exception& ex) {
    if (ex.id == 406)
      fail(currentPath(), "number is not finite (" + token + " is too large for a double)");
    return dom_.parse_error(pos, token, ex);
  }
  // NOLINTEND(readability-identifier-naming)

 private:
  struct Frame {
    bool array;
    size_t index;
    std::string key;
    std::set<std::string> keys;
  };
  /// A value is complete: the next one in an array has the next index.
  bool done(bool result) {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return result;
  }
  std::string currentPath() const {
    std::string p;
    for (const Frame& f : frames_) p = f.array ? item(p, f.index) : child(p, f.key);
    return p;
  }

  nlohmann::detail::json_sax_dom_parser<json> dom_;
  std::vector<Frame> frames_;
};

/// Removes nlohmann's "[json.exception...]" prefix and the multi-line
/// "last read" excerpt, leaving "line L, column C: <problem>".
std::string syntaxMessage(const std::string& what) {
  std::string s = what;
  const std::string at = "parse error at ";
  if (auto p = s.find(at); p != std::string::npos) s = s.substr(p + at.size());
  const std::string last = "; last read: '";
  if (auto p = s.find(last); p != std::string::npos) {
    const auto q = s.find("'; ", p + last.size());
    s = s.substr(0, p) + (q == std::string::npos ? "" : s.substr(q + 1));
  }
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  if (s.rfind("line ", 0) != 0) s = "invalid JSON: " + s;
  return s;
}

json pointJson(const Vec3& p, Domain::Kind domain, const std::string& path) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(p[i])) fail(path, "cannot write a non-finite coordinate");
  if (domain != Domain::Kind::Mesh && p.z() == 0.0) return json::array({p.x(), p.y()});
  return json::array({p.x(), p.y(), p.z()});
}

json numberJson(double d, const std::string& path) {
  if (!std::isfinite(d)) fail(path, "cannot write a non-finite number");
  return d;
}

json regionJson(const RegionSpec& r, Domain::Kind domain, const std::string& path) {
  switch (r.kind) {
    case RegionSpec::Kind::Polygon: {
      json poly = json::array();
      for (size_t i = 0; i < r.polygon.size(); ++i)
        poly.push_back(pointJson(r.polygon[i], domain, item(child(path, "polygon"), i)));
      return {{"polygon", poly}};
    }
    case RegionSpec::Kind::Disk:
      return {{"disk",
               {{"center", pointJson(r.center, domain, child(path, "disk.center"))},
                {"radius", numberJson(r.radius, child(path, "disk.radius"))}}}};
    case RegionSpec::Kind::Faces:
      return {{"faces", r.faces}};
    case RegionSpec::Kind::Whole:
      break;
  }
  return nullptr;
}

}  // namespace

// ---------------------------------------------------------------- public

Design designFromJson(const json& doc, const fs::path& base_dir) {
  requireObject(doc, "");
  checkKeys(doc, "",
            {"version", "domain", "method", "smoothest", "transport", "decay", "elements", "edits"},
            "the document");
  Design d;
  d.base_dir = base_dir;
  const json& version = required(doc, "", "version", "the document format version, 1");
  if (!version.is_number() || version.get<double>() != 1.0)
    fail("version", "unsupported version " + snippet(version) + " (this program reads version 1)");
  d.domain = parseDomain(required(doc, "", "domain", "plane, image or mesh"), "domain");
  if (const json* t = member(doc, "transport")) {
    const std::string name = string(*t, "transport");
    if (d.domain.kind != Domain::Kind::Mesh)
      fail("transport", std::string("only mesh domains carry fields by a transport (this domain "
                                    "is ") +
                            (d.domain.kind == Domain::Kind::Plane ? "a plane" : "an image") + ")");
    if (name == toString(Transport::ShortestPath))
      d.transport = Transport::ShortestPath;
    else if (name == toString(Transport::VectorHeat))
      d.transport = Transport::VectorHeat;
    else
      fail("transport",
           "unknown transport \"" + name + "\" (expected shortest_path or vector_heat)");
  }
  if (const json* t = member(doc, "method")) {
    const std::string name = string(*t, "method");
    if (name == toString(Method::Paper))
      d.method = Method::Paper;
    else if (name == toString(Method::Smoothest))
      d.method = Method::Smoothest;
    else
      fail("method", "unknown method \"" + name + "\" (expected paper or smoothest)");
  }
  if (const json* s = member(doc, "smoothest")) {
    if (d.method != Method::Smoothest)
      fail("smoothest", "options of the smoothest method, but the document's method is " +
                            std::string(toString(d.method)) + " (add \"method\": \"smoothest\")");
    requireObject(*s, "smoothest");
    checkKeys(*s, "smoothest", {"support_rings"}, "the smoothest options");
    if (const json* r = member(*s, "support_rings"))
      d.smoothest.support_rings = integer(*r, "smoothest.support_rings", 0, kMaxSupportRings);
  }
  if (const json* decay = member(doc, "decay")) d.decay = positive(*decay, "decay");
  if (const json* elements = member(doc, "elements")) {
    requireArray(*elements, "elements");
    for (size_t i = 0; i < elements->size(); ++i)
      d.elements.push_back(parseElement((*elements)[i], item("elements", i), d.domain.kind));
  }
  if (const json* edits = member(doc, "edits")) {
    requireArray(*edits, "edits");
    for (size_t i = 0; i < edits->size(); ++i)
      d.edits.push_back(parseEdit((*edits)[i], item("edits", i), d.domain.kind));
  }
  return d;
}

Design parseDesign(const std::string& text, const fs::path& base_dir) {
  json doc;
  try {
    PathTrackingSax sax(doc);
    json::sax_parse(text, &sax);
  } catch (const json::parse_error& e) {
    throw InvalidInputError(syntaxMessage(e.what()));
  }
  return designFromJson(doc, base_dir);
}

Design loadDesign(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw IoError(path.string() + ": is a folder, not a design document");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string() + ": cannot open (" + std::strerror(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw IoError(path.string() + ": cannot read");
  try {
    return parseDesign(text.str(), path.parent_path());
  } catch (const InvalidInputError& e) {
    throw InvalidInputError(path.string() + ": " + e.what());
  }
}

json designToJson(const Design& design) {
  const Domain::Kind kind = design.domain.kind;
  json doc;
  doc["version"] = 1;
  json domain;
  const Domain defaults;
  switch (kind) {
    case Domain::Kind::Plane:
      domain["kind"] = "plane";
      domain["size"] = {numberJson(design.domain.size.x(), "domain.size[0]"),
                        numberJson(design.domain.size.y(), "domain.size[1]")};
      domain["resolution"] = design.domain.resolution;
      break;
    case Domain::Kind::Image:
      domain["kind"] = "image";
      domain["path"] = design.domain.path;
      domain["resolution"] = design.domain.resolution;
      break;
    case Domain::Kind::Mesh:
      domain["kind"] = "mesh";
      domain["path"] = design.domain.path;
      domain["subdivide"] = design.domain.subdivide;
      break;
  }
  doc["domain"] = domain;
  if (design.method != Method::Paper) doc["method"] = toString(design.method);
  if (design.method == Method::Smoothest &&
      design.smoothest.support_rings != SmoothestSettings{}.support_rings)
    doc["smoothest"] = {{"support_rings", design.smoothest.support_rings}};
  if (design.transport) doc["transport"] = toString(*design.transport);
  if (design.decay) doc["decay"] = numberJson(*design.decay, "decay");
  json elements = json::array();
  for (size_t i = 0; i < design.elements.size(); ++i) {
    const Element& e = design.elements[i];
    const std::string path = item("elements", i);
    const Element def;
    json j;
    j["type"] = toString(e.type);
    j["at"] = pointJson(e.at, kind, child(path, "at"));
    if (e.type != ElementType::Regular || e.strength != def.strength)
      j["strength"] = numberJson(e.strength, child(path, "strength"));
    if (e.rotation != def.rotation) j["rotation"] = numberJson(e.rotation, child(path, "rotation"));
    if (e.scale != def.scale)
      j["scale"] = {numberJson(e.scale.x(), child(path, "scale[0]")),
                    numberJson(e.scale.y(), child(path, "scale[1]"))};
    if (e.decay) j["decay"] = numberJson(*e.decay, child(path, "decay"));
    if (e.type == ElementType::Regular || e.vector != def.vector)
      j["vector"] = pointJson(e.vector, kind, child(path, "vector"));
    elements.push_back(j);
  }
  doc["elements"] = elements;
  json edits = json::array();
  for (size_t i = 0; i < design.edits.size(); ++i) {
    const Edit& e = design.edits[i];
    const std::string path = item("edits", i);
    json j;
    j["op"] = toString(e.op);
    switch (e.op) {
      case Edit::Op::Rotate:
        j["angle"] = numberJson(e.angle, child(path, "angle"));
        break;
      case Edit::Op::Reflect:
        j["axis"] = numberJson(e.axis, child(path, "axis"));
        break;
      case Edit::Op::Smooth:
        break;
      case Edit::Op::Cancel:
        if (e.singularities.size() == 1) {
          j["singularity"] = pointJson(e.singularities[0], kind, child(path, "singularity"));
        } else if (e.singularities.size() == 2) {
          j["singularities"] = {
              pointJson(e.singularities[0], kind, child(path, "singularities[0]")),
              pointJson(e.singularities[1], kind, child(path, "singularities[1]"))};
        } else {
          fail(child(path, "singularities"),
               "a cancel names 1 or 2 singularities, the design has " +
                   std::to_string(e.singularities.size()));
        }
        break;
      case Edit::Op::Move:
        if (e.singularities.size() != 1)
          fail(child(path, "singularity"), "a move names exactly one singularity");
        j["singularity"] = pointJson(e.singularities[0], kind, child(path, "singularity"));
        j["to"] = pointJson(e.to, kind, child(path, "to"));
        break;
    }
    const bool takes_region =
        e.op == Edit::Op::Rotate || e.op == Edit::Op::Reflect || e.op == Edit::Op::Smooth;
    if (takes_region && e.region.kind != RegionSpec::Kind::Whole)
      j["region"] = regionJson(e.region, kind, child(path, "region"));
    else if (e.op == Edit::Op::Smooth)
      fail(child(path, "region"), "a smooth edit needs a region");
    edits.push_back(j);
  }
  doc["edits"] = edits;
  return doc;
}

std::string designToText(const Design& design) {
  return prettyJson(designToJson(design));
}

void saveDesign(const Design& design, const fs::path& path) {
  Design out = design;
  const fs::path p(design.domain.path);
  if (!p.empty() && p.is_relative()) {
    const fs::path from = fs::absolute(design.base_dir.empty() ? fs::path(".") : design.base_dir);
    const fs::path to = fs::absolute(path).parent_path();
    const fs::path rel = (from / p).lexically_normal().lexically_relative(to.lexically_normal());
    if (!rel.empty()) out.domain.path = rel.generic_string();
  }
  writeTextAtomically(path, designToText(out));
}

}  // namespace vfd
