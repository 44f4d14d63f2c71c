#pragma once
// The plain left-to-right floating-point sum of a period of values repeated
// many times, bit for bit, in time proportional to the number of binades the
// sum passes through instead of the number of terms. A plane grid's mean edge
// length is such a sum (its six half-edge lengths per cell, in half-edge
// order), and it must keep the bits of the plain sum that every other mesh
// takes, which a reordered or pairwise sum would not.
#include <span>

namespace vfd {

/// The value of `double s = 0; for (r < repeats) for (a : period) s += a;`,
/// exactly (round-to-nearest, the default floating-point environment).
/// Values that are negative or not finite make it take that loop as written.
double repeatedSum(std::span<const double> period, long long repeats);

}  // namespace vfd
