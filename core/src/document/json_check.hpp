#pragma once
// Internal helpers for reading JSON documents with errors that start with the
// JSON path of the offending value ("elements[3].type: ..."). Used by
// design_io.cpp and report_io.cpp; not installed.
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vfd/core/utilities/errors.hpp"

namespace vfd::json_check {

using json = nlohmann::json;

[[noreturn]] inline void fail(const std::string& path, const std::string& problem) {
  throw InvalidInputError((path.empty() ? std::string("document") : path) + ": " + problem);
}

inline std::string child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

inline std::string item(const std::string& path, size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

inline std::string typeName(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return "a number";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    default:
      return "an unsupported value";
  }
}

/// The value as a short one-line JSON snippet for messages.
inline std::string snippet(const json& v) {
  std::string s = v.is_number_float() && !std::isfinite(v.get<double>()) ? "inf" : v.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

inline std::string got(const json& v) {
  if (v.is_object() || v.is_array()) return "got " + typeName(v);
  return "got " + typeName(v) + " " + snippet(v);
}

inline std::string fmt(double d) {
  return json(d).dump();
}

inline std::string joinNames(std::initializer_list<const char*> names) {
  std::string s;
  size_t i = 0;
  for (const char* n : names) {
    if (i > 0) s += (i + 1 == names.size()) ? " or " : ", ";
    s += n;
    ++i;
  }
  return s;
}

inline void requireObject(const json& v, const std::string& path) {
  if (!v.is_object()) fail(path, "expected an object, " + got(v));
}

inline void requireArray(const json& v, const std::string& path) {
  if (!v.is_array()) fail(path, "expected an array, " + got(v));
}

/// Rejects keys of obj not in `allowed`; `what` names the object for the message.
inline void checkKeys(const json& obj, const std::string& path,
                      std::initializer_list<const char*> allowed, const std::string& what) {
  for (const auto& [key, value] : obj.items()) {
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok)
      fail(child(path, key), "unknown key in " + what + " (allowed: " + joinNames(allowed) + ")");
  }
}

inline const json* member(const json& obj, const char* key) {
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

inline const json& required(const json& obj, const std::string& path, const char* key,
                            const std::string& what) {
  const json* v = member(obj, key);
  if (!v) fail(child(path, key), "missing required key (" + what + ")");
  return *v;
}

inline double number(const json& v, const std::string& path) {
  if (!v.is_number()) fail(path, "expected a number, " + got(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(path, "number is not finite (too large for a double)");
  return d;
}

inline double positive(const json& v, const std::string& path) {
  const double d = number(v, path);
  if (!(d > 0)) fail(path, "must be greater than 0, got " + snippet(v));
  return d;
}

inline int integer(const json& v, const std::string& path, int min, int max) {
  if (!v.is_number()) fail(path, "expected an integer, " + got(v));
  const double d = v.get<double>();
  if (!std::isfinite(d) || d != std::floor(d)) fail(path, "expected an integer, " + got(v));
  if (d < min) fail(path, "must be at least " + std::to_string(min) + ", got " + snippet(v));
  if (d > max) fail(path, "must be at most " + std::to_string(max) + ", got " + snippet(v));
  return static_cast<int>(d);
}

inline std::string string(const json& v, const std::string& path) {
  if (!v.is_string()) fail(path, "expected a string, " + got(v));
  return v.get<std::string>();
}

// ---------------------------------------------------------------- writing

namespace writing {

/// Rank of a key in written objects: the document's natural reading order,
/// then alphabetical.
inline int keyRank(const std::string& key) {
  static const char* order[] = {"version",
                                "coordinates",
                                "kind",
                                "op",
                                "id",
                                "type",
                                "domain",
                                "size",
                                "path",
                                "resolution",
                                "subdivide",
                                "decay",
                                "at",
                                "strength",
                                "rotation",
                                "scale",
                                "vector",
                                "angle",
                                "axis",
                                "singularity",
                                "singularities",
                                "to",
                                "region",
                                "center",
                                "radius",
                                "elements",
                                "vertices",
                                "faces",
                                "euler_characteristic",
                                "boundary_loops",
                                "index",
                                "position",
                                "face",
                                "barycentric",
                                "jacobian",
                                "eigenvalues",
                                "directions",
                                "index_sum",
                                "saddle",
                                "points",
                                "length",
                                "end",
                                "separatrices",
                                "periodic_orbits",
                                "edits",
                                "ok",
                                "message",
                                "partner"};
  for (size_t i = 0; i < sizeof order / sizeof *order; ++i)
    if (key == order[i]) return static_cast<int>(i);
  return 1000;
}

inline std::vector<std::string> orderedKeys(const json& obj) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : obj.items()) keys.push_back(k);
  std::stable_sort(keys.begin(), keys.end(), [](const std::string& a, const std::string& b) {
    return keyRank(a) < keyRank(b);
  });
  return keys;
}

inline bool hasObject(const json& v) {
  if (v.is_object()) return true;
  if (v.is_array())
    for (const auto& e : v)
      if (hasObject(e)) return true;
  return false;
}

inline std::string inlineJson(const json& v) {
  if (v.is_array()) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + inlineJson(v[i]);
    return s + "]";
  }
  if (v.is_object()) {
    std::string s = "{";
    bool first = true;
    for (const auto& k : orderedKeys(v)) {
      s += (first ? "" : ", ") + json(k).dump() + ": " + inlineJson(v[k]);
      first = false;
    }
    return s + "}";
  }
  return v.dump();
}

inline void pretty(const json& v, int indent, std::string& out) {
  if (!v.is_array() && !v.is_object()) {
    out += v.dump();
    return;
  }
  if (v.empty()) {
    out += v.is_array() ? "[]" : "{}";
    return;
  }
  // Values without nested objects (points, matrices, elements) on one line
  // when they fit.
  bool nested = false;
  for (const auto& e : v) nested = nested || hasObject(e);
  const std::string flat = inlineJson(v);
  if (!nested && flat.size() + static_cast<size_t>(indent) <= 96) {
    out += flat;
    return;
  }
  const std::string pad(indent + 2, ' ');
  if (v.is_array()) {
    out += "[\n";
    for (size_t i = 0; i < v.size(); ++i) {
      out += pad;
      pretty(v[i], indent + 2, out);
      out += i + 1 < v.size() ? ",\n" : "\n";
    }
    out += std::string(indent, ' ') + "]";
    return;
  }
  out += "{\n";
  const auto keys = orderedKeys(v);
  for (size_t i = 0; i < keys.size(); ++i) {
    out += pad + json(keys[i]).dump() + ": ";
    pretty(v[keys[i]], indent + 2, out);
    out += i + 1 < keys.size() ? ",\n" : "\n";
  }
  out += std::string(indent, ' ') + "}";
}

}  // namespace writing

/// Human-friendly JSON text: objects one key per line in reading order, short
/// objects and number arrays (points, matrices) on one line; trailing newline.
inline std::string prettyJson(const json& v) {
  std::string out;
  writing::pretty(v, 0, out);
  return out + "\n";
}

}  // namespace vfd::json_check
