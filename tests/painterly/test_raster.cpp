// The stroke rasteriser (internal to vfd_painterly): the spline's subdivision
// rule, and that compositing per block gives the same bytes however the
// canvas is cut into blocks (paint() relies on it to run blocks in parallel).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "author/stamp_brush.hpp"  // internal (vfd_painterly_internal)
#include "author/stamp_key_lanes.hpp"
#include "author/zbuffer_compositor.hpp"
#include "raster.hpp"  // internal

using namespace vfd::painterly::detail;
using V = Eigen::Vector2f;

namespace {

/// Segments appendSpline makes for the control points.
std::vector<Segment> spline(const std::vector<V>& points) {
  std::vector<Segment> out;
  appendSpline(points.data(), static_cast<int>(points.size()), out);
  return out;
}

/// The arenas of a stroke's stamp tables, and buildStampRows into them.
struct StampTables {
  SlabArena<StampRow16> rows16;
  SlabArena<StampRow> rows32;
  SlabArena<std::int32_t> firsts;
  SlabArena<StampRun> runs;
  SlabArena<StampRow16>::Writer w16{rows16};
  SlabArena<StampRow>::Writer w32{rows32};
  SlabArena<std::int32_t>::Writer wf{firsts};
  SlabArena<StampRun>::Writer wr{runs};
  StampStrokeView build(std::vector<Stamp>& stamps, StampScratch& scratch, int radius) {
    return buildStampRows(stamps, scratch, radius, {&w16, &w32, &wf, &wr});
  }
};

/// Two stamp tables are the same, row for row and run for run.
void expectSameTables(const StampStrokeView& a, const StampStrokeView& b) {
  ASSERT_EQ(a.rows.y_min, b.rows.y_min);
  ASSERT_EQ(a.rows.y_max, b.rows.y_max);
  ASSERT_EQ(a.rows.x_min, b.rows.x_min);
  ASSERT_EQ(a.rows.x_max, b.rows.x_max);
  EXPECT_EQ(a.rows.simple, b.rows.simple);
  ASSERT_EQ(a.first == nullptr, b.first == nullptr);
  for (int i = 0; i <= a.rows.y_max - a.rows.y_min; ++i) {
    ASSERT_EQ(a.at(i).x0, b.at(i).x0) << i;
    ASSERT_EQ(a.at(i).x1, b.at(i).x1) << i;
    ASSERT_EQ(a.keptRuns(i), b.keptRuns(i)) << i;
    for (int k = 0; k < a.keptRuns(i); ++k) {
      EXPECT_EQ(a.runs[a.first[i] + k].x0, b.runs[b.first[i] + k].x0);
      EXPECT_EQ(a.runs[a.first[i] + k].x1, b.runs[b.first[i] + k].x1);
    }
  }
}

struct Canvas {
  std::vector<float> rgb;
  std::vector<std::uint8_t> flags;
};

/// Paints the strokes (in painting order) in blocks of rows x cols pixels.
Canvas composite(const std::vector<RasterStroke>& strokes, const std::vector<Segment>& segs, int W,
                 int H, int rows, int cols, float alpha) {
  Canvas c{std::vector<float>(3 * static_cast<size_t>(W) * H, 200.0f),
           std::vector<std::uint8_t>(static_cast<size_t>(W) * H, 0)};
  const CanvasView view{c.rgb.data(), c.flags.data(), W, H};
  for (int y = 0; y < H; y += rows)
    for (int x = 0; x < W; x += cols) {
      const PixelBox box{y, std::min(H, y + rows), x, std::min(W, x + cols)};
      BlockCompositor block(view, box, alpha);
      for (auto s = strokes.rbegin(); s != strokes.rend() && !block.done(); ++s)
        block.addBelow(*s, segs.data());
      block.finish();
    }
  return c;
}

}  // namespace

TEST(Raster, SplineSubdividesSpansByTheirTurn) {
  // Straight: one segment per span, ends interpolated.
  const std::vector<Segment> straight = spline({V(0, 0), V(4, 0), V(8, 0), V(12, 0)});
  ASSERT_EQ(straight.size(), 3u);
  EXPECT_FLOAT_EQ(straight.front().ax, 0.0f);
  EXPECT_NEAR(straight.back().bx, 12.0f, 1e-5f);
  for (const Segment& s : straight) EXPECT_NEAR(s.ay, 0.0f, 1e-6f);
  // A right-angle corner at the middle point: the two spans touching it turn
  // by pi/2, so each is cut into ceil((pi/2) / 0.35) = 5 pieces.
  EXPECT_EQ(spline({V(0, 0), V(4, 0), V(4, 4)}).size(), 10u);
  // A reversal (pi) is cut into the maximum of 8.
  EXPECT_EQ(spline({V(0, 0), V(4, 0), V(0, 0.001f)}).size(), 16u);
  // A single point is a dab: one degenerate segment.
  const std::vector<Segment> dab = spline({V(3, 5)});
  ASSERT_EQ(dab.size(), 1u);
  EXPECT_EQ(dab[0].ax, dab[0].bx);
}

TEST(Raster, BlockSplitDoesNotChangeTheBytes) {
  const int W = 300, H = 200;
  std::mt19937 gen(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<Segment> segs;
  std::vector<RasterStroke> strokes;
  for (int i = 0; i < 400; ++i) {
    // Random walks of 1-12 points with radii 1-10, some leaving the canvas.
    RasterStroke s;
    s.radius = 1.0f + 9.0f * u(gen);
    s.color = {255 * u(gen), 255 * u(gen), 255 * u(gen)};
    std::vector<V> pts{V(-20 + (W + 40) * u(gen), -20 + (H + 40) * u(gen))};
    const int n = 1 + static_cast<int>(12 * u(gen));
    float a = 6.2831853f * u(gen);
    for (int k = 1; k < n; ++k) {
      a += 0.8f * (u(gen) - 0.5f);
      pts.push_back(pts.back() + s.radius * V(std::cos(a), std::sin(a)));
    }
    s.seg_begin = static_cast<int>(segs.size());
    appendSpline(pts.data(), n, segs);
    s.seg_end = static_cast<int>(segs.size());
    const PixelBox b = strokeBox(s, segs.data(), W, H);
    s.row_begin = b.row_begin;
    s.row_end = b.row_end;
    s.col_begin = b.col_begin;
    s.col_end = b.col_end;
    strokes.push_back(s);
  }
  for (const float alpha : {1.0f, 0.6f}) {
    const Canvas whole = composite(strokes, segs, W, H, H, W, alpha);
    // Every stroke left a mark and some pixels are mixtures.
    long painted = 0;
    for (std::uint8_t f : whole.flags) painted += (f & kTouched) != 0;
    EXPECT_GT(painted, W * H / 2) << alpha;
    for (const auto& [rows, cols] : {std::pair{32, 256}, std::pair{17, 23}, std::pair{1, 300}}) {
      const Canvas split = composite(strokes, segs, W, H, rows, cols, alpha);
      EXPECT_EQ(split.rgb, whole.rgb) << alpha << " " << rows << "x" << cols;
      EXPECT_EQ(split.flags, whole.flags) << alpha << " " << rows << "x" << cols;
    }
  }
}

// The author brush's stamp rows are kept as 16-bit offsets from the stroke's
// smallest stamp column; a stroke wider than that keeps 32-bit rows. Either
// way a row reads back as the hull of its stamps, a row of several runs keeps
// its runs, and the keys and claims come from them.
TEST(Raster, StampRowsOfNarrowAndWideStrokes) {
  for (const int width : {200, StampRow16::kMaxOffset, StampRow16::kMaxOffset + 1, 70000}) {
    const int x0 = 5, x1 = x0 + width, R = 2;
    std::vector<Stamp> stamps;
    for (int x = x0; x <= x1; ++x) stamps.push_back({x, 10});  // row 10: one run
    stamps.push_back({7, 12});                                 // row 12: two runs, 7..8 and x1
    stamps.push_back({8, 12});
    stamps.push_back({x1, 12});
    StampTables tables;
    StampScratch scratch;
    const StampStrokeView v = tables.build(stamps, scratch, R);
    SCOPED_TRACE(width);
    EXPECT_EQ(v.row16 != nullptr, width <= StampRow16::kMaxOffset);
    EXPECT_EQ(v.row != nullptr, width > StampRow16::kMaxOffset);
    EXPECT_EQ(v.rows.y_min, 10);
    EXPECT_EQ(v.rows.y_max, 12);
    EXPECT_EQ(v.rows.x_min, x0);
    EXPECT_EQ(v.rows.x_max, x1);
    EXPECT_FALSE(v.rows.simple);  // row 12's runs are more than 2R apart
    EXPECT_EQ(v.at(0).x0, x0);
    EXPECT_EQ(v.at(0).x1, x1);
    EXPECT_EQ(v.at(1).x0, StampRow::kEmptyX0);  // row 11 has no stamps
    EXPECT_EQ(v.at(1).x1, StampRow::kEmptyX1);
    EXPECT_EQ(v.at(2).x0, 7);
    EXPECT_EQ(v.at(2).x1, x1);
    EXPECT_EQ(v.keptRuns(0), 0);
    ASSERT_EQ(v.keptRuns(2), 2);
    EXPECT_EQ(v.runs[v.first[2]].x0, 7);
    EXPECT_EQ(v.runs[v.first[2]].x1, 8);
    EXPECT_EQ(v.runs[v.first[2] + 1].x0, x1);
    // Keys: a = x - clamp(x, run), b = y - row, K = a(a - 1) + b(b - 1).
    const int limit = R * R;
    EXPECT_EQ(smallestKey(v, R, x0 + width / 2, 10, limit, -1), 0);
    EXPECT_EQ(smallestKey(v, R, x1 + 1, 11, limit, -1), 0);          // a = 1, b = 1
    EXPECT_EQ(smallestKey(v, R, x1 + 2, 10, limit, -1), limit + 1);  // a = 2: outside
    // (20, 12): row 12's runs are 12 columns off, row 10 is 2 rows off (b in [1 - R, R - 1]).
    EXPECT_EQ(smallestKey(v, R, 20, 12, limit, -1), limit + 1);
    // Row 12's claim: the squares (columns x - R .. x + R - 1) of the stamp
    // rows that reach it (rows q with 12 - q in [-R, R - 1]: row 12 only).
    std::vector<std::pair<int, int>> claim, work;
    claimIntervals(v, R, 12, 0, x1 + 10, claim, work);
    ASSERT_EQ(claim.size(), 2u);
    EXPECT_EQ(claim[0], std::make_pair(7 - R, 8 + R - 1));
    EXPECT_EQ(claim[1], std::make_pair(x1 - R, x1 + R - 1));
    // Row 11's: rows 10 and 12, merged into one interval.
    claim.clear();
    claimIntervals(v, R, 11, 0, x1 + 10, claim, work);
    ASSERT_EQ(claim.size(), 1u);
    EXPECT_EQ(claim[0], std::make_pair(x0 - R, x1 + R - 1));
  }
}

// The stamp tables from the bitmap of a stroke's box and from sorting its
// stamps are the same, row for row and run for run (random paths with
// repeats, gaps and revisits, boxes of one to four 64-column words).
TEST(Raster, StampRowsFromTheBitmapEqualTheSortedOnes) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 400; ++trial) {
    const int R = 1 + trial % 8, span = 1 + static_cast<int>(rng() % 250);
    std::vector<Stamp> stamps;
    int x = 1000 + static_cast<int>(rng() % 50), y = 40;
    const int n = 1 + static_cast<int>(rng() % 300);
    for (int k = 0; k < n; ++k) {
      const int step = static_cast<int>(rng() % 16);
      if (step < 8)
        x += step % 3 - 1;  // a walk
      else if (step < 10)
        y += step % 2 ? 1 : -1;
      else if (step < 11)
        x = 1000 + static_cast<int>(rng() % span);  // a jump in its row
      else if (step < 12)
        y = 40 + static_cast<int>(rng() % 12);
      stamps.push_back({x, y});
    }
    StampStrokeView views[2];
    StampTables tables[2];
    for (int m = 0; m < 2; ++m) {
      StampScratch scratch;
      if (m == 1) scratch.max_bitmap_words = 0;  // sorted
      std::vector<Stamp> copy = stamps;
      views[m] = tables[m].build(copy, scratch, R);
    }
    SCOPED_TRACE(trial);
    expectSameTables(views[0], views[1]);
  }
}

// smallestKeys8, eight pixels of a row at once from a block's table of stamp
// rows, gives smallestKey's key at every lane asked for (random paths,
// several runs per row, blocks at any column; radii 1 to 9 in 16-bit lanes
// and 130, past the lanes, in the scalar loop; blocks far from the stroke):
// exactly, or both <= stopAt.
TEST(Raster, EightKeysAtOnceAreTheKeysOfEachPixel) {
  std::mt19937 rng(5);
  std::vector<std::int32_t> start;
  std::vector<StampRun> table;
  int compared = 0, inside = 0, partial = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int R = trial % 10 == 9 ? 130 : 1 + trial % 9;
    std::vector<Stamp> stamps;
    int x = 1000 + static_cast<int>(rng() % 50), y = 40;
    const int n = 1 + static_cast<int>(rng() % 200);
    for (int k = 0; k < n; ++k) {
      const int step = static_cast<int>(rng() % 16);
      if (step < 9)
        x += step % 3 - 1;
      else if (step < 12)
        y += step % 2 ? 1 : -1;
      else if (step < 13)
        x = 1000 + static_cast<int>(rng() % (6 * R + 40));  // a jump: rows of several runs
      stamps.push_back({x, y});
    }
    StampTables tables;
    StampScratch scratch;
    const StampStrokeView v = tables.build(stamps, scratch, R);
    // A block of 8 rows and 256 columns over part of the stroke, or (one
    // trial in eight) far from it, where the table's columns saturate.
    const int far = trial % 8 == 7 ? (trial % 16 == 7 ? 40000 : -40000) : 0;
    const int bx0 = v.rows.x_min - R - static_cast<int>(rng() % 100) + far;
    const int ya = v.rows.y_min - R + static_cast<int>(rng() % (2 * R + 4)), yb = ya + 8;
    const KeyRows kr = keyRowsOf(v, ya - R + 1, (yb - ya) + 2 * R - 2, bx0, start, table);
    const int limit = R * R;
    const StampMask mask(R, 1.0);
    SCOPED_TRACE(trial);
    for (const int stopAt : {-1, mask.innerKey()}) {
      for (int py = ya; py < yb; ++py) {
        for (int g = 0; g < 256; g += 8) {
          const unsigned lanes = trial % 3 == 0 ? 0xFFu : rng() & 0xFFu;
          int keys[8];
          smallestKeys8(kr, R, g, py, limit, stopAt, lanes, keys);
          for (int l = 0; l < 8; ++l) {
            if (!(lanes >> l & 1u)) continue;
            const int want = smallestKey(v, R, bx0 + g + l, py, limit, stopAt);
            ++compared;
            if (want <= stopAt) {
              ++inside;
              ASSERT_LE(keys[l], stopAt) << g + l << ", " << py;
            } else {
              if (want <= limit) ++partial;
              ASSERT_EQ(keys[l], want) << g + l << ", " << py;
            }
          }
        }
      }
    }
  }
  // The keys compared cover all three kinds: inside, in the fall-off, outside.
  EXPECT_GT(inside, 10000);
  EXPECT_GT(partial, 10000);
  EXPECT_GT(compared - inside - partial, 10000);
}

// The z-buffer compositor claims a stroke's pixels row by row from its stamp
// rows, or for wide brushes from sliding extremes (ZBufferOptions): the two
// give the same canvas and flags, for strokes of one interval per row and of
// several runs, fully opaque brushes (final pixels) and not, blocks of any
// size.
TEST(Raster, ZBufferClaimsDirectAndSlidingAreTheSame) {
  const int W = 300, H = 90;
  std::mt19937 rng(23);
  int painted = 0;
  for (const int R : {2, 3, 6, 12}) {
    for (const double opacity : {1.0, 0.7}) {
      // Random walks of stamps, some with jumps (rows of several runs).
      std::vector<StampTables> tables(40);
      std::vector<SequenceStroke> strokes(40);
      for (int k = 0; k < 40; ++k) {
        std::vector<Stamp> stamps;
        int x = static_cast<int>(rng() % W), y = static_cast<int>(rng() % H);
        const int n = 1 + static_cast<int>(rng() % 80);
        for (int j = 0; j < n; ++j) {
          const int step = static_cast<int>(rng() % 16);
          if (step < 9)
            x += step % 3 - 1;
          else if (step < 13)
            y += step % 2 ? 1 : -1;
          else if (k % 3 == 0 && step == 13)
            x += static_cast<int>(rng() % (5 * R)) - 2 * R;
          stamps.push_back({std::clamp(x, 0, W - 1), std::clamp(y, 0, H - 1)});
        }
        StampScratch scratch;
        SequenceStroke& s = strokes[k];
        s.stamps = tables[k].build(stamps, scratch, R);
        const StampRows& sr = s.stamps.rows;
        s.box = {std::max(0, sr.y_min - R), std::min(H, sr.y_max + R), std::max(0, sr.x_min - R),
                 std::min(W, sr.x_max + R)};
        s.z = static_cast<std::int32_t>(rng() % 20);  // ties: the later stroke first
        s.color = {static_cast<float>(rng() % 256), static_cast<float>(rng() % 256),
                   static_cast<float>(rng() % 256)};
      }
      std::vector<int> byZ(strokes.size());
      for (size_t i = 0; i < byZ.size(); ++i) byZ[i] = static_cast<int>(i);
      std::sort(byZ.begin(), byZ.end(), [&](int a, int b) {
        return strokes[a].z != strokes[b].z ? strokes[a].z < strokes[b].z : a > b;
      });
      const StampMask mask(R, opacity);
      const auto paintAll = [&](int directRadius, int rows, int cols) {
        Canvas c{{}, std::vector<std::uint8_t>(static_cast<size_t>(W) * H, 0)};
        std::vector<std::uint8_t> rgb(3 * static_cast<size_t>(W) * H, 0);
        CanvasView view{nullptr, c.flags.data(), W, H};
        view.rgb8 = rgb.data();
        for (int y = 0; y < H; y += rows)
          for (int x = 0; x < W; x += cols) {
            const PixelBox box{y, std::min(H, y + rows), x, std::min(W, x + cols)};
            ZBufferCompositor block(view, box, mask, {directRadius});
            for (size_t k = 0; k < byZ.size() && !block.done(); ++k)
              block.add(strokes[byZ[k]], byZ[k]);
            block.finish();
          }
        c.rgb.assign(rgb.begin(), rgb.end());
        return c;
      };
      const Canvas direct = paintAll(1000, 32, 256);
      for (std::uint8_t f : direct.flags) painted += (f & kTouched) != 0;
      for (const auto& [rows, cols] : {std::pair{32, 256}, std::pair{17, 23}}) {
        const Canvas sliding = paintAll(0, rows, cols);
        SCOPED_TRACE(testing::Message()
                     << "R " << R << ", opacity " << opacity << ", " << rows << "x" << cols);
        EXPECT_EQ(sliding.rgb, direct.rgb);
        EXPECT_EQ(sliding.flags, direct.flags);
      }
    }
  }
  EXPECT_GT(painted, W * H);  // most of the canvas, over the 8 paintings
}

// A limit curve's stamp tables set straight into a bitmap (curveStampRows)
// are appendStamps' stamps through buildStampRows: random control points
// (steep and flat segments, backtracks, single points), radii 1 to 8, and
// with a bitmap too small for any stroke (the list path).
TEST(Raster, StampRowsOfACurveEqualThoseOfItsStamps) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> step(-9.0, 9.0);
  int bitmapped = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int R = 1 + trial % 8;
    std::vector<Eigen::Vector2d> points{{200.0 + step(rng), 100.0 + step(rng)}};
    const int n = static_cast<int>(rng() % 12);
    for (int k = 0; k < n; ++k)
      points.push_back(points.back() +
                       Eigen::Vector2d(step(rng), trial % 5 == 0 ? 0.0 : step(rng)));
    std::vector<Eigen::Vector2d> limit, scratchCurve;
    authorLimitCurve(points.data(), static_cast<int>(points.size()), limit, scratchCurve);
    std::vector<Stamp> stamps;
    appendStamps(limit.data(), static_cast<int>(limit.size()), stamps);
    StampTables tables[2];
    StampScratch scratch[2];
    if (trial % 7 == 6) scratch[1].max_bitmap_words = 1;
    const StampStrokeView want = tables[0].build(stamps, scratch[0], R);
    std::vector<Stamp> work;
    SlabArena<StampRow16>::Writer& w16 = tables[1].w16;
    const StampStrokeView got =
        curveStampRows(limit.data(), static_cast<int>(limit.size()), work, scratch[1], R,
                       {&w16, &tables[1].w32, &tables[1].wf, &tables[1].wr});
    bitmapped += work.empty();
    SCOPED_TRACE(trial);
    expectSameTables(got, want);
  }
  EXPECT_GT(bitmapped, 200);  // most through the bitmap, some through the list
  EXPECT_LT(bitmapped, 300);
}

// The author's limit curve, one round in one pass, is his subdivision as
// written: insert the midpoints, then smooth each inner point with 1/4, 1/2,
// 1/4 of its neighbours, until his stopping test (the first direction a true
// atan2, the rest atan2(dy, dy)) passes. Bit for bit, on random polygons.
TEST(Raster, AuthorLimitCurveIsHisSubdivision) {
  using V2 = Eigen::Vector2d;
  const double pi = 3.14159265358979323846;
  const auto done = [&](const std::vector<V2>& l) {
    if (l.size() < 3) return true;
    double last = std::atan2(l[1].y() - l[0].y(), l[1].x() - l[0].x());
    for (size_t i = 2; i < l.size(); ++i) {
      const double dx = l[i].x() - l[i - 1].x(), dy = l[i].y() - l[i - 1].y();
      const double theta = std::atan2(dy, dy);
      if ((dx >= 2 || dy >= 2) && std::fmod(std::fabs(theta - last), pi) > 0.1) return false;
      last = theta;
    }
    return true;
  };
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> step(-12.0, 12.0);
  int several = 0;  // polygons of two rounds or more
  for (int trial = 0; trial < 300; ++trial) {
    int rounds = 0;
    std::vector<V2> points{{300.0 + step(rng), 200.0 + step(rng)}};
    const int n = static_cast<int>(rng() % 10);
    for (int k = 0; k < n; ++k) points.push_back(points.back() + V2(step(rng), step(rng)));
    std::vector<V2> want = points;
    for (int round = 0; round < 24 && !done(want); ++round, ++rounds) {
      std::vector<V2> refined;
      for (size_t i = 0; i + 1 < want.size(); ++i) {
        refined.push_back(want[i]);
        refined.emplace_back((want[i].x() + want[i + 1].x()) / 2,
                             (want[i].y() + want[i + 1].y()) / 2);
      }
      refined.push_back(want.back());
      want = refined;
      for (size_t i = 1; i + 1 < refined.size(); ++i) {
        const V2 &a = refined[i - 1], &b = refined[i], &c = refined[i + 1];
        want[i] = V2(a.x() * 0.25 + b.x() * 0.5 + c.x() * 0.25,
                     a.y() * 0.25 + b.y() * 0.5 + c.y() * 0.25);
      }
    }
    several += rounds >= 2;
    std::vector<V2> got, scratch;
    authorLimitCurve(points.data(), static_cast<int>(points.size()), got, scratch);
    SCOPED_TRACE(trial);
    ASSERT_EQ(got.size(), want.size());
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].x(), want[i].x()) << i;
      EXPECT_EQ(got[i].y(), want[i].y()) << i;
    }
  }
  EXPECT_GT(several, 50);  // 84 of 300 here
}
