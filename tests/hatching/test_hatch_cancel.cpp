// Cancelling a hatching through HatchOptions::cancel (IbfvOptions::cancel):
// nothing is returned, the IBFV advection stops after the step in which the
// request came (all workers after the same step), and a flag that is never
// set changes no byte.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>

#include "cancel_probe.hpp"
#include "hatch_test_util.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/hatching/hatching.hpp"
#include "vfd/hatching/ibfv.hpp"

namespace vfd::test {
namespace {

VectorField cancelSphereField() {
  auto sphere = std::make_shared<const Mesh>(makeIcosphere(1.0, 3));
  return tangentField(sphere, [](const Vec3& p) -> Vec3 { return Vec3::UnitY().cross(p); });
}

HatchOptions cancelHatchOptions(int threads) {
  HatchOptions o;
  o.width = 256;
  o.height = 256;
  o.threads = threads;
  return o;
}

TEST(HatchCancel, AFlagThatIsNeverSetChangesNoByte) {
  const VectorField field = cancelSphereField();
  const Image a = hatch(field, cancelHatchOptions(1));
  CancelFlag flag{false};
  HatchOptions o = cancelHatchOptions(2);
  o.cancel = &flag;
  EXPECT_EQ(hatch(field, o).pixels, a.pixels);
}

// The first report ("rasterising") sets the flag: CancelledError right after
// the rasterisation, no further report. A flag set after the preparation:
// still() stops after one advection step, less work than a still of two
// steps (a still is 2 x 64).
TEST(HatchCancel, CancelStopsAfterRasterisingOrOneAdvectionStep) {
  const VectorField field = cancelSphereField();
  CancelProbe probe;
  HatchOptions o = cancelHatchOptions(1);
  o.progress = probe.callback();
  o.cancel = &probe.flag;
  try {
    (void)hatch(field, o);
    FAIL() << "no CancelledError";
  } catch (const CancelledError& e) {
    EXPECT_STREQ(e.what(), "hatch: cancelled");
  }
  const double after = probe.cpuSinceCancel();
  EXPECT_EQ(probe.reports_after, 0);
  // The work after the request is the rasterisation's (the next poll), not the
  // rest of the hatching. Thread CPU time varies with the load (a busy sibling
  // hyperthread, page faults), so the bound is taken from the same kind of
  // measurement: the largest of three rasterisations plus half of what the
  // whole hatching costs beyond one.
  double raster = 0;
  for (int k = 0; k < 3; ++k)
    raster = std::max(raster, cpuMillisecondsOf([&] {
                        (void)rasterize(field, makeCamera(field.mesh(), 256, 256, o.camera), 1);
                      }));
  const double whole_hatch = cpuMillisecondsOf([&] { (void)hatch(field, cancelHatchOptions(1)); });
  EXPECT_LT(after, raster + 0.5 * std::max(0.0, whole_hatch - raster))
      << "rasterising takes " << raster << " ms, the whole hatching " << whole_hatch << " ms";
  RecordProperty("cpu_ms_hatch", std::to_string(whole_hatch));
  RecordProperty("cpu_ms_after_cancel_at_first_report", std::to_string(after));
  RecordProperty("cpu_ms_rasterise", std::to_string(raster));

  CancelFlag flag{false};
  HatchOptions later = cancelHatchOptions(1);
  later.cancel = &flag;
  Hatcher full(field, later);
  const double whole = cpuMillisecondsOf([&] { (void)full.still(); });
  Hatcher hatcher(field, later);
  flag = true;
  bool threw = false;
  const double cancelled = cpuMillisecondsOf([&] {
    try {
      (void)hatcher.still();
    } catch (const CancelledError&) {
      threw = true;
    }
  });
  EXPECT_TRUE(threw);
  // A still of two steps: the textures' set-up, two steps and the picture.
  HatchOptions two = later;
  two.steps = 2;
  two.cancel = nullptr;
  Hatcher short_still(field, two);
  const double twoMs = cpuMillisecondsOf([&] { (void)short_still.still(); });
  EXPECT_LT(cancelled, twoMs) << "still " << whole << " ms";
  EXPECT_LT(cancelled, whole / 2);
  RecordProperty("cpu_ms_cancelled_still", std::to_string(cancelled));
  RecordProperty("cpu_ms_still", std::to_string(whole));
  RecordProperty("cpu_ms_still_of_two_steps", std::to_string(twoMs));
}

// Two workers per direction share a barrier: a request mid-way stops both
// after the same step (no deadlock), and the texture can be advanced again.
TEST(HatchCancel, WorkersOfOneTextureStopAtTheSameStep) {
  const VectorField field = cancelSphereField();
  const GBuffer g = rasterize(field, makeCamera(field.mesh(), 256, 256), 1);
  CancelFlag flag{false};
  IbfvOptions o;
  o.threads = 2;
  o.cancel = &flag;
  const AdvectionMap map = advectionMap(g, 1.0, o);
  ASSERT_GT(map.size(), 2u * 16384u) << "one worker only";
  IbfvTexture texture(map, o);
  flag = true;
  EXPECT_THROW(texture.advance(1000), CancelledError);
  flag = false;
  IbfvTexture fresh(map, o);
  fresh.advance(5);
  o.cancel = nullptr;
  IbfvTexture plain(map, o);
  plain.advance(5);
  EXPECT_EQ(fresh.texture(), plain.texture());
}

}  // namespace
}  // namespace vfd::test
