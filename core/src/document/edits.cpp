#include "vfd/core/document/edits.hpp"

#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/editing/matrix_actions.hpp"
#include "vfd/core/editing/smoothing.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd {

namespace {

int countChanged(const VectorField& a, const VectorField& b) {
  int n = 0;
  for (int v = 0; v < a.size(); ++v) n += a.value(v) != b.value(v);
  return n;
}

// Carries out one edit; throws EditError (or the region/solver errors) when
// it cannot be done. Returns the new field and the region it acted on.
// `singularities` gives findSingularities(field, o.singularities), found at
// most once per field.
std::pair<VectorField, FaceRegion> runEdit(
    const VectorField& field, const Edit& edit, const ApplyEditsOptions& o, EditRecord& res,
    const std::function<const std::vector<Singularity>&()>& singularities) {
  const Mesh& m = field.mesh();
  switch (edit.op) {
    case Edit::Op::Rotate: {
      FaceRegion r = regionFromSpec(m, edit.region);
      if (r.empty()) throw EditError("the region holds no face");
      return {rotateField(field, edit.angle, r), std::move(r)};
    }
    case Edit::Op::Reflect: {
      FaceRegion r = regionFromSpec(m, edit.region);
      if (r.empty()) throw EditError("the region holds no face");
      return {reflectField(field, edit.axis, r), std::move(r)};
    }
    case Edit::Op::Smooth: {
      FaceRegion r = regionFromSpec(m, edit.region);
      const RegionSmoother smoother(field.meshPtr(), r);
      if (smoother.numFree() == 0) throw EditError("the region has no interior vertex to smooth");
      return {smoother.smooth(field), std::move(r)};
    }
    case Edit::Op::Cancel:
    case Edit::Op::Move: {
      if (edit.singularities.empty()) throw EditError("no singularity is named");
      const std::vector<Singularity>& sings = singularities();
      if (sings.empty()) throw EditError("the field has no singularity");
      const int a = nearestSingularity(sings, edit.singularities[0]);
      TopologicalEditResult e;
      if (edit.op == Edit::Op::Move) {
        e = moveSingularity(field, sings, a, edit.to, o.move);
        if (e.ok) res.arrived_as = e.arrived_as;
      } else if (edit.singularities.size() == 1) {
        e = cancelWithPartner(field, sings, a, o.cancel);
        if (e.ok) res.partner = sings[e.partner].position;
      } else {
        const int b = nearestSingularity(sings, edit.singularities[1]);
        if (a == b)
          throw EditError("both positions name the same singularity (" +
                          std::string(toString(sings[a].type)) + ")");
        e = cancelPair(field, sings, a, b, o.cancel);
      }
      if (!e.ok) throw EditError(e.message);
      return {std::move(e.field), std::move(e.region)};
    }
  }
  throw EditError("unknown operation");
}

}  // namespace

namespace {

// applyEdit with the singularities of `field` carried in and out: `known`
// holds findSingularities(field, options.singularities) or nothing, and on
// return those of the edited field (updated inside the changed vertices'
// neighbourhood only) when they were known or found.
AppliedEdits applyOne(const VectorField& field, const Edit& edit, int index,
                      const ApplyEditsOptions& options,
                      std::optional<std::vector<Singularity>>& known) {
  if (!field.meshPtr()) throw InvalidInputError("applyEdits: the field has no mesh");
  AppliedEdits out;
  EditRecord res;
  res.op = edit.op;
  const auto t0 = std::chrono::steady_clock::now();
  FaceRegion region(field.mesh().numFaces());
  auto singularities = [&]() -> const std::vector<Singularity>& {
    if (!known) known = findSingularities(field, options.singularities);
    return *known;
  };
  try {
    auto [f, r] = runEdit(field, edit, options, res, singularities);
    res.ok = true;
    res.changed_vertices = countChanged(field, f);
    res.region_faces = r.size();
    if (known)
      known = updateSingularities(f, *known, changedVertices(field, f), options.singularities);
    out.field = std::move(f);
    region = std::move(r);
  } catch (const Error& e) {
    res.ok = false;
    res.partner.reset();
    res.arrived_as.reset();
    std::string msg = e.what();
    const std::string op = std::string(toString(edit.op)) + ": ";
    if (msg.rfind(op, 0) == 0) msg = msg.substr(op.size());
    res.message = "edits[" + std::to_string(index) + "] (" + toString(edit.op) + "): " + msg;
    out.field = field;
  }
  res.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  out.results.push_back(std::move(res));
  out.regions.push_back(std::move(region));
  return out;
}

}  // namespace

AppliedEdits applyEdit(const VectorField& field, const Edit& edit, int index,
                       const ApplyEditsOptions& options) {
  std::optional<std::vector<Singularity>> known;
  AppliedEdits out = applyOne(field, edit, index, options, known);
  out.singularities = std::move(known);
  return out;
}

AppliedEdits applyEdits(const VectorField& field, const Design& design,
                        const ApplyEditsOptions& options) {
  if (!field.meshPtr()) throw InvalidInputError("applyEdits: the field has no mesh");
  AppliedEdits out;
  out.field = field;
  std::optional<std::vector<Singularity>> known;
  const int n = static_cast<int>(design.edits.size());
  for (int i = 0; i < n; ++i) {
    AppliedEdits one = applyOne(out.field, design.edits[i], i, options, known);
    out.field = std::move(one.field);
    out.results.push_back(std::move(one.results.front()));
    out.regions.push_back(std::move(one.regions.front()));
    report(options.progress, static_cast<double>(i + 1) / n, "edits");
  }
  out.singularities = std::move(known);
  return out;
}

}  // namespace vfd
