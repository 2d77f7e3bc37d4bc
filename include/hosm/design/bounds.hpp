#pragma once
/// @file
/// What a user states about the plant dσ/dt = f(σ, t) + b·u before choosing gains, and the
/// published conditions a designed gain is checked against.
/// Equations: `docs/equations.md#gain-design`, `docs/equations.md#calibrated-bands`.

#include "hosm/core/config_error.hpp"

#include <cmath>
#include <limits>

namespace hosm::design {

/// The bounds the gain design starts from, for dσ/dt = f(σ, t) + b·u_act (eq. 1 with an input
/// gain b):
///  - L1 ≥ sup|df/dt| along the motion near σ = 0 (the observer's and super-twisting's
///    bound, eqs. 6, 12);
///  - L2 ≥ sup|d²f/dt²| (the filter's bound, eq. 16), needed by filter_cascade and
///    smooth_controller;
///  - T, the sample period [s];
///  - mu, the time constant [s] of an actuator (μ·s + 1)⁻² after the hold (eq. 17), 0 if none;
///  - b_min ≤ b ≤ b_max, the band of the input gain as the controller sees it: the plant's
///    b divided by whatever nominal gain the user already divides the control by (1 when the
///    plant is dσ/dt = f + u). b is taken as constant;
///  - optionally L0 ≥ sup|f| (NaN: not stated). The derivative bounds say nothing about how
///    far the integral states must travel: an integral gain of 2·L1 needs |f|/L1 seconds to
///    reach f. With L0 stated, the observer and the filter are designed for max(L1, L0/1 s)
///    and max(L2, L0/1 s²) (design_L1, design_L2), so that they acquire f within about 1 s.
/// NaN means "not stated".
struct Bounds {
  /// L0 ≥ sup|f|, the size of the disturbance; NaN: not stated.
  double L0 = std::numeric_limits<double>::quiet_NaN();
  /// L1 ≥ sup|df/dt| near the sliding set (required by every design).
  double L1 = std::numeric_limits<double>::quiet_NaN();
  /// L2 ≥ sup|d²f/dt²| (required by filter_cascade and smooth_controller).
  double L2 = std::numeric_limits<double>::quiet_NaN();
  /// Sample period T [s].
  double T = std::numeric_limits<double>::quiet_NaN();
  /// Time constant μ [s] of the actuator (μ·s + 1)⁻² (eq. 17); 0: no actuator.
  double mu = 0.0;
  /// Smallest input gain b the controller may see (> 0).
  double b_min = 1.0;
  /// Largest input gain b the controller may see (≥ b_min).
  double b_max = 1.0;

  /// L1 / b_min: the bound on the derivative of what the observer estimates. With u_applied
  /// = v, dσ/dt = f + b·v = (f + (b − 1)·v) + v, and near the sliding set v ≈ −f/b, so the
  /// observer's disturbance is f/b and its derivative is at most L1/b_min.
  [[nodiscard]] double observed_L1() const noexcept { return L1 / b_min; }
  /// L2 / b_min, the same for the second derivative (what the filter sees).
  [[nodiscard]] double observed_L2() const noexcept { return L2 / b_min; }
  /// L0 / b_min, or 0 when L0 is not stated.
  [[nodiscard]] double observed_L0() const noexcept {
    return L0 == L0 ? L0 / b_min : 0.0;  // NaN: not stated
  }
  /// The bound the observer is designed for: max(L1, L0/t_r)/b_min, t_r = 1 s. An observer
  /// designed for a larger bound than the true one still meets every condition; designing
  /// for L0/t_r makes it acquire a disturbance of size L0 within about t_r, which the
  /// derivative bound alone does not (an integral gain 2·L1 needs |f|/L1 seconds).
  [[nodiscard]] double design_L1() const noexcept {
    const double by_size = observed_L0() / 1.0;
    return observed_L1() > by_size ? observed_L1() : by_size;
  }
  /// The same for the filter: max(L2, L0/t_r²)/b_min.
  [[nodiscard]] double design_L2() const noexcept {
    const double by_size = observed_L0() / 1.0;
    return observed_L2() > by_size ? observed_L2() : by_size;
  }
};

/// Which bounds a design needs.
struct Needs {
  /// The design needs L1.
  bool L1 = true;
  /// The design needs L2 (the filter cascade and the smooth controller do).
  bool L2 = false;
};

/// Checks the bounds a design needs: L1 (and L2 when needed) and T finite and > 0, μ finite and
/// ≥ 0, 0 < b_min ≤ b_max finite, L0 NaN (not stated) or finite and ≥ 0. The error names the bound, e.g.
/// "hosm::design::Bounds: parameter 'L2' must be finite and > 0, got nan".
[[nodiscard]] inline ConfigStatus check(const Bounds& b, Needs needs = {}) noexcept {
  constexpr const char* who = "design::Bounds";
  return config::first_error(
      std::isnan(b.L0) ? config::ok : config::non_negative(who, "L0", b.L0),
      needs.L1 ? config::positive(who, "L1", b.L1) : config::ok,
      needs.L2 ? config::positive(who, "L2", b.L2) : config::ok,
      config::positive(who, "T", b.T), config::non_negative(who, "mu", b.mu),
      config::positive(who, "b_min", b.b_min), config::positive(who, "b_max", b.b_max),
      config::require(b.b_max >= b.b_min, who, "b_max", b.b_max, ">= b_min"));
}

/// One published condition a designed gain satisfies: `text` with its two sides evaluated,
/// `value` (the gain side) against `bound` (the side from the bounds), and where it is from.
struct Condition {
  const char* gain = "";    ///< the gain(s) it constrains, e.g. "rho0"
  const char* text = "";    ///< e.g. "rho0 > L1/b_min"
  const char* source = "";  ///< the publication
  double value = 0.0;       ///< left side, from the gains
  double bound = 0.0;       ///< right side, from the bounds
  bool strict = true;       ///< '>' (else '>='); '<' when `upper`
  bool upper = false;       ///< the condition is value < bound (an upper limit on a gain)

  /// Whether the condition is met: value > bound (value ≥ bound when not strict), or value < bound for an upper limit.
  [[nodiscard]] bool holds() const noexcept {
    if (upper) return value < bound;
    return strict ? value > bound : value >= bound;
  }
  /// Relative margin: value/bound − 1 (0.5: 50 % above the bound), bound/value − 1 for an
  /// upper limit; for a bound of 0, the value itself.
  [[nodiscard]] double margin() const noexcept {
    if (upper) return value != 0.0 ? bound / value - 1.0 : bound;
    return bound != 0.0 ? value / bound - 1.0 : value;
  }
};

/// A predicted band c·L·T^r with its calibration: c was measured on the plant family of
/// tests/design/test_calibration.cpp (design/calibration.hpp says how, and the coverage).
struct Band {
  /// The calibrated constant c (design/calibration.hpp).
  double c = 0.0;
  /// The bound L the band scales with, from the stated bounds (e.g. C + C2).
  double L = 0.0;
  /// The power r of T (2 for |σ|, 1 for the filter stages, n + 1 for a differentiator of order n).
  double r = 2.0;
  /// Sample period T [s].
  double T = 0.0;
  /// Where c comes from (the calibration sweep, its seed and case count).
  const char* calibration = "";

  /// The band c·L·T^r.
  [[nodiscard]] double value() const noexcept { return c * L * std::pow(T, r); }
};

}  // namespace hosm::design
