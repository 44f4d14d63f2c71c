#include "utilities/repeated_sum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace vfd {
namespace {

double plainSum(const std::vector<double>& period, long long repeats) {
  double s = 0;
  for (long long r = 0; r < repeats; ++r)
    for (double a : period) s += a;
  return s;
}

void expectSameBits(const std::vector<double>& period, long long repeats) {
  const double plain = plainSum(period, repeats), fast = repeatedSum(period, repeats);
  EXPECT_EQ(std::memcmp(&plain, &fast, sizeof(double)), 0)
      << "plain " << plain << " (" << std::hexfloat << plain << "), repeatedSum " << fast << " ("
      << fast << ")" << std::defaultfloat << ", " << period.size() << " values x " << repeats;
}

// A plane grid's six half-edge lengths per cell, 1024 x 1024 cells of 0.5 px
// and of 512 / 1023 px (not a power of two), and a 1280 x 850 image at 128.
TEST(RepeatedSum, GridEdgeLengthsGiveThePlainSum) {
  for (const double w : {0.5, 512.0 / 1023.0, 10.0, 1280.0 / 128.0}) {
    const double hgt = w * 0.75, diag = std::hypot(w, hgt);
    expectSameBits({hgt, diag, w, diag, w, hgt}, 1 << 20);
  }
}

// Random periods of random lengths and magnitudes (with zeros and values
// spanning many binades), against the loop.
TEST(RepeatedSum, RandomPeriodsGiveThePlainSum) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> exponent(-40, 20), length(1, 9), zero(0, 7);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<double> period(length(rng));
    for (double& a : period) a = zero(rng) == 0 ? 0.0 : std::ldexp(mantissa(rng), exponent(rng));
    const long long repeats = trial < 250 ? 1 + static_cast<long long>(rng() % 5000) : 400000;
    SCOPED_TRACE(trial);
    expectSameBits(period, repeats);
  }
}

// Ties: 2^-53 added to 1 is exactly half a unit, and ties-to-even then
// depends on the running sum; powers of two and sums that stop growing.
TEST(RepeatedSum, TiesAndStalledSumsGiveThePlainSum) {
  expectSameBits({1.0, 0x1p-53}, 100000);
  expectSameBits({0x1p-53, 1.0, 0x1.8p-53}, 100000);
  expectSameBits({3.0, 0x1p-52, 0x1p-54}, 300000);
  expectSameBits({0.25, 0.5, 1.0}, 1 << 21);
  expectSameBits({1e16, 1.0}, 1000);  // the 1.0 rounds away
  expectSameBits({0.1}, 10000000);
  expectSameBits({std::numeric_limits<double>::denorm_min(), 1e-310}, 10000);
}

// Negative or non-finite values take the loop as written.
TEST(RepeatedSum, NegativeAndNonFiniteValuesGiveThePlainSum) {
  expectSameBits({0.3, -0.1}, 100000);
  expectSameBits({1.0, std::numeric_limits<double>::infinity()}, 10);
  expectSameBits({}, 10);
  EXPECT_TRUE(std::isnan(repeatedSum(std::vector<double>{1.0, std::nan("")}, 3)));
  EXPECT_EQ(repeatedSum(std::vector<double>{1.0}, 0), 0.0);
}

}  // namespace
}  // namespace vfd
