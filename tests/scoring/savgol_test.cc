// Savitzky-Golay helpers against values computed by hand.
#include "scoring/savgol.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace wrft::scoring {
namespace {

TEST(Savgol, ClassicFivePointWeights) {
  // Smoothing, window 5, order 2: (-3, 12, 17, 12, -3) / 35.
  const std::vector<double> w = SavgolWeights(5, 2, 0, 2.0, 1.0);
  const double expected[] = {-3, 12, 17, 12, -3};
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(w[j], expected[j] / 35.0, 1e-12);
  // First derivative, window 5, order 2: (-2, -1, 0, 1, 2) / 10, per unit delta.
  const std::vector<double> d = SavgolWeights(5, 2, 1, 2.0, 0.1);
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(d[j], (j - 2) / 10.0 / 0.1, 1e-10);
}

TEST(Savgol, PolynomialSignalsAreReproducedIncludingEdges) {
  std::vector<double> y(41);
  for (int i = 0; i < 41; ++i) y[i] = 0.5 * i * i - 3.0 * i + 2.0;  // exact for order >= 2
  const std::vector<double> smooth = SavgolFilter(y, 41, 2, 0, 0.1);
  const std::vector<double> deriv = SavgolFilter(y, 5, 2, 1, 0.1);
  const std::vector<double> second = SavgolFilter(y, 5, 3, 2, 0.1);
  for (int i = 0; i < 41; ++i) {
    EXPECT_NEAR(smooth[i], y[i], 1e-9) << i;
    EXPECT_NEAR(deriv[i], (i - 3.0) / 0.1, 1e-8) << i;  // dy/di = i - 3, per 0.1 s
    EXPECT_NEAR(second[i], 1.0 / 0.01, 1e-6) << i;
  }
}

TEST(Savgol, EvenWindowOfEightShiftsInteriorByHalfASample) {
  // On y = i, an order-2 fit is exact; interior sample i is evaluated at i + 0.5 (samples i-3 ..
  // i+4), edges 0..3 and 37..40 at their own positions.
  std::vector<double> y(41);
  for (int i = 0; i < 41; ++i) y[i] = i;
  const std::vector<double> f = SavgolFilter(y, 8, 2, 0, 0.1);
  for (int i = 0; i <= 3; ++i) EXPECT_NEAR(f[i], i, 1e-9) << i;
  for (int i = 4; i <= 36; ++i) EXPECT_NEAR(f[i], i + 0.5, 1e-9) << i;
  for (int i = 37; i <= 40; ++i) EXPECT_NEAR(f[i], i, 1e-9) << i;
}

TEST(Savgol, EdgeFitUsesFirstWindowOnly) {
  // A step after sample 10: window 5 edge samples 0, 1 come from the fit of samples 0..4 only.
  std::vector<double> y(20, 0.0);
  for (int i = 10; i < 20; ++i) y[i] = 1.0;
  const std::vector<double> f = SavgolFilter(y, 5, 2, 0, 1.0);
  EXPECT_EQ(f[0], 0.0);
  EXPECT_EQ(f[1], 0.0);
  // Sample 9 (interior): (-3*0 + 12*0 + 17*0 + 12*1 - 3*1) / 35 = 9 / 35.
  EXPECT_NEAR(f[9], 9.0 / 35.0, 1e-12);
  EXPECT_NEAR(f[19], 1.0, 1e-12);
}

TEST(Savgol, RejectsBadArguments) {
  EXPECT_THROW(SavgolFilter({}, 5, 2, 0, 1.0), std::invalid_argument);
  EXPECT_THROW(SavgolFilter({1.0, 2.0}, 5, 2, 0, 1.0), std::invalid_argument);  // window -> 2
}

}  // namespace
}  // namespace wrft::scoring
