#pragma once
// Pieces shared by pair cancellation and singularity movement (not installed).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "vfd/core/analysis/poincare_index.hpp"
#include "vfd/core/analysis/separatrices.hpp"
#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/editing/conley.hpp"
#include "vfd/core/editing/region.hpp"
#include "vfd/core/editing/region_growing.hpp"
#include "vfd/core/editing/smoothing.hpp"
#include "vfd/core/editing/topological_edit_result.hpp"

namespace vfd::detail {

/// The singularities of `field` re-evaluated at the same points (faces and
/// barycentric coordinates) as `at`: positions are kept, types, Jacobians and
/// saddle directions are those of `field` (a rotated or mirrored copy).
std::vector<Singularity> singularitiesAt(const VectorField& field,
                                         const std::vector<Singularity>& at,
                                         const SingularityOptions& options);

/// Faces of a polyline (points and their faces) up to arc length `length`
/// from its start.
std::vector<int> facesAlong(const std::vector<Vec3>& points, const std::vector<int>& faces,
                            double length);

/// A trajectory that starts at a saddle and leaves it along +/- dir (a 3D
/// tangent vector), traced forward or backward, stopping at the other
/// singularities of the tracer. The saddle's position is the first point.
Trajectory traceFromSaddle(const StreamlineTracer& tracer, const VectorField& field,
                           const Singularity& saddle, int saddle_index, const Vec3& dir,
                           double sign, bool forward);

/// Smallest valid region of a one-parameter family (the gamma search of the
/// paper's PairCancellation): region_for(gamma) builds the candidate for
/// gamma in (0, 1]; check decides the Conley conditions; attempt smooths a
/// candidate and returns the smoothed field when its result is acceptable
/// (an undo is simply not keeping it). gamma starts at 1, dgamma at 0.5; on a
/// failed check or attempt gamma -= dgamma, on success gamma += dgamma, then
/// dgamma halves, until dgamma <= delta (the paper's pseudo-code halves
/// first, which never tries gamma < 1/2). Gammas that give a face set already
/// decided for an earlier gamma reuse that decision.
struct GammaResult {
  bool ok = false;
  double gamma = 0.0;
  FaceRegion region;
  VectorField field;
  std::string last_reason;
};
GammaResult gammaSearch(
    double delta, const std::function<FaceRegion(double)>& region_for,
    const std::function<ConleyCheck(const FaceRegion&)>& check,
    const std::function<std::optional<VectorField>(const FaceRegion&)>& attempt);

/// Indices of the faces of region for field (faceIndex per face).
bool regionIndicesAre(const VectorField& field, const FaceRegion& region,
                      const std::vector<std::pair<int, int>>& expected);

/// Copies the working values of `vertices` back into the original frame:
/// out = original with out[v] = Ainv * working[v] for listed v.
VectorField writeBack(const VectorField& original, const VectorField& working,
                      const std::vector<int>& vertices, const Mat2& Ainv);

/// Every face except the faces of the singularities in `sings` other than
/// those listed in `keep`: the faces region growing may enter (growth that
/// leaks across a separatrix into another singularity's face would otherwise
/// swallow everything around it).
/// When radius > 0, only faces within radius of the midpoint of p and q are
/// allowed (the growths may leak across separatrices, where the flow is
/// tangent to the edges, and would otherwise cover much of the domain).
FaceRegion growthFaces(const Mesh& mesh, const std::vector<Singularity>& sings,
                       const std::vector<int>& keep, const Vec3& p, const Vec3& q, double radius);

/// The candidate block for one gamma: N = the faces covering the first gamma
/// of each of the two trajectories plus n_face, grown backward within
/// `allowed`; R = the component holding
/// `seed` of Omega(M) ∩ Omega^-1(N) together with the `extra` faces, holes
/// without a keep_out face filled when fill is set; returned with its
/// structure (regionStructure), found once for both the hole filling and the
/// Conley check of the block.
struct Block {
  FaceRegion region;
  RegionStructure structure;
};
Block blockWithStructure(const Mesh& mesh, const FlowRegionGrower& grower, const FaceRegion& omega,
                         const FaceRegion& allowed, const Trajectory& a, const Trajectory& b,
                         int n_face, double gamma, const FaceRegion& extra, int seed,
                         const std::vector<int>& keep_out, bool fill);

/// Faces whose centroids lie within `radius` of p, of the midpoint of p and
/// q, or of q (a capsule about the segment pq); empty for radius <= 0.
FaceRegion capsuleFaces(const Mesh& mesh, const Vec3& p, const Vec3& q, double radius);

/// The faces of a tube about a trajectory: the faces whose centroids lie
/// within `radius` of its polyline (checked against points at most radius / 2
/// apart along it), grown across edges from the faces it passes through, so
/// that on a surface the tube stays on the sheet the trajectory runs on.
/// Empty for radius <= 0 or an empty trajectory.
FaceRegion tubeFaces(const Mesh& mesh, const Trajectory& path, double radius);

/// The failed outcome: the field unchanged and the message.
TopologicalEditResult failure(const VectorField& field, std::string message);

}  // namespace vfd::detail
