#pragma once
/// @file
/// The 6-DOF quadrotor as a rigid body with thrust and body torques as inputs, ZYX Euler
/// angles (Mahony, Kumar & Corke, "Multirotor aerial vehicles: modeling, estimation, and
/// control of quadrotor", IEEE Robotics & Automation Magazine 19(3), 2012; Luukkonen,
/// "Modelling and control of quadcopter", Aalto University, 2011), with Luukkonen's parameters.
/// Equations: `docs/equations.md#quadrotor`.

#include "hosm/core/config_error.hpp"

#include <Eigen/Core>

#include <cmath>
#include <concepts>

namespace hosm {

/// The parameters of Quadrotor. Defaults: Luukkonen 2011, Table 1 (values he takes from
/// Bresciani 2008): m = 0.468 kg, I_xx = I_yy = 4.856·10⁻³ kg·m², I_zz = 8.801·10⁻³ kg·m²,
/// translational drag A_x = A_y = A_z = 0.25 kg/s, g = 9.81 m/s². (Quoted from the report as
/// reproduced in public implementations; the rotor constants k, b, l are not needed here, the
/// inputs being thrust and torques.)
template <std::floating_point S>
struct QuadrotorParameters {
  S mass = S(0.468);          ///< m [kg]
  S inertia_x = S(4.856e-3);  ///< I_xx [kg·m²]
  S inertia_y = S(4.856e-3);  ///< I_yy [kg·m²]
  S inertia_z = S(8.801e-3);  ///< I_zz [kg·m²]
  S drag = S(0.25);           ///< A [kg/s], the same on x, y, z
  S gravity = S(9.81);        ///< g [m/s²]
};

/// The quadrotor, earth frame with z up, body rates ω = (p, q, r), ZYX Euler angles
/// (φ, θ, ψ) (Mahony, Kumar & Corke 2012; Luukkonen 2011):
///
///     m·ξ̈ = −m·g·e3 + T·R(φ, θ, ψ)·e3 − A·ξ̇
///     (φ̇, θ̇, ψ̇) = W(φ, θ)⁻¹·ω
///     I·ω̇ = −ω × (I·ω) + τ
///
/// R·e3 = (cψ·sθ·cφ + sψ·sφ, sψ·sθ·cφ − cψ·sφ, cθ·cφ); W⁻¹ rows (1, sφ·tθ, cφ·tθ),
/// (0, cφ, −sφ), (0, sφ/cθ, cφ/cθ); I = diag(I_xx, I_yy, I_zz). State (x, y, z, ẋ, ẏ, ż, φ, θ,
/// ψ, p, q, r), input (T, τ_φ, τ_θ, τ_ψ) [N, N·m ×3] (rotor speeds and the rotor gyroscopic
/// torque are left out), output the full state. Singular at θ = ±π/2 (Euler angles).
/// Underactuated (4 inputs, 6 DOF). Relative degree 2 from T to z (where cos φ·cos θ ≠ 0) and
/// from τ to (φ, θ, ψ); 4 from τ_θ, τ_φ to x, y near hover (through the tilt of the thrust).
/// Parameters cited in QuadrotorParameters. Models Plant.
template <std::floating_point S>
class Quadrotor {
 public:
  /// The scalar type.
  using scalar_type = S;
  /// (x, y, z, ẋ, ẏ, ż, φ, θ, ψ, p, q, r).
  using state_type = Eigen::Matrix<S, 12, 1>;
  /// (T, τ_φ, τ_θ, τ_ψ).
  using input_type = Eigen::Matrix<S, 4, 1>;
  /// The full state.
  using output_type = state_type;
  /// The parameters.
  using parameters_type = QuadrotorParameters<S>;
  /// Relative degree from T to z and from τ to the angles.
  static constexpr int relative_degree = 2;

  /// Preconditions as in `check` (else std::invalid_argument).
  explicit Quadrotor(parameters_type p = parameters_type{}, state_type x0 = state_type::Zero())
      : p_(p), x0_(x0) {
    enforce(check(p, x0));
  }
  /// The check the constructor enforces, without throwing: m, I_xx, I_yy, I_zz finite and > 0;
  /// A and g finite and ≥ 0; x0 finite.
  [[nodiscard]] static ConfigStatus check(const parameters_type& p,
                                          const state_type& x0 = state_type::Zero()) noexcept {
    constexpr const char* c = "Quadrotor";
    ConfigStatus s = config::first_error(
        config::positive(c, "mass", p.mass), config::positive(c, "inertia_x", p.inertia_x),
        config::positive(c, "inertia_y", p.inertia_y),
        config::positive(c, "inertia_z", p.inertia_z), config::non_negative(c, "drag", p.drag),
        config::non_negative(c, "gravity", p.gravity));
    for (int i = 0; s.ok() && i < 12; ++i) s = config::finite(c, "x0", x0[i]);
    return s;
  }

  /// x(0).
  [[nodiscard]] state_type initial_state() const noexcept { return x0_; }
  /// dx/dt from the rigid-body equations (class comment).
  [[nodiscard]] state_type derivative(S, const state_type& x, const input_type& u) const noexcept {
    const S cf = std::cos(x[6]), sf = std::sin(x[6]);
    const S ct = std::cos(x[7]), st = std::sin(x[7]);
    const S cp = std::cos(x[8]), sp = std::sin(x[8]);
    const S a = u[0] / p_.mass, d = p_.drag / p_.mass;
    const S wp = x[9], wq = x[10], wr = x[11];
    const S Ix = p_.inertia_x, Iy = p_.inertia_y, Iz = p_.inertia_z;
    state_type dx;
    dx << x[3], x[4], x[5],                                  //
        a * (cp * st * cf + sp * sf) - d * x[3],             //
        a * (sp * st * cf - cp * sf) - d * x[4],             //
        a * ct * cf - p_.gravity - d * x[5],                 //
        wp + (sf * wq + cf * wr) * st / ct,                  //
        cf * wq - sf * wr,                                   //
        (sf * wq + cf * wr) / ct,                            //
        ((Iy - Iz) * wq * wr + u[1]) / Ix,                   //
        ((Iz - Ix) * wr * wp + u[2]) / Iy,                   //
        ((Ix - Iy) * wp * wq + u[3]) / Iz;
    return dx;
  }
  /// The full state.
  [[nodiscard]] output_type output(S, const state_type& x) const noexcept { return x; }

  /// The thrust that holds hover, m·g.
  [[nodiscard]] S hover_thrust() const noexcept { return p_.mass * p_.gravity; }
  /// The rotational kinetic energy ½·ωᵀIω.
  [[nodiscard]] S rotational_energy(const state_type& x) const noexcept {
    return S(0.5) * (p_.inertia_x * x[9] * x[9] + p_.inertia_y * x[10] * x[10] +
                     p_.inertia_z * x[11] * x[11]);
  }
  /// The parameters.
  [[nodiscard]] const parameters_type& parameters() const noexcept { return p_; }

 private:
  parameters_type p_;
  state_type x0_;
};

}  // namespace hosm
