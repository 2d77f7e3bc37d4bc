#pragma once
/// @file
/// Explicit (forward) Euler, the one tag for every place hosm steps forward with Euler:
/// the plant sub-step of a SampledDataLoop (the integrator of the paper's Section VII,
/// τ = 10⁻⁵ s under a T = 10⁻³ s zero-order hold), the discretization of a law's states
/// (no per-sample solve), and the sampling of the Levant differentiator (no Taylor terms).
/// Equations: `docs/equations.md#integrators`, `docs/equations.md#implicit-euler`,
/// `docs/equations.md#levant-sampling`.

#include <concepts>

namespace hosm {

/// Explicit Euler, x(t + h) ≈ x + h·ẋ(t, x), global order 1. One tag, three roles:
/// - **integrator** (the `Integrator` concept, SampledDataLoop's sub-step, the default):
///   `step(rhs, t, x, h)` = x + h·rhs(t, x);
/// - **discretization of a law** (FirstOrderSMC, BoundaryLayer, … ; the default): u_k from σ_k,
///   the states advanced with σ_k, no per-sample solve (`implicit`, `estimates_disturbance`
///   false; the implicit alternatives are in controllers/discretization.hpp);
/// - **sampling of the Levant differentiator**: z_{k+1} = z_k + T·ż(t_k), without the Taylor
///   terms of `HomogeneousDiscrete` (`taylor_terms` false).
struct ExplicitEuler {
  /// Global order of accuracy (as an integrator).
  static constexpr int order = 1;
  /// The name in CSV files, tables and the examples' `--integrator` option.
  static constexpr const char* name = "euler";
  /// As a law's discretization: evaluates the law at σ_k (no per-sample solve).
  static constexpr bool implicit = false;
  /// As a law's discretization: no disturbance estimate.
  static constexpr bool estimates_disturbance = false;
  /// As the differentiator's sampling: no Taylor terms.
  static constexpr bool taylor_terms = false;

  /// x + h·rhs(t, x).
  template <class Rhs, class X, std::floating_point S>
  [[nodiscard]] static X step(const Rhs& rhs, S t, const X& x, S h) {
    return x + h * rhs(t, x);
  }
};

}  // namespace hosm
