// Savitzky-Golay smoothing and differentiation in scipy's "interp" edge mode, which NAVSIM's
// comfort metrics use: interior samples from the moving least-squares fit, the first and last
// window/2 samples from one polynomial fitted to the first / last `window` samples.
#pragma once

#include <vector>

namespace wrft::scoring {

// Weights over `window` consecutive samples (positions 0 .. window-1) giving the `deriv`-th
// derivative, at position `pos`, of the degree-`order` least-squares polynomial; divided by
// delta^deriv so the result is per unit of the sample spacing `delta`.
std::vector<double> SavgolWeights(int window, int order, int deriv, double pos, double delta);

// Filters `y`. window is shrunk to y.size() if longer (as nuPlan does); needs order < window.
// An even window evaluates interior sample i at i + 0.5 from samples i - w/2 + 1 .. i + w/2.
// Throws std::invalid_argument on an empty signal or order >= window.
std::vector<double> SavgolFilter(const std::vector<double>& y, int window, int order, int deriv,
                                 double delta);

}  // namespace wrft::scoring
