#include "vfd/studio/preview_panes.hpp"

#include <nlohmann/json.hpp>

#include "vfd/core/utilities/errors.hpp"

namespace vfd::studio {

PreviewPanes::PreviewPanes() {
  settings_[index(PreviewKind::Paint)].kind = PreviewKind::Paint;
  settings_[index(PreviewKind::Paint)].photo = bundledPreviewPhoto();
  settings_[index(PreviewKind::Hatch)].kind = PreviewKind::Hatch;
  settings_[index(PreviewKind::Texsynth)].kind = PreviewKind::Texsynth;
  // A plane's planar synthesis at the preview's size, not the domain's.
  settings_[index(PreviewKind::Texsynth)].width = 256;
  settings_[index(PreviewKind::Texsynth)].height = 256;
}

std::uint64_t PreviewPanes::render(PreviewKind kind, const Snapshot* snapshot) {
  const std::size_t k = index(kind);
  open_[k] = true;
  if (!snapshot) {
    messages_[k] = "the design's analysis has not finished yet";
    return 0;
  }
  if (!snapshot->run) {
    messages_[k] = "the design has no field: " + snapshot->error;
    return 0;
  }
  messages_[k].clear();
  PreviewRequest request;
  request.run = snapshot->run;
  request.revision = snapshot->revision;
  request.settings = settings_[k];
  // An image domain paints its own photo.
  if (kind == PreviewKind::Paint && snapshot->run->design.domain.kind == Domain::Kind::Image)
    request.settings.photo.clear();
  return workers_[k].request(std::move(request));
}

void PreviewPanes::applySettings(PreviewKind kind, const nlohmann::json& j) {
  if (!j.is_object()) throw InvalidInputError("preview settings: an object");
  PreviewSettings& s = settings_[index(kind)];
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& key = it.key();
    const nlohmann::json& v = it.value();
    const auto bad = [&] { throw InvalidInputError("preview settings: bad \"" + key + "\""); };
    if (key == "size") {
      if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number_integer())
        bad();
      s.width = v[0].get<int>();
      s.height = v[1].get<int>();
    } else if (key == "steps" && v.is_number_integer()) {
      s.steps = v.get<int>();
    } else if (key == "seed" && v.is_number_unsigned()) {
      s.seed = v.get<std::uint64_t>();
    } else if (key == "points" && v.is_number_integer()) {
      s.points = v.get<int>();
    } else if (key == "style" && v.is_string()) {
      s.style = v.get<std::string>();
    } else if (key == "preset" && v.is_string()) {
      const std::string p = v.get<std::string>();
      if (p == "pencil")
        s.preset = HatchPreset::Pencil;
      else if (p == "ink")
        s.preset = HatchPreset::Ink;
      else if (p == "charcoal")
        s.preset = HatchPreset::Charcoal;
      else
        bad();
    } else if (key == "cross" && v.is_boolean()) {
      s.cross = v.get<bool>();
    } else if (key == "photo" && v.is_string()) {
      s.photo = v.get<std::string>();
    } else if (key == "exemplar" && v.is_string()) {
      s.exemplar = v.get<std::string>();
    } else {
      bad();
    }
  }
}

PreviewKind previewKindFromString(const std::string& name) {
  if (name == "painterly") return PreviewKind::Paint;
  if (name == "hatching") return PreviewKind::Hatch;
  if (name == "texsynth") return PreviewKind::Texsynth;
  throw InvalidInputError("unknown preview \"" + name + "\" (painterly, hatching or texsynth)");
}

}  // namespace vfd::studio
