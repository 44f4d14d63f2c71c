// The studio's drag latency (issue 15): from a changed element to the field,
// its edits and its topology published for the view (Session::dispatch of a
// SetElement, then waiting for the analysis worker), on the plane test design
// of tests/studio, without and with a cancellation in the document; and the
// cost of one undo + redo of a large document; and the same drag on a mesh of
// about 100K faces (BM_DragMesh: the bundled cow subdivided twice, 92,864
// faces, and the shared data's mannequin head subdivided once, 103,552 faces,
// when /work/shared/data is present), moving an element along the surface or
// only turning it. The frame rate is measured by bench/studio_fps.sh (under
// Xvfb).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "vfd/core/document/design_io.hpp"
#include "vfd/studio/session.hpp"

namespace {

using vfd::Design;
using vfd::Vec3;
using vfd::studio::Session;
using vfd::studio::SessionOptions;
using vfd::studio::SetElement;

Design planeTopology(bool with_cancel) {
  Design d =
      vfd::loadDesign(std::string(VFD_SOURCE_DIR) + "/tests/studio/designs/plane_topology.json");
  if (with_cancel) {
    vfd::Edit cancel;
    cancel.op = vfd::Edit::Op::Cancel;
    cancel.singularities = {Vec3(239.26, 262.39, 0), Vec3(385.12, 240.78, 0)};
    d.edits.push_back(cancel);
  }
  return d;
}

/// range(0): threads of the analysis; range(1): 1 = a cancel edit in the document.
void BM_DragPlane(benchmark::State& state) {
  Session session(planeTopology(state.range(1) == 1), {},
                  SessionOptions{static_cast<int>(state.range(0)), false});
  session.waitIdle();
  vfd::Element e = session.design().elements[0];  // the source, dragged back and forth
  double analysis_ms = 0, grid_ms = 0;
  int k = 0;
  for (auto _ : state) {
    e.at = Vec3(140 + (k++ % 20), 250, 0);
    session.dispatch(SetElement{0, e});
    session.waitIdle();
    analysis_ms += session.snapshot()->ms;
    grid_ms += session.snapshot()->grid_ms;
  }
  state.counters["worker_ms"] = analysis_ms / static_cast<double>(state.iterations());
  state.counters["grid_ms"] = grid_ms / static_cast<double>(state.iterations());
  state.counters["singularities"] =
      static_cast<double>(session.snapshot()->run->report.topology.singularities.size());
}
BENCHMARK(BM_DragPlane)
    ->ArgsProduct({{1, 2}, {0, 1}})
    ->ArgNames({"threads", "cancel"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// The mesh designs of BM_DragMesh: 0 the cow (bundled), 1 the mannequin
/// head (shared data; skipped without it).
Design meshDesign(int which) {
  Design d = vfd::loadDesign(std::string(VFD_SOURCE_DIR) + "/tests/studio/designs/cow_mesh.json");
  d.domain.subdivide = 2;
  if (which == 1) {
    d.domain.path = std::string(VFD_SHARED_DATA) + "/meshes/mannequin_head.obj";
    d.domain.subdivide = 1;
    d.elements.clear();
    vfd::Element e;
    for (const auto& [type, at] :
         {std::pair{vfd::ElementType::Source, Vec3(-2.940816, 9.117884, 17.27602)},
          std::pair{vfd::ElementType::Sink, Vec3(10.31913, 3.960668, 12.85031)},
          std::pair{vfd::ElementType::Regular, Vec3(-1.448938, -12.43765, -5.456297)}}) {
      e.type = type;
      e.at = at;
      e.vector = Vec3(1, 0, 0);
      d.elements.push_back(e);
    }
  }
  return d;
}

/// range(0): mesh (0 cow s2, 1 mannequin s1); range(1): threads; range(2):
/// 0 the element moves along the surface, 1 it only turns.
void BM_DragMesh(benchmark::State& state) {
  const Design design = meshDesign(static_cast<int>(state.range(0)));
  if (!std::filesystem::exists(design.resolvedPath())) {
    state.SkipWithError("no shared data (/work/shared/data/meshes/mannequin_head.obj)");
    return;
  }
  Session session(design, {}, SessionOptions{static_cast<int>(state.range(1)), false});
  session.waitIdle();
  const vfd::Mesh& mesh = *session.snapshot()->run->designed.mesh;
  vfd::Element e = session.design().elements[0];
  const Vec3 start = e.at;
  // Two nearby vertices a drag goes between (a few edges apart).
  int near = 0;
  for (int v = 0; v < mesh.numVertices(); ++v)
    if (std::abs((mesh.position(v) - start).norm() - 4 * mesh.meanEdgeLength()) <
        std::abs((mesh.position(near) - start).norm() - 4 * mesh.meanEdgeLength()))
      near = v;
  double worker_ms = 0;
  int k = 0;
  for (auto _ : state) {
    if (state.range(2) == 0)
      e.at = (k++ % 2 == 0) ? mesh.position(near) : start;
    else
      e.rotation = 0.1 * (k++ % 20);
    session.dispatch(SetElement{0, e});
    session.waitIdle();
    worker_ms += session.snapshot()->ms;
  }
  state.counters["worker_ms"] = worker_ms / static_cast<double>(state.iterations());
  state.counters["faces"] = mesh.numFaces();
  state.counters["singularities"] =
      static_cast<double>(session.snapshot()->run->report.topology.singularities.size());
}
BENCHMARK(BM_DragMesh)
    ->ArgsProduct({{0, 1}, {1, 2}, {0, 1}})
    ->ArgNames({"mesh", "threads", "turn"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(6);

/// Undo + redo of a document of 1000 elements (text compare and re-parse).
void BM_UndoRedo1000(benchmark::State& state) {
  Design d = planeTopology(false);
  for (int i = 0; i < 995; ++i) {
    vfd::Element e;
    e.type = vfd::ElementType::Source;
    e.at = Vec3(1 + (i % 500), 1 + (i / 2), 0);
    e.strength = 0.01;
    d.elements.push_back(e);
  }
  Session session(d, {}, SessionOptions{1, false});
  vfd::Element e = session.design().elements[3];
  e.at = Vec3(300, 300, 0);
  session.dispatch(SetElement{3, e});
  for (auto _ : state) {
    session.undo();
    session.redo();
  }
  session.waitIdle();
}
BENCHMARK(BM_UndoRedo1000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
