#include "utilities/repeated_sum.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace vfd {

// While the running sum s stays in one binade [2^(e-1), 2^e), it is an
// integer multiple M of that binade's spacing u = 2^(e-53), and so is every
// rounded s + a that stays below 2^e: it is (M + a/u) u rounded to a multiple
// of u, i.e. s + rne(a/u) u, where rne(a/u) does not depend on s unless a/u
// lies exactly halfway between two integers (then ties-to-even looks at M).
// So without such ties, each period adds the same C = sum of rne(a/u) units,
// and j periods add exactly j C units, as long as the sum stays below 2^e;
// the periods that cross into the next binade are taken one term at a time.
double repeatedSum(std::span<const double> period, long long repeats) {
  double s = 0;
  long long left = repeats;
  auto plainPeriod = [&] {
    for (double a : period) s += a;
    --left;
  };
  const bool jumpable = !period.empty() && std::all_of(period.begin(), period.end(), [](double a) {
    return std::isfinite(a) && a >= 0.0;
  });
  if (!jumpable) {
    while (left > 0) plainPeriod();
    return s;
  }
  constexpr std::int64_t kTop = std::int64_t{1} << 53;  // 2^e in units of u
  while (left > 0) {
    if (std::isnormal(s)) {
      int e = 0;
      std::frexp(s, &e);
      const double u = std::ldexp(1.0, e - 53);
      const auto units = static_cast<std::int64_t>(s / u);  // M, exact
      std::int64_t step = 0;                                // C
      bool exact = true;
      for (double a : period) {
        const double q = a / u;  // exact: u is a power of two
        if (!(q < 0x1p52)) {
          exact = false;  // leaves the binade within a period anyway
          break;
        }
        const double whole = std::floor(q), frac = q - whole;
        if (frac == 0.5) {
          exact = false;  // a tie: the rounding depends on s
          break;
        }
        step += static_cast<std::int64_t>(whole) + (frac > 0.5);
      }
      if (exact && step == 0) return s;  // every further term rounds away
      if (exact) {
        // j periods with M + (j + 1) C <= 2^53 - 2: every partial sum of them,
        // exact or rounded, stays below 2^e.
        const std::int64_t room = kTop - 2 - units;
        const long long j = std::min<long long>(left, room / step - 1);
        if (j > 0) {
          s = static_cast<double>(units + j * step) * u;  // exact: an integer < 2^53 times u
          left -= j;
          if (left == 0) break;
        }
      }
    }
    plainPeriod();
  }
  return s;
}

}  // namespace vfd
