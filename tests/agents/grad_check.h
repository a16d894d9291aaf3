// Central finite differences for the nn gradient tests.
//
// For each parameter p_i: n_i = (L(p + h e_i) - L(p - h e_i)) / (p_i⁺ - p_i⁻), where p_i± are
// the values actually stored after adding ±h (in float they are rounded, and dividing by the
// stored difference instead of 2h removes that error). The loss is always returned as a
// double. A component's error is |a_i - n_i| / max(|n_i|, floor · max_k |n_k|): relative for
// components of ordinary size, measured against the largest component for those near zero.
// The check fails when the worst error exceeds the tolerance, and also when every numeric
// component is zero (a check of nothing).
//
// DOCKSIM_GRADCHECK_VERBOSE=1 prints every check's worst error.
//
// Tolerances used throughout (see README.md):
//   double: h = 1e-5, tol = 1e-6, floor 1e-3. Truncation (~h²·|L'''|) and rounding
//           (~1e-16·|L|/h) are both ~1e-10 here; observed worst errors ~2e-7.
//   float:  h = 1e-3, tol = 2e-2, floor 5e-2. Float rounding of the loss (up to ~5e-4
//           absolute, with Eigen's vectorised tanh) dominates; observed worst ~7e-3. The
//           float code is also compared with the double code's analytic gradient at the same
//           parameters (tests named ...FloatMatchesDouble), to 1e-5 of the largest component.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "docksim/agents/nn/tensor.h"

namespace docksim::nn::testing {

template <typename T>
struct Tol;
template <>
struct Tol<double> {
  static constexpr double h = 1e-5;
  static constexpr double tol = 1e-6;
  static constexpr double floor = 1e-3;
};
template <>
struct Tol<float> {
  static constexpr double h = 1e-3;
  static constexpr double tol = 2e-2;
  static constexpr double floor = 5e-2;
};

struct GradCheck {
  double worst = 0.0;         // worst error, as defined above
  Index worst_index = -1;
  double analytic_at_worst = 0.0;
  double numeric_at_worst = 0.0;
  double max_abs_numeric = 0.0;
  Index count = 0;
};

// loss() is evaluated with params[i] perturbed in place (and restored).
template <typename T>
GradCheck check_gradient(const std::function<double()>& loss, T* params, const T* analytic,
                         Index n, double h = Tol<T>::h, double floor = Tol<T>::floor) {
  std::vector<double> num(static_cast<size_t>(n));
  for (Index i = 0; i < n; ++i) {
    const T saved = params[i];
    params[i] = static_cast<T>(saved + h);
    const double up = static_cast<double>(params[i]);
    const double lp = loss();
    params[i] = static_cast<T>(saved - h);
    const double down = static_cast<double>(params[i]);
    const double lm = loss();
    params[i] = saved;
    num[static_cast<size_t>(i)] = (lp - lm) / (up - down);
  }
  GradCheck r;
  r.count = n;
  for (double v : num) r.max_abs_numeric = std::max(r.max_abs_numeric, std::abs(v));
  for (Index i = 0; i < n; ++i) {
    const double a = analytic[i], v = num[static_cast<size_t>(i)];
    const double err = std::abs(a - v) / std::max(std::abs(v), floor * r.max_abs_numeric);
    if (err > r.worst || r.worst_index < 0) {
      r.worst = err;
      r.worst_index = i;
      r.analytic_at_worst = a;
      r.numeric_at_worst = v;
    }
  }
  return r;
}

inline ::testing::AssertionResult grad_ok(const GradCheck& r, double tol) {
  std::ostringstream s;
  s << "worst error " << r.worst << " (tol " << tol << ") at index " << r.worst_index << " of "
    << r.count << ": analytic " << r.analytic_at_worst << ", numeric " << r.numeric_at_worst
    << "; max |numeric| " << r.max_abs_numeric;
  if (std::getenv("DOCKSIM_GRADCHECK_VERBOSE")) std::printf("  [grad check] %s\n", s.str().c_str());
  if (r.count == 0 || r.max_abs_numeric == 0.0)
    return ::testing::AssertionFailure() << "vacuous check (all numeric gradients zero); " << s.str();
  if (!(r.worst <= tol)) return ::testing::AssertionFailure() << s.str();
  return ::testing::AssertionSuccess() << s.str();
}

// Σ_ij C_ij M_ij in double: a generic scalar "loss" of a batch output, with dL/dM = C.
template <typename A, typename B>
double weighted_sum(const A& C, const B& M) {
  double s = 0.0;
  for (Index j = 0; j < M.cols(); ++j)
    for (Index i = 0; i < M.rows(); ++i)
      s += static_cast<double>(C(i, j)) * static_cast<double>(M(i, j));
  return s;
}

}  // namespace docksim::nn::testing
