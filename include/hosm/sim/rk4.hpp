#pragma once
/// @file
/// Classical fourth-order Runge–Kutta sub-step, the alternative to the paper's Euler.
/// Equations: `docs/equations.md#integrators`.

#include <concepts>

namespace hosm {

/// Classical RK4. Global order 4. Under a zero-order hold every stage sees the same held
/// input (the caller's rhs closes over it), so the hold stays exact.
struct RK4 {
  /// Global order of accuracy.
  static constexpr int order = 4;
  /// The integrator's name in CSV files and tables.
  static constexpr const char* name = "rk4";

  /// One classical RK4 step of size h from (t, x).
  template <class Rhs, class X, std::floating_point S>
  [[nodiscard]] static X step(const Rhs& rhs, S t, const X& x, S h) {
    const S half = h / S{2};
    const X k1 = rhs(t, x);
    const X k2 = rhs(t + half, X(x + half * k1));
    const X k3 = rhs(t + half, X(x + half * k2));
    const X k4 = rhs(t + h, X(x + h * k3));
    return x + (h / S{6}) * X(k1 + S{2} * k2 + S{2} * k3 + k4);
  }
};

}  // namespace hosm
