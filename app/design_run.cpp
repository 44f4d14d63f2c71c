#include "design_run.hpp"

#include <sstream>

#include "cli_common.hpp"
#include "vfd/core/design_io.hpp"
#include "vfd/core/errors.hpp"
#include "vfd/core/generators.hpp"
#include "vfd/core/report_io.hpp"

namespace vfd::cli {

namespace fs = std::filesystem;

Design loadDesignInput(const fs::path& file) {
  requireInputFile(file);
  Design design = loadDesign(file);
  if (design.domain.kind != Domain::Kind::Plane) {
    const fs::path p = design.resolvedPath();
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
      throw IoError(inFile(file, "domain.path: " + std::string(fs::exists(p, ec) ? "not a file" : "no such file") +
                                     " \"" + p.string() + "\""));
  }
  return design;
}

namespace {

Mesh buildDomain(const Design& design) {
  const Domain& d = design.domain;
  switch (d.kind) {
    case Domain::Kind::Plane: {
      const Eigen::Vector2i cells = planeCells(d.size.x(), d.size.y(), d.resolution);
      return makePlaneGrid(d.size.x(), d.size.y(), cells.x(), cells.y());
    }
    case Domain::Kind::Image:
      throw Error("domain: image domains need the images module, which this build lacks");
    case Domain::Kind::Mesh:
      throw Error("domain: mesh domains need the mesh reader, which this build lacks");
  }
  throw Error("domain: unknown kind");
}

}  // namespace

DesignRun runDesign(const Design& design, const fs::path& file, const ProgressFn& progress) {
  DesignRun run;
  run.design = design;
  run.file = file;
  const std::vector<fs::path> named = {design.resolvedPath()};
  withFile(file, named, [&] {
    report(progress, 0.0, "building the domain");
    run.mesh = buildDomain(design);
    run.report.domain = summarize(run.mesh);
    run.report.planar_document = design.domain.kind != Domain::Kind::Mesh;
    report(progress, 1.0, "done");
  });
  return run;
}

void writeDesignOutputs(const DesignRun& run, const DesignOutputs& outputs) {
  if (!outputs.report.empty()) saveReport(run.report, outputs.report);
}

std::string summaryLine(const DesignRun& run) {
  std::ostringstream s;
  const Domain& d = run.design.domain;
  switch (d.kind) {
    case Domain::Kind::Plane: s << "plane " << d.size.x() << " x " << d.size.y(); break;
    case Domain::Kind::Image: s << "image " << d.path; break;
    case Domain::Kind::Mesh: s << "mesh " << d.path; break;
  }
  const DomainSummary& m = run.report.domain;
  s << ": " << m.vertices << " vertices, " << m.faces << " faces, Euler characteristic "
    << m.euler_characteristic << ", " << m.boundary_loops
    << (m.boundary_loops == 1 ? " boundary loop" : " boundary loops") << "; "
    << run.design.elements.size() << (run.design.elements.size() == 1 ? " element" : " elements")
    << ", " << run.report.topology.singularities.size() << " singularities (index sum "
    << run.report.topology.index_sum << ")";
  return s.str();
}

}  // namespace vfd::cli
