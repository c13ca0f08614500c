// Least-squares polynomial weights and the interp-mode filter.
#include "scoring/savgol.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

namespace wrft::scoring {

std::vector<double> SavgolWeights(int window, int order, int deriv, double pos, double delta) {
  // Basis (x - pos)^p: the fitted polynomial's deriv-th derivative at pos is deriv! * c_deriv.
  Eigen::MatrixXd V(window, order + 1);
  for (int j = 0; j < window; ++j) {
    for (int p = 0; p <= order; ++p) V(j, p) = std::pow(j - pos, p);
  }
  const Eigen::MatrixXd pinv = V.completeOrthogonalDecomposition().pseudoInverse();
  double factorial = 1.0;
  for (int d = 2; d <= deriv; ++d) factorial *= d;
  const double scale = factorial / std::pow(delta, deriv);
  std::vector<double> w(window);
  for (int j = 0; j < window; ++j) w[j] = deriv <= order ? scale * pinv(deriv, j) : 0.0;
  return w;
}

namespace {

// Per output sample: the first input sample of its window and the weights over the window.
struct SavgolPlan {
  std::vector<int> first;
  std::vector<std::vector<double>> weights;
};

SavgolPlan MakePlan(int n, int window, int order, int deriv, double delta) {
  const int half = window / 2;
  const double center = 0.5 * (window - 1);
  const int start_offset = static_cast<int>(std::floor(center));
  SavgolPlan plan{std::vector<int>(n), std::vector<std::vector<double>>(n)};
  const std::vector<double> interior = SavgolWeights(window, order, deriv, center, delta);
  for (int i = 0; i < n; ++i) {
    if (i < half) {  // polynomial through the first `window` samples
      plan.first[i] = 0;
      plan.weights[i] = SavgolWeights(window, order, deriv, i, delta);
    } else if (i >= n - half) {  // ... through the last `window` samples
      plan.first[i] = n - window;
      plan.weights[i] = SavgolWeights(window, order, deriv, i - (n - window), delta);
    } else {
      plan.first[i] = i - start_offset;
      plan.weights[i] = interior;
    }
  }
  return plan;
}

}  // namespace

std::vector<double> SavgolFilter(const std::vector<double>& y, int window, int order, int deriv,
                                 double delta) {
  const int n = static_cast<int>(y.size());
  if (n == 0) throw std::invalid_argument("SavgolFilter: empty signal");
  window = std::min(window, n);
  if (order >= window) {
    throw std::invalid_argument("SavgolFilter: polynomial order " + std::to_string(order) +
                                " must be less than the window " + std::to_string(window));
  }
  // Scoring filters the same few lengths over and over: plans are cached per thread.
  using Key = std::tuple<int, int, int, int, double>;
  thread_local std::map<Key, SavgolPlan> cache;
  const Key key{n, window, order, deriv, delta};
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, MakePlan(n, window, order, deriv, delta)).first;
  const SavgolPlan& plan = it->second;

  std::vector<double> out(n);
  for (int i = 0; i < n; ++i) {
    double acc = 0.0;
    const std::vector<double>& w = plan.weights[i];
    for (int j = 0; j < window; ++j) acc += w[j] * y[plan.first[i] + j];
    out[i] = acc;
  }
  return out;
}

}  // namespace wrft::scoring
