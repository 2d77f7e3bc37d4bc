#pragma once
/// @file
/// The single-pendulum overhead crane (a cart on a rail, a point-mass payload on a massless rope
/// of fixed length), nonlinear model, its energy and its form ẍ = f1 + b1·F, θ̈ = f2 + b2·F for
/// hierarchical sliding-mode design.
/// Equations: `docs/equations.md#overhead-crane`.

#include "hosm/core/config_error.hpp"

#include <Eigen/Core>

#include <cmath>
#include <concepts>

namespace hosm {

/// A second-order underactuated system in the form of Wang, Yi, Zhao & Liu (IEE Proc. Control
/// Theory Appl. 151(6), 2004): ẋ1 = x2, ẋ2 = f1 + b1·u, ẋ3 = x4, ẋ4 = f2 + b2·u, at one state.
template <std::floating_point S>
struct UnderactuatedAffineForm {
  S f1;  ///< drift of the actuated coordinate's acceleration
  S b1;  ///< input gain of the actuated coordinate
  S f2;  ///< drift of the unactuated coordinate's acceleration
  S b2;  ///< input gain of the unactuated coordinate
};

/// The parameters of OverheadCrane. Defaults [choice]: a laboratory-scale crane, M = 1 kg,
/// m = 0.5 kg, l = 0.5 m, g = 9.81 m/s² (chosen, not copied from a published rig; the model is
/// that of Fang, Dixon, Dawson & Zergeroglu 2003, class comment).
template <std::floating_point S>
struct OverheadCraneParameters {
  S cart_mass = S(1.0);     ///< M [kg], the cart (trolley)
  S payload_mass = S(0.5);  ///< m [kg], the payload, a point mass
  S rope_length = S(0.5);   ///< l [m], fixed
  S gravity = S(9.81);      ///< g [m/s²]
};

/// The overhead crane, from the Lagrangian of a cart at x and a payload at
/// (x + l·sin θ, −l·cos θ), θ the sway from the downward vertical (Fang, Dixon, Dawson &
/// Zergeroglu, "Nonlinear coupling control laws for an underactuated overhead crane system",
/// IEEE/ASME Trans. Mechatronics 8(3), 2003, without friction; the plant of Qian & Yi,
/// "Hierarchical Sliding Mode Control for Under-actuated Cranes", Springer 2016):
///
///     (M + m)·ẍ + m·l·cos θ·θ̈ − m·l·sin θ·θ̇² = F
///     m·l²·θ̈ + m·l·cos θ·ẍ + m·g·l·sin θ = 0
///
/// solved, with D = M + m·sin²θ > 0:
///
///     ẍ = (F + m·sin θ·(l·θ̇² + g·cos θ)) / D
///     θ̈ = −(F·cos θ + m·l·θ̇²·sin θ·cos θ + (M + m)·g·sin θ) / (l·D).
///
/// State (x, ẋ, θ, θ̇), input the force F [N] on the cart, output the full state.
/// Underactuated: one input, two degrees of freedom (x and θ). Relative degree 2 from F to x,
/// and 2 from F to θ wherever cos θ ≠ 0 (F enters θ̈ through −cos θ/(l·D)). Models Plant.
template <std::floating_point S>
class OverheadCrane {
 public:
  /// The scalar type.
  using scalar_type = S;
  /// (x, ẋ, θ, θ̇).
  using state_type = Eigen::Matrix<S, 4, 1>;
  /// F [N].
  using input_type = S;
  /// The full state.
  using output_type = state_type;
  /// The parameters.
  using parameters_type = OverheadCraneParameters<S>;
  /// Relative degree from F to x (and to θ where cos θ ≠ 0).
  static constexpr int relative_degree = 2;

  /// Preconditions as in `check` (else std::invalid_argument).
  explicit OverheadCrane(parameters_type p = parameters_type{},
                         state_type x0 = state_type::Zero())
      : p_(p), x0_(x0) {
    enforce(check(p, x0));
  }
  /// The check the constructor enforces, without throwing: M, m, l, g finite and > 0, x0
  /// finite.
  [[nodiscard]] static ConfigStatus check(const parameters_type& p,
                                          const state_type& x0 = state_type::Zero()) noexcept {
    constexpr const char* c = "OverheadCrane";
    ConfigStatus s = config::first_error(config::positive(c, "cart_mass", p.cart_mass),
                                         config::positive(c, "payload_mass", p.payload_mass),
                                         config::positive(c, "rope_length", p.rope_length),
                                         config::positive(c, "gravity", p.gravity));
    for (int i = 0; s.ok() && i < 4; ++i) s = config::finite(c, "x0", x0[i]);
    return s;
  }

  /// x(0).
  [[nodiscard]] state_type initial_state() const noexcept { return x0_; }
  /// (f1, b1, f2, b2) at x: ẍ = f1 + b1·F, θ̈ = f2 + b2·F (class comment).
  [[nodiscard]] UnderactuatedAffineForm<S> affine_form(const state_type& x) const noexcept {
    const S m = p_.payload_mass;
    const S l = p_.rope_length;
    const S s = std::sin(x[2]);
    const S c = std::cos(x[2]);
    const S d = p_.cart_mass + m * s * s;
    const S w2 = x[3] * x[3];
    return {m * s * (l * w2 + p_.gravity * c) / d, S{1} / d,
            -(m * l * w2 * s * c + (p_.cart_mass + m) * p_.gravity * s) / (l * d), -c / (l * d)};
  }
  /// dx/dt = (ẋ, ẍ, θ̇, θ̈) from the equations of motion (class comment).
  [[nodiscard]] state_type derivative(S, const state_type& x, S force) const noexcept {
    const UnderactuatedAffineForm<S> a = affine_form(x);
    return state_type(x[1], a.f1 + a.b1 * force, x[3], a.f2 + a.b2 * force);
  }
  /// The full state.
  [[nodiscard]] output_type output(S, const state_type& x) const noexcept { return x; }

  /// The mechanical energy ½(M + m)ẋ² + m·l·cos θ·ẋ·θ̇ + ½m·l²·θ̇² + m·g·l·(1 − cos θ) ≥ 0,
  /// with dE/dt = F·ẋ (conserved when F = 0).
  [[nodiscard]] S energy(const state_type& x) const noexcept {
    const S m = p_.payload_mass;
    const S l = p_.rope_length;
    const S c = std::cos(x[2]);
    return S(0.5) * (p_.cart_mass + m) * x[1] * x[1] + m * l * c * x[1] * x[3] +
           S(0.5) * m * l * l * x[3] * x[3] + m * p_.gravity * l * (S{1} - c);
  }
  /// The parameters.
  [[nodiscard]] const parameters_type& parameters() const noexcept { return p_; }

 private:
  parameters_type p_;
  state_type x0_;
};

}  // namespace hosm
