#include "vfd/core/document/report_io.hpp"

#include <nlohmann/json.hpp>

#include "document/json_check.hpp"
#include "vfd/core/analysis/polyline_simplification.hpp"
#include "vfd/core/utilities/atomic_file.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd {

namespace {

using namespace json_check;

/// S = diag(1, -1): face-frame coordinates (e1 = +x, e2 = -y) <-> document
/// coordinates (x right, y down) on plane and image domains. S is its own
/// inverse, so the same map converts both ways.
Mat2 flipY(const Mat2& j) {
  const Mat2 s = Eigen::Vector2d(1.0, -1.0).asDiagonal();
  return s * j * s;
}

json finite(double d, const std::string& path) {
  if (!std::isfinite(d)) fail(path, "cannot write a non-finite number");
  return d;
}

json vec3(const Vec3& v, const std::string& path) {
  return {finite(v.x(), item(path, 0)), finite(v.y(), item(path, 1)), finite(v.z(), item(path, 2))};
}

json polyline(const std::vector<Vec3>& traced, double tolerance, const std::string& path) {
  const std::vector<Vec3> points = simplifyPolyline(traced, tolerance);
  json a = json::array();
  for (size_t i = 0; i < points.size(); ++i) a.push_back(vec3(points[i], item(path, i)));
  return a;
}

const char* kEndNames[] = {"singularity", "boundary", "loop", "max_length", "stalled"};

Vec3 readVec3(const json& v, const std::string& path) {
  requireArray(v, path);
  if (v.size() != 3) fail(path, "expected 3 numbers, got " + std::to_string(v.size()));
  return {number(v[0], item(path, 0)), number(v[1], item(path, 1)), number(v[2], item(path, 2))};
}

std::vector<Vec3> readPolyline(const json& v, const std::string& path) {
  requireArray(v, path);
  std::vector<Vec3> pts;
  for (size_t i = 0; i < v.size(); ++i) pts.push_back(readVec3(v[i], item(path, i)));
  return pts;
}

Mat2 readMat2(const json& v, const std::string& path) {
  requireArray(v, path);
  if (v.size() != 2) fail(path, "expected 2 rows, got " + std::to_string(v.size()));
  Mat2 m;
  for (int r = 0; r < 2; ++r) {
    const std::string rp = item(path, r);
    requireArray(v[r], rp);
    if (v[r].size() != 2) fail(rp, "expected 2 numbers, got " + std::to_string(v[r].size()));
    for (int c = 0; c < 2; ++c) m(r, c) = number(v[r][c], item(rp, c));
  }
  return m;
}

constexpr int kMaxInt = std::numeric_limits<int>::max();

SingularityType singularityType(const json& v, const std::string& path) {
  const std::string type = string(v, path);
  for (int t = 0; t <= static_cast<int>(SingularityType::Degenerate); ++t)
    if (type == toString(static_cast<SingularityType>(t))) return static_cast<SingularityType>(t);
  fail(path, "unknown singularity type \"" + type + "\"");
}

}  // namespace

json reportToJson(const Report& report) {
  const bool doc = report.planar_document;
  json out;
  out["coordinates"] = doc ? "document" : "world";
  out["domain"] = {{"vertices", report.domain.vertices},
                   {"faces", report.domain.faces},
                   {"euler_characteristic", report.domain.euler_characteristic},
                   {"boundary_loops", report.domain.boundary_loops}};
  const FieldTopology& topo = report.topology;
  json sings = json::array();
  for (size_t i = 0; i < topo.singularities.size(); ++i) {
    const Singularity& s = topo.singularities[i];
    const std::string path = item("singularities", i);
    const Mat2 j = doc ? flipY(s.jacobian) : s.jacobian;
    json js;
    js["id"] = s.id;
    js["type"] = toString(s.type);
    js["index"] = s.index;
    js["position"] = vec3(s.position, child(path, "position"));
    js["face"] = s.point.face;
    js["barycentric"] = vec3(s.point.bary, child(path, "barycentric"));
    js["jacobian"] = {{finite(j(0, 0), path + ".jacobian"), finite(j(0, 1), path + ".jacobian")},
                      {finite(j(1, 0), path + ".jacobian"), finite(j(1, 1), path + ".jacobian")}};
    js["eigenvalues"] = json::array();
    for (const auto& ev : s.eigenvalues)
      js["eigenvalues"].push_back(
          {finite(ev.real(), path + ".eigenvalues"), finite(ev.imag(), path + ".eigenvalues")});
    if (report.roles && i < report.roles->element.size()) {
      const int e = report.roles->element[i];
      js["role"] = e >= 0 ? "designed" : "extra";
      if (e >= 0) js["element"] = e;
    }
    if (s.type == SingularityType::Saddle)
      js["directions"] = {{"incoming", vec3(s.incoming, child(path, "directions.incoming"))},
                          {"outgoing", vec3(s.outgoing, child(path, "directions.outgoing"))}};
    sings.push_back(js);
  }
  out["singularities"] = sings;
  out["index_sum"] = topo.index_sum;
  if (report.roles) {
    out["designed_radius"] = finite(report.roles->designed_radius, "designed_radius");
    out["designed_count"] = report.roles->designed_count;
    out["extra_count"] = report.roles->extra_count;
    out["forced_extra"] = report.roles->forced_extra;
  }
  if (report.blend)
    out["blend"] = {{"dropped", report.blend->dropped},
                    {"max_angle", finite(report.blend->max_angle, "blend.max_angle")}};
  const double tolerance = report.polyline_tolerance;
  if (!std::isfinite(tolerance) || tolerance < 0)
    fail("polyline_tolerance", "must be a finite number >= 0");
  out["polyline_tolerance"] = tolerance;
  json seps = json::array();
  for (size_t i = 0; i < topo.separatrices.size(); ++i) {
    const Separatrix& s = topo.separatrices[i];
    const std::string path = item("separatrices", i);
    json js;
    js["saddle"] = s.saddle;
    js["kind"] = s.kind == Separatrix::Kind::Outgoing ? "outgoing" : "incoming";
    js["points"] = polyline(s.points, tolerance, child(path, "points"));
    js["length"] = finite(s.length, child(path, "length"));
    if (s.end == Separatrix::End::Singularity)
      js["end"] = {{"singularity", s.end_singularity}};
    else
      js["end"] = {{kEndNames[static_cast<int>(s.end)], true}};
    seps.push_back(js);
  }
  out["separatrices"] = seps;
  json orbits = json::array();
  for (size_t i = 0; i < topo.periodic_orbits.size(); ++i) {
    const PeriodicOrbit& o = topo.periodic_orbits[i];
    orbits.push_back(
        {{"attracting", o.attracting},
         {"points", polyline(o.points, tolerance, child(item("periodic_orbits", i), "points"))}});
  }
  out["periodic_orbits"] = orbits;
  json edits = json::array();
  for (size_t i = 0; i < report.edits.size(); ++i) {
    const EditRecord& e = report.edits[i];
    const std::string path = item("edits", i);
    json je;
    je["op"] = toString(e.op);
    je["ok"] = e.ok;
    je["message"] = e.message;
    if (e.partner) je["partner"] = vec3(*e.partner, child(path, "partner"));
    if (e.arrived_as) je["arrived_as"] = toString(*e.arrived_as);
    je["region_faces"] = e.region_faces;
    je["changed_vertices"] = e.changed_vertices;
    je["milliseconds"] = finite(e.milliseconds, child(path, "milliseconds"));
    edits.push_back(je);
  }
  out["edits"] = edits;
  return out;
}

Report reportFromJson(const json& doc) {
  requireObject(doc, "");
  Report r;
  const std::string coords =
      string(required(doc, "", "coordinates", "document or world"), "coordinates");
  if (coords != "document" && coords != "world")
    fail("coordinates", "unknown value \"" + coords + "\" (expected document or world)");
  r.planar_document = coords == "document";
  const json& d = required(doc, "", "domain", "the domain summary");
  requireObject(d, "domain");
  r.domain.vertices =
      integer(required(d, "domain", "vertices", "count"), "domain.vertices", 0, kMaxInt);
  r.domain.faces = integer(required(d, "domain", "faces", "count"), "domain.faces", 0, kMaxInt);
  r.domain.euler_characteristic = integer(required(d, "domain", "euler_characteristic", "integer"),
                                          "domain.euler_characteristic", -kMaxInt, kMaxInt);
  r.domain.boundary_loops = integer(required(d, "domain", "boundary_loops", "count"),
                                    "domain.boundary_loops", 0, kMaxInt);

  const json& sings = required(doc, "", "singularities", "array");
  requireArray(sings, "singularities");
  // Reports written before roles were counted have none.
  if (member(doc, "designed_radius")) r.roles.emplace();
  for (size_t i = 0; i < sings.size(); ++i) {
    const std::string path = item("singularities", i);
    const json& js = sings[i];
    requireObject(js, path);
    Singularity s;
    s.id = integer(required(js, path, "id", "integer"), child(path, "id"), 0, kMaxInt);
    s.type = singularityType(required(js, path, "type", "singularity type"), child(path, "type"));
    s.index =
        integer(required(js, path, "index", "integer"), child(path, "index"), -kMaxInt, kMaxInt);
    s.position = readVec3(required(js, path, "position", "[x, y, z]"), child(path, "position"));
    s.point.face = integer(required(js, path, "face", "face id"), child(path, "face"), 0, kMaxInt);
    if (const json* b = member(js, "barycentric"))
      s.point.bary = readVec3(*b, child(path, "barycentric"));
    if (const json* j = member(js, "jacobian")) {
      const Mat2 m = readMat2(*j, child(path, "jacobian"));
      s.jacobian = r.planar_document ? flipY(m) : m;
    }
    if (const json* e = member(js, "eigenvalues")) {
      const Mat2 m = readMat2(*e, child(path, "eigenvalues"));
      s.eigenvalues[0] = {m(0, 0), m(0, 1)};
      s.eigenvalues[1] = {m(1, 0), m(1, 1)};
    }
    if (const json* dir = member(js, "directions")) {
      const std::string dp = child(path, "directions");
      requireObject(*dir, dp);
      s.incoming = readVec3(required(*dir, dp, "incoming", "vector"), child(dp, "incoming"));
      s.outgoing = readVec3(required(*dir, dp, "outgoing", "vector"), child(dp, "outgoing"));
    }
    if (r.roles) {
      const std::string role =
          string(required(js, path, "role", "designed or extra"), child(path, "role"));
      if (role != "designed" && role != "extra")
        fail(child(path, "role"), "unknown role \"" + role + "\" (expected designed or extra)");
      r.roles->element.push_back(role == "designed"
                                     ? integer(required(js, path, "element", "element index"),
                                               child(path, "element"), 0, kMaxInt)
                                     : -1);
    }
    r.topology.singularities.push_back(s);
  }
  if (r.roles) {
    r.roles->designed_radius = number(*member(doc, "designed_radius"), "designed_radius");
    r.roles->designed_count =
        integer(required(doc, "", "designed_count", "integer"), "designed_count", 0, kMaxInt);
    r.roles->extra_count =
        integer(required(doc, "", "extra_count", "integer"), "extra_count", 0, kMaxInt);
    r.roles->forced_extra =
        integer(required(doc, "", "forced_extra", "integer"), "forced_extra", 0, kMaxInt);
  }
  r.topology.index_sum =
      integer(required(doc, "", "index_sum", "integer"), "index_sum", -kMaxInt, kMaxInt);
  if (const json* b = member(doc, "blend")) {
    requireObject(*b, "blend");
    BlendRecord blend;
    const json& dropped = required(*b, "blend", "dropped", "array of element indices");
    requireArray(dropped, "blend.dropped");
    for (size_t i = 0; i < dropped.size(); ++i)
      blend.dropped.push_back(integer(dropped[i], item("blend.dropped", i), 0, kMaxInt));
    blend.max_angle = number(required(*b, "blend", "max_angle", "radians"), "blend.max_angle");
    r.blend = blend;
  }
  // Reports written before polylines were simplified have no tolerance: 0.
  if (const json* t = member(doc, "polyline_tolerance")) {
    r.polyline_tolerance = number(*t, "polyline_tolerance");
    if (r.polyline_tolerance < 0) fail("polyline_tolerance", "must be >= 0");
  }

  const json& seps = required(doc, "", "separatrices", "array");
  requireArray(seps, "separatrices");
  for (size_t i = 0; i < seps.size(); ++i) {
    const std::string path = item("separatrices", i);
    const json& js = seps[i];
    requireObject(js, path);
    Separatrix s;
    s.saddle =
        integer(required(js, path, "saddle", "singularity id"), child(path, "saddle"), 0, kMaxInt);
    const std::string kind =
        string(required(js, path, "kind", "outgoing or incoming"), child(path, "kind"));
    if (kind != "outgoing" && kind != "incoming")
      fail(child(path, "kind"), "unknown kind \"" + kind + "\" (expected outgoing or incoming)");
    s.kind = kind == "outgoing" ? Separatrix::Kind::Outgoing : Separatrix::Kind::Incoming;
    s.points = readPolyline(required(js, path, "points", "polyline"), child(path, "points"));
    if (const json* len = member(js, "length")) s.length = number(*len, child(path, "length"));
    const std::string ep = child(path, "end");
    const json& end = required(js, path, "end", "where the separatrix ends");
    requireObject(end, ep);
    if (end.size() != 1)
      fail(ep, "expected exactly one of singularity, boundary, loop, max_length, stalled");
    bool known = false;
    for (int k = 0; k < 5; ++k)
      if (const json* v = member(end, kEndNames[k])) {
        s.end = static_cast<Separatrix::End>(k);
        if (k == 0) s.end_singularity = integer(*v, child(ep, "singularity"), 0, kMaxInt);
        known = true;
      }
    if (!known) fail(ep, "expected one of singularity, boundary, loop, max_length, stalled");
    r.topology.separatrices.push_back(s);
  }

  if (const json* orbits = member(doc, "periodic_orbits")) {
    requireArray(*orbits, "periodic_orbits");
    for (size_t i = 0; i < orbits->size(); ++i) {
      const std::string path = item("periodic_orbits", i);
      const json& jo = (*orbits)[i];
      requireObject(jo, path);
      PeriodicOrbit o;
      const json& att = required(jo, path, "attracting", "boolean");
      if (!att.is_boolean()) fail(child(path, "attracting"), "expected a boolean, " + got(att));
      o.attracting = att.get<bool>();
      o.points = readPolyline(required(jo, path, "points", "polyline"), child(path, "points"));
      r.topology.periodic_orbits.push_back(o);
    }
  }

  const json& edits = required(doc, "", "edits", "array");
  requireArray(edits, "edits");
  for (size_t i = 0; i < edits.size(); ++i) {
    const std::string path = item("edits", i);
    const json& je = edits[i];
    requireObject(je, path);
    EditRecord e;
    const std::string op = string(required(je, path, "op", "edit op"), child(path, "op"));
    bool known = false;
    for (int k = 0; k <= static_cast<int>(Edit::Op::Move); ++k)
      if (op == toString(static_cast<Edit::Op>(k))) e.op = static_cast<Edit::Op>(k), known = true;
    if (!known) fail(child(path, "op"), "unknown op \"" + op + "\"");
    const json& ok = required(je, path, "ok", "boolean");
    if (!ok.is_boolean()) fail(child(path, "ok"), "expected a boolean, " + got(ok));
    e.ok = ok.get<bool>();
    if (const json* m = member(je, "message")) e.message = string(*m, child(path, "message"));
    if (const json* p = member(je, "partner")) e.partner = readVec3(*p, child(path, "partner"));
    if (const json* a = member(je, "arrived_as"))
      e.arrived_as = singularityType(*a, child(path, "arrived_as"));
    if (const json* n = member(je, "region_faces"))
      e.region_faces = integer(*n, child(path, "region_faces"), 0, kMaxInt);
    if (const json* n = member(je, "changed_vertices"))
      e.changed_vertices = integer(*n, child(path, "changed_vertices"), 0, kMaxInt);
    if (const json* ms = member(je, "milliseconds"))
      e.milliseconds = number(*ms, child(path, "milliseconds"));
    r.edits.push_back(e);
  }
  return r;
}

void saveReport(const Report& report, const std::filesystem::path& path) {
  writeTextAtomically(path, prettyJson(reportToJson(report)));
}

}  // namespace vfd
