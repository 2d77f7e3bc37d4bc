// Tests for hosm/filters/filter_cascade.hpp: two filters in series and the paper's cascade of
// eq. (16), f̂_smooth = z1.

// This file compares a vector cascade with scalar ones over 3000 samples to 1e-12. The
// sign(J) switching amplifies a one-ulp difference, so the comparison needs IEEE-reproducible
// arithmetic: no fused multiply-add contraction (which -march=native on x86-64, or any aarch64
// build, would otherwise apply differently to the two sides). The pragmas keep it off for
// this file only.
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

#include <hosm/core/concepts.hpp>
#include <hosm/filters/filter_cascade.hpp>
#include <hosm/paper/laws.hpp>

#include "../support/approx.hpp"
#include "../support/channelwise.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace {

using hosm::FilterCascade;
using hosm::NonlinearManifoldFilter;
using hosm::SuperTwistingFilter;
using hosm::test::close_to;

/// y_{k+1} = y_k + x_k, logging the inputs (a discrete integrator).
struct Accumulator {
  using signal_type = double;
  std::vector<double>* inputs;
  double y = 0.0;
  double output() const { return y; }
  void advance(const double& x, double) {
    inputs->push_back(x);
    y += x;
  }
  void reset() { y = 0.0; }
};

static_assert(hosm::Filter<FilterCascade<Accumulator, Accumulator>>);
static_assert(hosm::Filter<hosm::PaperFilterCascade<double>>);
static_assert(hosm::Filter<hosm::PaperFilterCascade<Eigen::Vector4f>>);

/// A smooth test signal, |x''| = 0.075.
double smooth(double t) { return 0.5 + 0.3 * std::sin(0.5 * t); }

struct Smoothness {
  double input_d2;   // max |x_{k+2} − 2x_{k+1} + x_k| over the second half
  double output_d2;  // the same for y = z1
  double error;      // max |z1 − smooth(t_k)| over the second half
};

/// The paper cascade fed with smooth(t) plus a ±a square wave at the Nyquist rate 1/(2T).
Smoothness chatter_response(double T, double a, double tf) {
  auto filter = hosm::paper::paper_filter_cascade<double>();
  const auto n = static_cast<std::int64_t>(std::llround(tf / T));
  std::vector<double> x(static_cast<std::size_t>(n));
  std::vector<double> y(static_cast<std::size_t>(n));
  for (std::int64_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * T;
    const auto i = static_cast<std::size_t>(k);
    x[i] = smooth(t) + (k % 2 == 0 ? a : -a);
    y[i] = filter.output();
    filter.advance(x[i], T);
  }
  Smoothness s{0.0, 0.0, 0.0};
  for (auto i = static_cast<std::size_t>(n / 2); i + 2 < x.size(); ++i) {
    s.input_d2 = std::max(s.input_d2, std::fabs(x[i + 2] - 2.0 * x[i + 1] + x[i]));
    s.output_d2 = std::max(s.output_d2, std::fabs(y[i + 2] - 2.0 * y[i + 1] + y[i]));
    s.error = std::max(s.error, std::fabs(y[i] - smooth(static_cast<double>(i) * T)));
  }
  return s;
}

}  // namespace

TEST_CASE("FilterCascade: one Euler step of the joint system, stage 2 fed with stage 1's prior "
          "output",
          "[filters][filter_cascade]") {
  std::vector<double> first_inputs;
  std::vector<double> second_inputs;
  FilterCascade cascade(Accumulator{&first_inputs}, Accumulator{&second_inputs});
  cascade.advance(1.0, 0.1);  // first: 0 → 1, second fed 0
  cascade.advance(2.0, 0.1);  // first: 1 → 3, second fed 1
  cascade.advance(4.0, 0.1);  // first: 3 → 7, second fed 3
  REQUIRE(first_inputs == std::vector<double>{1.0, 2.0, 4.0});
  REQUIRE(second_inputs == std::vector<double>{0.0, 1.0, 3.0});
  REQUIRE(cascade.output() == 4.0);
  REQUIRE(cascade.first().output() == 7.0);
  cascade.reset();
  REQUIRE(cascade.output() == 0.0);
  REQUIRE(cascade.first().output() == 0.0);
}

TEMPLATE_TEST_CASE("paper_filter_cascade: SuperTwistingFilter{1.5, 2} then "
                   "NonlinearManifoldFilter{0.2, 10, 5}, stepped as eq. (16)",
                   "[filters][filter_cascade]", float, double) {
  using S = TestType;
  auto cascade = hosm::paper::paper_filter_cascade<S>();
  SuperTwistingFilter<S> stage1(S(1.5), S(2));
  NonlinearManifoldFilter<S> stage2(S(0.2), S(10), S(5));
  const S T = S(1e-3);
  for (int k = 0; k < 2000; ++k) {
    const S t = static_cast<S>(k) * T;
    const S x = std::sin(S(2) * t) + (k % 2 == 0 ? S(0.01) : S(-0.01));
    // f̂_smooth,k = z1 is read before the step; both stages then step from their prior
    // states, stage 2 toward z3_k.
    REQUIRE(cascade.output() == stage2.output());
    const S z3 = stage1.output();
    stage1.advance(x, T);
    stage2.advance(z3, T);
    cascade.advance(x, T);
  }
  REQUIRE(cascade.first().z3() == stage1.z3());
  REQUIRE(cascade.second().z2() == stage2.z2());
  REQUIRE(cascade.output() != S(0));
}

TEST_CASE("paper_filter_cascade: J -> 0 and z1 -> its input in finite time",
          "[filters][filter_cascade][convergence]") {
  // A smooth input (|x''| small against λ0 = 2 and k2 = 5): the manifold J of stage 2 and the
  // output error both settle at times that do not move with T (finite time), to a residual
  // that is O(T²).
  struct Run {
    double manifold_time = 0.0;
    double output_time = 0.0;
    double steady_J = 0.0;
    double steady_error = 0.0;
  };
  const auto run = [](double T) {
    auto filter = hosm::paper::paper_filter_cascade<double>();
    const auto n = static_cast<std::int64_t>(std::llround(40.0 / T));
    Run r;
    for (std::int64_t k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * T;
      filter.advance(smooth(t), T);
      const double J = std::fabs(filter.second().manifold());
      const double e = std::fabs(filter.output() - smooth(t + T));
      if (J > 1e-3) r.manifold_time = t + T;
      if (e > 1e-2) r.output_time = t + T;
      if (t >= 20.0) {
        r.steady_J = std::max(r.steady_J, J);
        r.steady_error = std::max(r.steady_error, e);
      }
    }
    return r;
  };
  const Run coarse = run(1e-3);
  const Run fine = run(5e-4);
  CAPTURE(coarse.manifold_time, coarse.output_time, coarse.steady_J, coarse.steady_error,
          fine.manifold_time, fine.output_time, fine.steady_J, fine.steady_error);
  REQUIRE(coarse.manifold_time < 2.0);
  REQUIRE(coarse.output_time < 5.0);
  REQUIRE_THAT(fine.manifold_time, close_to(coarse.manifold_time, 0.05));
  REQUIRE_THAT(fine.output_time, close_to(coarse.output_time, 0.05));
  REQUIRE(coarse.steady_J < 1e-4);
  REQUIRE(coarse.steady_error < 1e-4);
  REQUIRE(coarse.steady_J / fine.steady_J > 3.0);
  REQUIRE(coarse.steady_error / fine.steady_error > 3.0);
}

TEST_CASE("paper_filter_cascade: the output is smooth when the input chatters at the Nyquist "
          "rate",
          "[filters][filter_cascade][smoothness]") {
  // Input: smooth(t) ± T, a square wave at 1/(2T) of amplitude O(T) — the chattering of the
  // observer's f̂. Its second difference is 4T, i.e. |x''| ~ 4/T; the output's must be O(T²)
  // (it falls about fourfold when T halves), so the ratio output/input is O(T).
  const Smoothness coarse = chatter_response(1e-3, 1e-3, 40.0);
  const Smoothness fine = chatter_response(5e-4, 5e-4, 40.0);
  const double ratio_coarse = coarse.output_d2 / coarse.input_d2;
  const double ratio_fine = fine.output_d2 / fine.input_d2;
  CAPTURE(coarse.input_d2, coarse.output_d2, ratio_coarse, coarse.error, fine.input_d2,
          fine.output_d2, ratio_fine, fine.error);
  REQUIRE_THAT(coarse.input_d2, close_to(4e-3, 1e-3));
  REQUIRE(ratio_coarse < 0.05);
  REQUIRE(coarse.output_d2 / fine.output_d2 > 3.0);  // O(T²)
  REQUIRE(ratio_coarse / ratio_fine > 1.5);          // O(T)
  // And it still tracks the smooth part to O(T), the chatter's own size.
  REQUIRE(coarse.error < 2e-3);
  REQUIRE(fine.error < coarse.error);
}

TEST_CASE("paper_filter_cascade: a vector signal gives the scalar result per channel",
          "[filters][filter_cascade][vector]") {
  using V = Eigen::Vector2d;
  auto vec = hosm::paper::paper_filter_cascade<V>();
  auto ch0 = hosm::paper::paper_filter_cascade<double>();
  auto ch1 = hosm::paper::paper_filter_cascade<double>();
  constexpr double T = 1e-3;
  for (int k = 0; k < 3000; ++k) {
    const double t = static_cast<double>(k) * T;
    const V x(smooth(t), -1e-300 + (k % 2 == 0 ? 0.1 : -0.1));
    vec.advance(x, T);
    ch0.advance(x[0], T);
    ch1.advance(x[1], T);
    REQUIRE_THAT(vec.output()[0], close_to(ch0.output(), 1e-12, 1e-15));
    REQUIRE_THAT(vec.output()[1], close_to(ch1.output(), 1e-12, 1e-15));
  }
  vec.reset();
  REQUIRE(vec.output() == V::Zero());
  REQUIRE(vec.first().output() == V::Zero());
}

/// A filter with the whole-signal interface only (no channel kernels).
template <class V>
struct FilterWithoutKernels {
  using signal_type = V;
  using scalar_type = hosm::scalar_of<V>;
  SuperTwistingFilter<V> inner{1.5, 2};
  [[nodiscard]] const V& output() const noexcept { return inner.output(); }
  void advance(const V& x, scalar_type T) noexcept { inner.advance(x, T); }
  void reset() noexcept { inner.reset(); }
};

TEMPLATE_TEST_CASE("FilterCascade: the channel kernels run both stages in the whole-signal "
                   "order, bit for bit; a stage without kernels makes the cascade whole-signal "
                   "only",
                   "[filters][filter_cascade][channelwise]", float, double) {
  using V = Eigen::Matrix<TestType, 4, 1>;
  using Cascade = hosm::PaperFilterCascade<V>;
  STATIC_REQUIRE(hosm::ChannelwiseFilter<Cascade>);
  using Mixed = FilterCascade<FilterWithoutKernels<V>, NonlinearManifoldFilter<V>>;
  STATIC_REQUIRE(hosm::Filter<Mixed>);
  STATIC_REQUIRE_FALSE(hosm::ChannelwiseFilter<Mixed>);
  const Cascade cascade = hosm::paper::paper_filter_cascade<V>();
  hosm::test::require_filter_kernels_match(cascade, cascade, [](const Cascade& c) {
    return std::vector<V>{c.first().z3(), c.first().integral(), c.second().z1(),
                          c.second().z2(), c.second().integral(), c.second().manifold()};
  });
}
