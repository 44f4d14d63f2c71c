// Cancelling a painting through PaintOptions::cancel: nothing is returned, the
// work after the request is bounded (one row of cells' strokes or one block,
// per worker), and a flag that is never set changes no byte.
#include <gtest/gtest.h>

#include <string>

#include "cancel_probe.hpp"
#include "painterly_test_util.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/painterly/paint.hpp"
#include "vfd/painterly/style.hpp"

namespace vfd::test {
namespace {

using painterly::Painting;
using painterly::PaintOptions;

constexpr int kCancelW = 640, kCancelH = 480;

PaintOptions cancelOptions(int threads) {
  PaintOptions o;
  o.style = painterly::preset("impressionist");
  o.threads = threads;
  return o;
}

// The work the test allows after the request, as a share of the whole
// painting's CPU time on the calling thread: after a layer's first report the
// layer's reference blur and one row of cells (measured 2.0 ms of ~30 ms at
// 320x240); after a block's report one block per worker (0.5 ms).
constexpr double kPaintCancelShareAtLayer = 0.2, kPaintCancelShareAtBlock = 0.1;

TEST(PaintCancel, AFlagThatIsNeverSetChangesNoByte) {
  const Image photo = blobsPhoto(kCancelW, kCancelH);
  const auto guide = fieldGuide(centerField(kCancelW, kCancelH, 150, 110));
  const Painting a = paint(photo, guide, cancelOptions(1));
  CancelFlag flag{false};
  PaintOptions o = cancelOptions(2);
  o.cancel = &flag;
  const Painting b = paint(photo, guide, o);
  EXPECT_EQ(a.image.pixels, b.image.pixels);
  EXPECT_EQ(a.layers.size(), b.layers.size());
}

// Cancel at the first report (a layer's start) and at the first report of
// the compositing (a block done): CancelledError, no report after the
// request, and the work after it bounded.
TEST(PaintCancel, CancelStopsWithinARowOfCellsOrABlock) {
  const Image photo = blobsPhoto(kCancelW, kCancelH);
  const auto guide = fieldGuide(centerField(kCancelW, kCancelH, 150, 110));
  const double whole = cpuMillisecondsOf([&] { paint(photo, guide, cancelOptions(1)); });
  for (const bool compositing : {false, true}) {
    CancelProbe probe;
    if (compositing) probe.when = [](double f, const std::string&) { return f > 0.2; };
    PaintOptions o = cancelOptions(1);
    o.progress = probe.callback();
    o.cancel = &probe.flag;
    try {
      (void)paint(photo, guide, o);
      FAIL() << "no CancelledError";
    } catch (const CancelledError& e) {
      EXPECT_STREQ(e.what(), "paint: cancelled");
    }
    const double after = probe.cpuSinceCancel();
    EXPECT_EQ(probe.reports_after, 0) << compositing;
    EXPECT_LT(after, whole * (compositing ? kPaintCancelShareAtBlock : kPaintCancelShareAtLayer))
        << compositing << " (whole painting " << whole << " ms)";
    RecordProperty(compositing ? "cpu_ms_after_cancel_compositing" : "cpu_ms_after_cancel_layer",
                   std::to_string(after));
    RecordProperty("cpu_ms_whole", std::to_string(whole));
  }
}

// With two workers the one that sees the flag later finishes its block: at
// most one report after the request, and the next painting is complete.
TEST(PaintCancel, TwoWorkersStopAndTheNextPaintingIsWhole) {
  const Image photo = blobsPhoto(kCancelW, kCancelH);
  const auto guide = fieldGuide(centerField(kCancelW, kCancelH, 150, 110));
  CancelProbe probe;
  probe.when = [](double f, const std::string&) { return f > 0.3; };
  PaintOptions o = cancelOptions(2);
  o.progress = probe.callback();
  o.cancel = &probe.flag;
  EXPECT_THROW((void)paint(photo, guide, o), CancelledError);
  EXPECT_LE(probe.reports_after, 1);
  EXPECT_EQ(paint(photo, guide, cancelOptions(2)).image.pixels,
            paint(photo, guide, cancelOptions(1)).image.pixels);
}

}  // namespace
}  // namespace vfd::test
