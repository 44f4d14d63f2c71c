#include "vfd/painterly/style.hpp"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "vfd/core/utilities/errors.hpp"

namespace vfd::painterly {

const std::vector<std::string>& styleNames() {
  static const std::vector<std::string> names{"impressionist", "expressionist", "colorist",
                                              "pointillist"};
  return names;
}

PaintStyle preset(const std::string& name) {
  // Hertzmann 1998, §4 and his implementation's defaults (docs/design.md, appendix).
  PaintStyle s;  // impressionist
  if (name == "impressionist") return s;
  if (name == "expressionist") {
    s.threshold = 50;
    s.curvature = 0.25;
    s.opacity = 0.7;
    s.min_length = 10;
    s.jitter.value = 0.5;
    return s;
  }
  if (name == "colorist" || name == "colorist_wash") {
    s.threshold = 200;
    s.opacity = 0.5;
    s.jitter.red = s.jitter.green = s.jitter.blue = 0.3;
    return s;
  }
  if (name == "pointillist") {
    s.brushes = {4, 2};
    s.grid = 0.5;
    s.min_length = 0;
    s.max_length = 0;
    s.jitter.value = 1.0;
    s.jitter.hue = 0.3;
    return s;
  }
  std::string known;
  for (const auto& n : styleNames()) known += (known.empty() ? "" : ", ") + n;
  throw InvalidInputError("unknown style '" + name + "' (known: " + known + ")");
}

namespace {

[[noreturn]] void bad(const std::string& context, const std::string& field, double value,
                      const std::string& what) {
  std::ostringstream os;
  os << context << ": " << field << " = " << value << " " << what;
  throw InvalidInputError(os.str());
}

}  // namespace

void validate(const PaintStyle& s, const std::string& context) {
  if (!std::isfinite(s.threshold) || s.threshold < 0)
    bad(context, "threshold", s.threshold, "must be >= 0");
  if (s.brushes.empty())
    throw InvalidInputError(context + ": brushes must list at least one radius");
  for (size_t i = 0; i < s.brushes.size(); ++i) {
    const double r = s.brushes[i];
    if (!std::isfinite(r) || r <= 0 || r > 4096)
      bad(context, "brushes[" + std::to_string(i) + "]", r, "must be in (0, 4096]");
    if (i > 0 && !(r < s.brushes[i - 1]))
      bad(context, "brushes[" + std::to_string(i) + "]", r,
          "must be smaller than the radius before it (brushes go coarse to fine)");
  }
  if (!(s.curvature >= 0 && s.curvature <= 1))
    bad(context, "curvature", s.curvature, "must be in [0, 1]");
  if (!std::isfinite(s.blur) || s.blur < 0) bad(context, "blur", s.blur, "must be >= 0");
  if (!(s.opacity > 0 && s.opacity <= 1)) bad(context, "opacity", s.opacity, "must be in (0, 1]");
  if (!std::isfinite(s.grid) || s.grid <= 0) bad(context, "grid", s.grid, "must be > 0");
  if (s.min_length < 0) bad(context, "min_length", s.min_length, "must be >= 0");
  if (s.max_length < s.min_length || s.max_length > 100000)
    bad(context, "max_length", s.max_length, "must be >= min_length and <= 100000");
  const std::pair<const char*, double> jitters[] = {
      {"jitter.hue", s.jitter.hue},     {"jitter.saturation", s.jitter.saturation},
      {"jitter.value", s.jitter.value}, {"jitter.red", s.jitter.red},
      {"jitter.green", s.jitter.green}, {"jitter.blue", s.jitter.blue}};
  for (const auto& [name, v] : jitters)
    if (!std::isfinite(v) || v < 0) bad(context, name, v, "must be >= 0");
}

namespace {

double number(const nlohmann::json& v, const std::string& context, const std::string& path) {
  if (!v.is_number())
    throw InvalidInputError(context + ": " + path + " must be a number, got " + v.dump());
  return v.get<double>();
}

int integer(const nlohmann::json& v, const std::string& context, const std::string& path) {
  if (!v.is_number_integer() && !(v.is_number() && std::floor(v.get<double>()) == v.get<double>()))
    throw InvalidInputError(context + ": " + path + " must be an integer, got " + v.dump());
  return static_cast<int>(v.get<double>());
}

}  // namespace

PaintStyle applyStyleJson(const PaintStyle& base, const nlohmann::json& j,
                          const std::string& context) {
  if (!j.is_object()) throw InvalidInputError(context + ": a style must be a JSON object");
  PaintStyle s = base;
  if (auto it = j.find("style"); it != j.end()) {
    if (!it->is_string()) throw InvalidInputError(context + ": /style must be a string");
    try {
      s = preset(it->get<std::string>());
    } catch (const InvalidInputError& e) {
      throw InvalidInputError(context + ": /style: " + e.what());
    }
  }
  for (const auto& [key, v] : j.items()) {
    const std::string path = "/" + key;
    if (key == "style") continue;
    if (key == "threshold")
      s.threshold = number(v, context, path);
    else if (key == "curvature")
      s.curvature = number(v, context, path);
    else if (key == "blur")
      s.blur = number(v, context, path);
    else if (key == "opacity")
      s.opacity = number(v, context, path);
    else if (key == "grid")
      s.grid = number(v, context, path);
    else if (key == "min_length")
      s.min_length = integer(v, context, path);
    else if (key == "max_length")
      s.max_length = integer(v, context, path);
    else if (key == "brushes") {
      if (!v.is_array()) throw InvalidInputError(context + ": /brushes must be an array of radii");
      s.brushes.clear();
      for (size_t i = 0; i < v.size(); ++i)
        s.brushes.push_back(number(v[i], context, "/brushes/" + std::to_string(i)));
    } else if (key == "jitter") {
      if (!v.is_object()) throw InvalidInputError(context + ": /jitter must be an object");
      for (const auto& [jk, jv] : v.items()) {
        const std::string jp = "/jitter/" + jk;
        if (jk == "hue")
          s.jitter.hue = number(jv, context, jp);
        else if (jk == "saturation")
          s.jitter.saturation = number(jv, context, jp);
        else if (jk == "value")
          s.jitter.value = number(jv, context, jp);
        else if (jk == "red")
          s.jitter.red = number(jv, context, jp);
        else if (jk == "green")
          s.jitter.green = number(jv, context, jp);
        else if (jk == "blue")
          s.jitter.blue = number(jv, context, jp);
        else
          throw InvalidInputError(context + ": unknown key " + jp);
      }
    } else {
      throw InvalidInputError(context + ": unknown key " + path);
    }
  }
  validate(s, context);
  return s;
}

nlohmann::json toJson(const PaintStyle& s) {
  return {{"threshold", s.threshold},
          {"brushes", s.brushes},
          {"curvature", s.curvature},
          {"blur", s.blur},
          {"opacity", s.opacity},
          {"grid", s.grid},
          {"min_length", s.min_length},
          {"max_length", s.max_length},
          {"jitter",
           {{"hue", s.jitter.hue},
            {"saturation", s.jitter.saturation},
            {"value", s.jitter.value},
            {"red", s.jitter.red},
            {"green", s.jitter.green},
            {"blue", s.jitter.blue}}}};
}

}  // namespace vfd::painterly
