#pragma once
/// @file
/// Explicit (forward) Euler sub-step, the integrator of the paper's Section VII
/// (τ = 10⁻⁵ s under a T = 10⁻³ s zero-order hold).
/// Equations: `docs/equations.md#integrators`.

#include <concepts>

namespace hosm {

/// Explicit Euler: x(t + h) ≈ x + h·rhs(t, x). Global order 1.
struct Euler {
  /// Global order of accuracy.
  static constexpr int order = 1;
  /// The integrator's name in CSV files and tables.
  static constexpr const char* name = "euler";

  /// x + h·rhs(t, x).
  template <class Rhs, class X, std::floating_point S>
  [[nodiscard]] static X step(const Rhs& rhs, S t, const X& x, S h) {
    return x + h * rhs(t, x);
  }
};

}  // namespace hosm
