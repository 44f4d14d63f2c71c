// Editing on the 150.8K-vertex bunny (issue 16: < 150 ms per edit): the
// shared bunny_closed.obj subdivided once, ten elements at vertices 17 + 3770k
// of the file (source, sink, saddle, cw center, ccw center, regular, ...;
// /work/notes/plan-16.md §1.1). A cancellation (attracting focus 9 and
// saddle 29, 0.003 apart) and a movement (sink 6 by (0.01, 0.005, 0)) on
// their own, and four edits (cancel 9/29, move 6, cancel 23/7, move focus 18)
// through applyEdits as `vfd design` runs them, singularities named and the
// report's singularities found: once with the singularities kept across the
// edits (what applyEdits does), once finding them all again before every
// edit and for the report (what it did before issue 16). Skips when
// ../shared/data is absent. Run:
//   build/bench/vfd_bench_editing --benchmark_filter=Bunny --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "vfd/core/analysis/analysis.hpp"
#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/document/design_field.hpp"
#include "vfd/core/document/edits.hpp"
#include "vfd/core/editing/cancellation.hpp"
#include "vfd/core/editing/movement.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"

namespace vfd {
namespace {

struct BunnyScene {
  std::optional<DesignedField> designed;
  std::vector<Singularity> sings;
  Design design;  // with the four edits
};

const BunnyScene& bunnyScene() {
  static const BunnyScene scene = [] {
    BunnyScene s;
    const std::filesystem::path p =
        std::filesystem::path(VFD_SHARED_DATA) / "meshes" / "bunny_closed.obj";
    if (!std::filesystem::exists(p)) return s;
    const Mesh raw = loadMesh(p).mesh;
    Design& d = s.design;
    d.domain.kind = Domain::Kind::Mesh;
    d.domain.path = p.string();
    d.domain.subdivide = 1;
    const ElementType types[] = {ElementType::Source,    ElementType::Sink,
                                 ElementType::Saddle,    ElementType::CwCenter,
                                 ElementType::CcwCenter, ElementType::Regular};
    for (int k = 0; k < 10; ++k) {
      Element e;
      e.type = types[k % 6];
      e.at = raw.position(k * 3770 + 17);
      e.vector = Vec3(1.0, 0.3, 0.2);
      d.elements.push_back(e);
    }
    s.designed = buildDesignField(d);
    s.sings = findSingularities(s.designed->field);
    if (s.sings.size() != 30) return s;
    auto cancel = [&](int a, int b) {
      Edit e;
      e.op = Edit::Op::Cancel;
      e.singularities = {s.sings[a].position, s.sings[b].position};
      return e;
    };
    auto move = [&](int a, const Vec3& by) {
      Edit e;
      e.op = Edit::Op::Move;
      e.singularities = {s.sings[a].position};
      e.to = s.sings[a].position + by;
      return e;
    };
    d.edits = {cancel(9, 29), move(6, Vec3(0.01, 0.005, 0)), cancel(23, 7),
               move(18, Vec3(0.01, 0, 0.005))};
    return s;
  }();
  return scene;
}

#define VFD_NEED_BUNNY_SCENE(state, sc)                                               \
  const BunnyScene& sc = bunnyScene();                                                \
  if (!sc.designed) {                                                                 \
    state.SkipWithError("../shared/data/meshes/bunny_closed.obj not found: skipped"); \
    return;                                                                           \
  }                                                                                   \
  if (sc.sings.size() != 30) {                                                        \
    state.SkipWithError("the bunny design no longer has its 30 singularities");       \
    return;                                                                           \
  }

void BM_BunnyCancelPair(benchmark::State& state) {
  VFD_NEED_BUNNY_SCENE(state, sc);
  int faces = 0;
  for (auto _ : state) {
    const TopologicalEditResult e = cancelPair(sc.designed->field, sc.sings, 9, 29);
    if (!e.ok) state.SkipWithError(e.message.c_str());
    faces = e.region.size();
  }
  state.counters["region_faces"] = faces;
  state.counters["vertices"] = sc.designed->mesh->numVertices();
}
BENCHMARK(BM_BunnyCancelPair)->Unit(benchmark::kMillisecond);

void BM_BunnyMoveSink(benchmark::State& state) {
  VFD_NEED_BUNNY_SCENE(state, sc);
  int faces = 0;
  for (auto _ : state) {
    const TopologicalEditResult e = moveSingularity(sc.designed->field, sc.sings, 6,
                                                    sc.sings[6].position + Vec3(0.01, 0.005, 0));
    if (!e.ok) state.SkipWithError(e.message.c_str());
    faces = e.region.size();
  }
  state.counters["region_faces"] = faces;
}
BENCHMARK(BM_BunnyMoveSink)->Unit(benchmark::kMillisecond);

// The four edits and the report's singularities (time per edit: a quarter).
void editsAndReportSingularities(benchmark::State& state, bool keep) {
  VFD_NEED_BUNNY_SCENE(state, sc);
  const int n = static_cast<int>(sc.design.edits.size());
  size_t found = 0;
  for (auto _ : state) {
    std::vector<Singularity> report;
    if (keep) {
      const AppliedEdits out = applyEdits(sc.designed->field, sc.design);
      for (const EditRecord& r : out.results)
        if (!r.ok) state.SkipWithError(r.message.c_str());
      report = *out.singularities;
    } else {
      VectorField field = sc.designed->field;
      for (int i = 0; i < n; ++i) {
        AppliedEdits one = applyEdit(field, sc.design.edits[i], i);
        if (!one.results.front().ok) state.SkipWithError(one.results.front().message.c_str());
        field = std::move(one.field);
      }
      report = findSingularities(field);
    }
    found = report.size();
    benchmark::DoNotOptimize(report.data());
  }
  state.counters["edits"] = n;
  state.counters["singularities"] = static_cast<double>(found);
}

void BM_BunnyFourEditsSingularitiesKept(benchmark::State& state) {
  editsAndReportSingularities(state, true);
}
BENCHMARK(BM_BunnyFourEditsSingularitiesKept)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BunnyFourEditsSingularitiesFoundAgain(benchmark::State& state) {
  editsAndReportSingularities(state, false);
}
BENCHMARK(BM_BunnyFourEditsSingularitiesFoundAgain)->Unit(benchmark::kMillisecond)->UseRealTime();

// A cancellation that names one singularity and leaves the partner to the
// search (cancelWithPartner: the nearest singularities of opposite index are
// tried in turn, up to CancelOptions::max_partners), on the bundled
// bunny_small.obj (no shared data needed) with ten elements, one of each kind
// in turn: the saddle near (-4.31, 6.95, 2.78) of that design.
struct SmallBunnyScene {
  std::optional<DesignedField> designed;
  std::vector<Singularity> sings;
  int named = -1;
};

const SmallBunnyScene& smallBunnyScene() {
  static const SmallBunnyScene scene = [] {
    SmallBunnyScene s;
    Design d;
    d.domain.kind = Domain::Kind::Mesh;
    d.domain.path = std::string(VFD_SOURCE_DIR) + "/meshes/bunny_small.obj";
    const ElementType types[] = {ElementType::Source,    ElementType::Sink,
                                 ElementType::Saddle,    ElementType::CwCenter,
                                 ElementType::CcwCenter, ElementType::Regular};
    const Vec3 at[] = {{2.446122, 0.091817, 1.37558},    {3.62353, 4.673843, 0.383452},
                       {-0.972075, 4.432669, 2.788005},  {-2.461751, 0.386352, 3.008994},
                       {-4.599645, 7.480953, 1.677134},  {-1.890939, 8.492628, -0.290768},
                       {-1.498077, 3.854035, -1.369787}, {-4.000338, 2.801647, -0.235135},
                       {-2.642297, 6.496932, -0.264175}, {0.193145, 0.19154, -0.977556}};
    for (int k = 0; k < 10; ++k) {
      Element e;
      e.type = types[k % 6];
      e.at = at[k];
      e.vector = Vec3(1.0, 0.3, 0.2);
      d.elements.push_back(e);
    }
    s.designed = buildDesignField(d);
    s.sings = findSingularities(s.designed->field);
    s.named = nearestSingularity(s.sings, Vec3(-4.312868, 6.950740, 2.781427));
    return s;
  }();
  return scene;
}

void BM_SmallBunnyCancelWithPartner(benchmark::State& state) {
  const SmallBunnyScene& sc = smallBunnyScene();
  int faces = 0, partner = -1;
  for (auto _ : state) {
    const TopologicalEditResult e = cancelWithPartner(sc.designed->field, sc.sings, sc.named);
    if (!e.ok) state.SkipWithError(e.message.c_str());
    faces = e.region.size();
    partner = e.partner;
  }
  state.counters["region_faces"] = faces;
  state.counters["partner"] = partner;
  state.counters["singularities"] = static_cast<double>(sc.sings.size());
  state.counters["vertices"] = sc.designed->mesh->numVertices();
}
BENCHMARK(BM_SmallBunnyCancelWithPartner)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vfd
