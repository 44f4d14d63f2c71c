#include "hatch_run.hpp"

#include <cctype>
#include <cstdio>
#include <functional>
#include <memory>
#include <sstream>

#include "cli_common.hpp"
#include "design_run.hpp"
#include "vfd/hatching/plane_hatching.hpp"
#include "vfd/images/image_io.hpp"

namespace vfd::cli {

namespace {

bool isPng(const fs::path& p) {
  std::string e = p.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == ".png";
}

fs::path framePath(const fs::path& dir, int i) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", i);
  return dir / name;
}

}  // namespace

HatchSummary runHatch(const HatchRequest& r) {
  if (r.output.empty() && r.frames.empty())
    throw InvalidInputError("vfd hatch: give -o OUT.png and/or --frames DIR --count N");
  if (!r.output.empty() && !isPng(r.output))
    throw InvalidInputError(r.output.string() + ": -o writes a .png file");
  if (!r.frames.empty() && r.count <= 0)
    throw InvalidInputError("--frames: needs --count N with N >= 1");
  if (r.frames.empty() && r.count != 0) throw InvalidInputError("--count: needs --frames DIR");
  if (r.options.width <= 0 || r.options.height <= 0)
    throw InvalidInputError("--size: " + std::to_string(r.options.width) + "x" +
                            std::to_string(r.options.height) + " must be positive");
  if (r.options.steps < 0)
    throw InvalidInputError("--steps: " + std::to_string(r.options.steps) +
                            " must not be negative");
  Design design = loadDesignInput(r.design);
  const bool flat = design.domain.kind != Domain::Kind::Mesh;
  if (flat && !r.mesh.empty())
    throw InvalidInputError(r.mesh.string() + ": MESH replaces a mesh domain's mesh, and " +
                            r.design.string() + " is a plane");
  if (flat && r.view_given)
    throw InvalidInputError(r.design.string() +
                            ": --view is for mesh domains (a plane is hatched flat)");
  if (!r.mesh.empty()) {
    requireInputFile(r.mesh);
    design.domain.path = fs::absolute(r.mesh).string();
  }
  std::vector<fs::path> outputs = {r.output};
  if (!r.frames.empty()) {
    if (fs::exists(r.frames) && !fs::is_directory(r.frames))
      throw IoError(r.frames.string() + ": --frames needs a folder");
    const fs::path parent = fs::absolute(r.frames).parent_path();
    if (!fs::is_directory(parent))
      throw IoError(r.frames.string() + ": the folder's parent does not exist");
    // A folder still to be made holds no input; one that exists is checked.
    if (fs::is_directory(r.frames))
      for (int i = 0; i < r.count; ++i) outputs.push_back(framePath(r.frames, i));
  }
  checkOutputs(outputs, {r.design, design.resolvedPath()});

  ProgressBar bar(r.quiet);
  const ProgressFn progress = bar.callback();
  DesignRunOptions run_options;
  run_options.threads = r.threads;
  run_options.analyze = false;
  run_options.progress = [&progress](double f, const std::string& what) {
    if (progress) progress(0.4 * f, what);
  };
  const DesignRun run = runDesign(design, r.design, run_options);
  HatchOptions options = r.options;
  options.seed = static_cast<std::uint32_t>(r.seed);
  options.threads = r.threads;
  if (flat && r.default_size) {
    // The domain's size as built: a photo domain's is the photo's, known only now.
    const Eigen::Vector2i size =
        planePictureSize(run.designed.size.x(), run.designed.size.y(), options.width);
    options.width = size.x();
    options.height = size.y();
  }
  const double frames_share = r.frames.empty() ? 0.0 : (r.output.empty() ? 0.6 : 0.3);
  HatchSummary summary;
  std::ostringstream line;
  line << (flat ? r.design.string() + ": plane" : design.resolvedPath().string()) << ": "
       << run.designed.mesh->numFaces() << " faces, " << options.width << "x" << options.height
       << " " << toString(r.preset) << (options.cross ? " cross-hatched" : "") << ", "
       << options.steps << " steps";
  withFile(r.design, {design.resolvedPath()}, [&] {
    options.progress = [&](double f, const std::string& what) {
      if (progress) progress(0.4 + (0.6 - frames_share) * f, what);
    };
    // A plane or photo domain is hatched flat, filling the picture.
    std::unique_ptr<Hatcher> on_mesh;
    std::unique_ptr<PlaneHatcher> on_plane;
    if (flat)
      on_plane = std::make_unique<PlaneHatcher>(run.designed.field, options);
    else
      on_mesh = std::make_unique<Hatcher>(run.designed.field, options);
    if (!r.output.empty()) {
      writeImage(r.output, flat ? on_plane->still() : on_mesh->still());
      line << ": still " << r.output.string();
    }
    if (!r.frames.empty()) {
      fs::create_directories(r.frames);
      const auto frames = [&](int count, const std::function<void(int, const Image&)>& f) {
        if (flat)
          on_plane->frames(count, f);
        else
          on_mesh->frames(count, f);
      };
      frames(r.count, [&](int i, const Image& picture) {
        writeImage(framePath(r.frames, i), picture);
        if (progress) progress(1.0 - frames_share * (1.0 - double(i + 1) / r.count), "frames");
      });
      line << (r.output.empty() ? ": " : ", ") << r.count << " frames in " << r.frames.string();
    }
  });
  bar.finish();
  if (!r.quiet)
    for (const auto& w : run.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  summary.line = line.str();
  return summary;
}

}  // namespace vfd::cli
