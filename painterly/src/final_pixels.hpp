#pragma once
// Internal: the bookkeeping both block compositors (raster.cpp's sequence
// compositor and the author's z-buffer) keep of the pixels whose colour can no
// longer change: one bit per pixel in rows of 64-bit words, and a count per
// kTile x kTile tile, so a stroke over final pixels only is skipped whole.
#include <algorithm>
#include <cstdint>
#include <vector>

namespace vfd::painterly::detail {

/// Side of the tiles final pixels are counted in.
inline constexpr int kTile = 16;

/// True when bits [x0, x1] of a row are all set.
inline bool allFinal(const std::uint64_t* bits, int x0, int x1) {
  for (int w = x0 >> 6; w <= (x1 >> 6); ++w) {
    std::uint64_t m = ~0ull;
    if (w == (x0 >> 6)) m &= ~0ull << (x0 & 63);
    if (w == (x1 >> 6)) m &= ~0ull >> (63 - (x1 & 63));
    if ((bits[w] & m) != m) return false;
  }
  return true;
}

/// Sets bits [a, b] of a row of words.
inline void setBits(std::uint64_t* row, int a, int b) {
  const int wa = a >> 6, wb = b >> 6;
  const std::uint64_t ma = ~0ull << (a & 63), mb = ~0ull >> (63 - (b & 63));
  if (wa == wb) {
    row[wa] |= ma & mb;
    return;
  }
  row[wa] |= ma;
  for (int w = wa + 1; w < wb; ++w) row[w] = ~0ull;
  row[wb] |= mb;
}

/// The pixel count of each tile of a rows x cols block (tiles_x a row),
/// row by row; the last row and column of tiles may be partial.
inline void countTilePixels(int rows, int cols, int tiles_x, std::vector<int>& size) {
  const int tiles_y = (rows + kTile - 1) / kTile;
  size.resize(static_cast<size_t>(tiles_x) * tiles_y);
  for (int ty = 0; ty < tiles_y; ++ty)
    for (int tx = 0; tx < tiles_x; ++tx)
      size[static_cast<size_t>(ty) * tiles_x + tx] =
          (std::min(cols, (tx + 1) * kTile) - tx * kTile) *
          (std::min(rows, (ty + 1) * kTile) - ty * kTile);
}

/// True when every tile that block pixels [x0, x1] x [y0, y1] touch holds
/// only final pixels (final[t] of size[t]).
inline bool tilesFinal(const std::vector<int>& final, const std::vector<int>& size, int tiles_x,
                       int x0, int x1, int y0, int y1) {
  for (int ty = y0 / kTile; ty <= y1 / kTile; ++ty)
    for (int tx = x0 / kTile; tx <= x1 / kTile; ++tx) {
      const size_t t = static_cast<size_t>(ty) * tiles_x + tx;
      if (final[t] < size[t]) return false;
    }
  return true;
}

}  // namespace vfd::painterly::detail
