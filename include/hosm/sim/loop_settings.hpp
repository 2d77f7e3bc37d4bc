#pragma once
/// @file
/// The settings of a sampled-data loop (sim/sampled_data_loop.hpp) that are accepted by the
/// plain range checks but cannot work: sub-steps so many that one step takes seconds or
/// τ = T/N is lost in the rounding of the scalar type, sample periods outside the range the
/// scalar type resolves, and horizons whose sample count loses t_k's precision or would run
/// for hours. SampledDataLoop calls these checks from its constructor (and its `check` for
/// `try_make`) and from `check_horizon`; they are separate functions so that a tool can
/// check settings before building a loop.
///
/// The ceilings (all documented in README "Guarantees"):
///   substeps           1 … 10⁶ per sample (max_substeps): 10⁶ Euler sub-steps of the paper's
///                      plant take ~10–30 ms, more is a mistyped setting;
///   τ = T/N            ≥ 8·ε seconds (ε = numeric_limits<S>::epsilon(): 1.8e-15 s in double,
///                      9.5e-7 s in float), so that a state of magnitude ~1 moving at a unit
///                      rate still moves by several ulp per sub-step (a float loop with
///                      τ = 10⁻⁹ s froze: x + τ·ẋ == x);
///   T                  ≤ 1/(8·ε) seconds (5.6e14 s in double, 1.0e6 s in float);
///   horizon tf         at most 1/ε samples (4.5e15 in double, 8.4e6 in float), so that
///                      t_k = k·T keeps a rounding error below one sample period, and at most
///                      max_run_substeps = 10¹¹ plant sub-steps (samples × N) in one run
///                      (about an hour at ~30 ns per sub-step).
/// These assume time in seconds and states of order 1; a plant scaled otherwise should be
/// rescaled rather than pushed against them.
/// Equations: `docs/equations.md#loop-settings`.

#include "hosm/core/config_error.hpp"

#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>

namespace hosm {

/// Ceilings of the loop settings (see the file comment).
namespace loop_limits {
/// Most sub-steps N per sample: 10⁶ Euler sub-steps of the paper's plant take ~10–30 ms.
inline constexpr int max_substeps = 1'000'000;
/// Most plant sub-steps (samples × N) in one run: 10¹¹, about an hour at ~30 ns each.
inline constexpr double max_run_substeps = 1e11;
}  // namespace loop_limits

/// The sub-step count and sample period of a loop in scalar type S: 1 ≤ N ≤ max_substeps,
/// T finite, > 0 and ≤ 1/(8·ε), τ = T/N ≥ 8·ε.
template <std::floating_point S>
[[nodiscard]] inline ConfigStatus check_loop_timing(S sample_period, int substeps) noexcept {
  constexpr double eps = static_cast<double>(std::numeric_limits<S>::epsilon());
  constexpr bool is_float = sizeof(S) <= sizeof(float);
  const double T = static_cast<double>(sample_period);
  const double tau = T / static_cast<double>(substeps > 0 ? substeps : 1);
  return config::first_error(
      config::require(substeps >= 1 && substeps <= loop_limits::max_substeps, "SampledDataLoop",
                      "substeps", static_cast<double>(substeps),
                      ">= 1 and at most 1e6 (hosm/sim/loop_settings.hpp)"),
      config::positive("SampledDataLoop", "sample_period", sample_period),
      config::require(T <= 1.0 / (8.0 * eps), "SampledDataLoop", "sample_period", T,
                      is_float ? "at most 1/(8*epsilon) = 1.0e6 s in float (larger periods "
                                 "leave the states no resolution)"
                               : "at most 1/(8*epsilon) = 5.6e14 s in double (larger periods "
                                 "leave the states no resolution)"),
      config::require(tau >= 8.0 * eps, "SampledDataLoop", "sample_period / substeps", tau,
                      is_float ? ">= 8*epsilon = 9.5e-7 s in float: a shorter sub-step is lost "
                                 "in the rounding of x + tau*dx/dt (use fewer sub-steps or "
                                 "double)"
                               : ">= 8*epsilon = 1.8e-15 s in double: a shorter sub-step is "
                                 "lost in the rounding of x + tau*dx/dt (use fewer sub-steps)"));
}

/// The horizon tf of `run(tf)` from the current sample 0 for a loop of period T and N
/// sub-steps in scalar type S: tf finite and ≥ 0, at most 1/ε samples (t_k = k·T resolved to
/// better than one period) and 2⁶² (the counter), and at most max_run_substeps sub-steps.
template <std::floating_point S>
[[nodiscard]] inline ConfigStatus check_loop_horizon(S sample_period, int substeps,
                                                     S tf) noexcept {
  constexpr double eps = static_cast<double>(std::numeric_limits<S>::epsilon());
  constexpr bool is_float = sizeof(S) <= sizeof(float);
  const ConfigStatus s = config::non_negative("SampledDataLoop", "tf", tf);
  if (!s.ok()) return s;
  const double samples = static_cast<double>(tf) / static_cast<double>(sample_period);
  return config::first_error(
      config::require(samples <= 0x1p62, "SampledDataLoop", "tf", static_cast<double>(tf),
                      "finite, >= 0 and at most 2^62 sample periods"),
      config::require(samples <= 1.0 / eps, "SampledDataLoop", "tf", static_cast<double>(tf),
                      is_float ? "at most 1/epsilon = 8.4e6 sample periods in float (t_k = k*T "
                                 "would round by more than T)"
                               : "at most 1/epsilon = 4.5e15 sample periods in double (t_k = "
                                 "k*T would round by more than T)"),
      config::require(samples * static_cast<double>(substeps) <= loop_limits::max_run_substeps,
                      "SampledDataLoop", "tf", static_cast<double>(tf),
                      "at most 1e11 plant sub-steps (tf/T * substeps) in one run "
                      "(hosm/sim/loop_settings.hpp)"));
}

}  // namespace hosm
