// The studio's drag latency (issue 15): from a changed element to the field,
// its edits and its topology published for the view (Session::dispatch of a
// SetElement, then waiting for the analysis worker), on the plane test design
// of tests/studio, without and with a cancellation in the document; and the
// cost of one undo + redo of a large document. The frame rate is measured by
// bench/studio_fps.sh (under Xvfb).
#include <benchmark/benchmark.h>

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
