#pragma once
// A chain of r integrators σ^{(r)} = u + d(t), |d| ≤ C, for the arbitrary-order laws' tests
// (tests/controllers/test_nested_hosm.cpp, test_quasi_continuous_hosm.cpp): the law runs once
// per sample period T and its u is held over the sample; the plant is integrated exactly over
// N sub-steps τ = T/N with d evaluated at the start of each sub-step (so the disturbance the
// plant sees is piecewise constant and still bounded by C). Times are t = k·T from the integer
// sample counter.
#include <hosm/analysis/accuracy_order.hpp>
#include <hosm/core/sample.hpp>

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

namespace hosm::test {

/// What one closed-loop run measured.
template <int R>
struct ChainRun {
  /// The first t_k from which |σ| stayed ≤ band to the end (the run's length if never).
  double settling_time = 0.0;
  /// sup |σ^{(i)}| over the samples t_k ≥ measure_from.
  std::array<double, R> steady{};
  /// Whether every state stayed finite.
  bool finite = true;
};

/// Exact step of the chain over τ with the constant input v.
template <int R>
void chain_step(std::array<double, R>& x, double v, double tau) {
  std::array<double, R> next{};
  for (int j = 0; j < R; ++j) {
    double sum = 0.0;
    double term = 1.0;  // τ^{k−j}/(k−j)!
    for (int k = j; k < R; ++k) {
      sum += x[static_cast<std::size_t>(k)] * term;
      term *= tau / static_cast<double>(k - j + 1);
    }
    next[static_cast<std::size_t>(j)] = sum + v * term;
  }
  x = next;
}

/// Runs `control(x_k, sample)` → u_k (held) on the chain from x0 for `duration` at period T.
template <int R, class Control, class Disturbance>
ChainRun<R> run_chain(Control&& control, Disturbance&& d, std::array<double, R> x0, double T,
                      double duration, double band, double measure_from, int substeps = 4) {
  ChainRun<R> run;
  std::array<double, R> x = x0;
  const auto samples = static_cast<std::int64_t>(std::llround(duration / T));
  const double tau = T / substeps;
  std::int64_t last_outside = -1;
  for (std::int64_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * T;
    if (std::fabs(x[0]) > band) last_outside = k;
    if (t >= measure_from)
      for (std::size_t i = 0; i < std::size_t{R}; ++i)
        run.steady[i] = std::max(run.steady[i], std::fabs(x[i]));
    const double u = control(x, Sample<double>{k, t, x[0], T});
    for (int n = 0; n < substeps; ++n) chain_step<R>(x, u + d(t + n * tau), tau);
    for (double xi : x) run.finite = run.finite && std::isfinite(xi);
  }
  run.settling_time = static_cast<double>(last_outside + 1) * T;
  return run;
}

/// A T sweep: the accuracy order of each sup |σ^{(i)}| (hosm::analysis::accuracy_order), and the
/// worst settling time of the runs.
template <int R>
struct Sweep {
  /// slopes[i]: the fitted order of sup |σ^{(i)}| against T (theory: r − i).
  std::array<double, R> slopes{};
  /// The largest settling time over the sweep.
  double max_settling = 0.0;
  /// Every run stayed finite.
  bool finite = true;
  /// sup |σ^{(i)}| of each run.
  std::vector<std::array<double, R>> steady;
};

/// Runs `run(T)` (→ ChainRun<R>) for each T and fits the orders.
template <int R, class Run>
Sweep<R> sweep_periods(const std::vector<double>& periods, Run&& run) {
  Sweep<R> out;
  for (double T : periods) {
    const ChainRun<R> r = run(T);
    out.max_settling = std::max(out.max_settling, r.settling_time);
    out.finite = out.finite && r.finite;
    out.steady.push_back(r.steady);
  }
  for (std::size_t i = 0; i < std::size_t{R}; ++i) {
    std::vector<double> acc;
    for (const auto& s : out.steady) acc.push_back(s[i]);
    out.slopes[i] = hosm::analysis::accuracy_order(std::span<const double>(periods),
                                                   std::span<const double>(acc));
  }
  return out;
}

/// Checks every fitted order against the theory r − i, within 0.1·(r − i) + 0.05 (the measured
/// orders of the tests' sweeps are 0.92…1.04 times r − i; the lowest ratios are at r = 4, 5).
template <int R>
void check_orders(const Sweep<R>& sw) {
  for (int i = 0; i < R; ++i) {
    const double theory = R - i;
    INFO("order of sup |sigma^(" << i << ")|, r = " << R);
    CHECK_THAT(sw.slopes[static_cast<std::size_t>(i)],
               Catch::Matchers::WithinAbs(theory, 0.1 * theory + 0.05));
  }
}

/// The full-state control of an arbitrary-order law: u_k = law.control(σ, σ̇, …) at the exact
/// plant state x_k (no differentiator).
template <class Law>
auto full_state(const Law& law) {
  return [&law](const std::array<double, Law::order>& x, const Sample<double>&) {
    return law.control(x);
  };
}

/// The output-feedback control of a law: u_k = law.output(σ_k) (its differentiator's
/// estimates), then law.advance(σ_k, u_k).
template <class Law>
auto output_feedback(Law& law) {
  return [&law](const std::array<double, Law::order>&, const Sample<double>& s) {
    const double u = law.output(s);
    law.advance(s, u);
    return u;
  };
}

/// The bounded disturbance of the tests: d(t) = C·sin(2t).
inline auto sine_disturbance(double C) {
  return [C](double t) { return C * std::sin(2.0 * t); };
}

/// x0 = (σ0, 0, …, 0).
template <int R>
std::array<double, R> start_at(double sigma0) {
  std::array<double, R> x{};
  x[0] = sigma0;
  return x;
}

/// The tests' standard sweep: `law` with the full state on σ^{(r)} = u + 0.5·sin 2t from
/// σ(0) = 1, T = 8, 4, 2, 1 ms, for `duration`; sup |σ^{(i)}| from `measure_from` on, settling
/// into |σ| ≤ 0.01.
template <class Law>
Sweep<Law::order> sweep_full_state(const Law& law, double duration, double measure_from) {
  constexpr int R = Law::order;
  return sweep_periods<R>({0.008, 0.004, 0.002, 0.001}, [&](double T) {
    return run_chain<R>(full_state(law), sine_disturbance(0.5), start_at<R>(1.0), T, duration,
                        1e-2, measure_from);
  });
}

}  // namespace hosm::test
