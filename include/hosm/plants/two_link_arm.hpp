#pragma once
/// @file
/// The planar two-link manipulator of Slotine & Li, *Applied Nonlinear Control*, Prentice Hall,
/// 1991, Section 9.2 (the arm of its adaptive-control example, Example 9.1), moving in the
/// vertical plane: M(q)·q̈ + C(q, q̇)·q̇ + g(q) = τ + d(t).
/// Equations: `docs/equations.md#two-link-arm`.

#include "hosm/core/config_error.hpp"
#include "hosm/plants/double_integrator.hpp"  // NoInputDisturbance

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <concepts>
#include <numbers>
#include <type_traits>
#include <utility>

namespace hosm {

/// The physical parameters of TwoLinkArm. Defaults: Slotine & Li 1991, Section 9.2: m1 = 1 kg,
/// l1 = 1 m, m_e = 2 kg, δ_e = 30°, I1 = 0.12 kg·m², l_c1 = 0.5 m, I_e = 0.25 kg·m²,
/// l_ce = 0.6 m; g0 = 9.81 m/s² (the book's arm is horizontal, g0 = 0 gives it back).
template <std::floating_point S>
struct TwoLinkArmParameters {
  S link1_mass = S(1);                                       ///< m1 [kg]
  S link1_length = S(1);                                     ///< l1 [m]
  S link1_com = S(0.5);                                      ///< l_c1 [m], joint 1 to link 1's centre of mass
  S link1_inertia = S(0.12);                                 ///< I1 [kg·m²], about its centre of mass
  S end_mass = S(2);                                         ///< m_e [kg], link 2 with its load
  S end_com = S(0.6);                                        ///< l_ce [m], joint 2 to its centre of mass
  S end_inertia = S(0.25);                                   ///< I_e [kg·m²], about its centre of mass
  S end_angle = S(30) * std::numbers::pi_v<S> / S(180);      ///< δ_e [rad], its centre of mass off the link's axis
  S gravity = S(9.81);                                       ///< g0 [m/s²], along −y
};

/// The lumped coefficients of the arm's dynamics (Slotine & Li 1991, Sec. 9.2):
/// a1 = I1 + m1·l_c1² + I_e + m_e·l_ce² + m_e·l1², a2 = I_e + m_e·l_ce², a3 = m_e·l1·l_ce·cos δ_e,
/// a4 = m_e·l1·l_ce·sin δ_e; gravity g_a = (m1·l_c1 + m_e·l1)·g0, g_b = m_e·l_ce·g0. Every one
/// may be scaled by one factor (`from(p, scale)`), the way a nominal model with a uniform
/// parameter error is built. Gives M(q), C(q, q̇), g(q) and C·q̇ + g.
template <std::floating_point S>
struct TwoLinkArmCoefficients {
  S a1{};       ///< a1 [kg·m²]
  S a2{};       ///< a2 [kg·m²]
  S a3{};       ///< a3 [kg·m²]
  S a4{};       ///< a4 [kg·m²]
  S g_a{};      ///< (m1·l_c1 + m_e·l1)·g0 [N·m]
  S g_b{};      ///< m_e·l_ce·g0 [N·m]
  S delta_e{};  ///< δ_e [rad] (not scaled)

  /// A joint vector.
  using vector_type = Eigen::Matrix<S, 2, 1>;
  /// A 2×2 matrix.
  using matrix_type = Eigen::Matrix<S, 2, 2>;

  /// The coefficients of `p`, each (but δ_e) multiplied by `scale`.
  [[nodiscard]] static TwoLinkArmCoefficients from(const TwoLinkArmParameters<S>& p,
                                                   S scale = S{1}) noexcept {
    const S m1 = p.link1_mass, l1 = p.link1_length, me = p.end_mass, de = p.end_angle,
            I1 = p.link1_inertia, lc1 = p.link1_com, Ie = p.end_inertia, lce = p.end_com;
    TwoLinkArmCoefficients c;
    c.a1 = scale * (I1 + m1 * lc1 * lc1 + Ie + me * lce * lce + me * l1 * l1);
    c.a2 = scale * (Ie + me * lce * lce);
    c.a3 = scale * me * l1 * lce * std::cos(de);
    c.a4 = scale * me * l1 * lce * std::sin(de);
    c.g_a = scale * (m1 * lc1 + me * l1) * p.gravity;
    c.g_b = scale * me * lce * p.gravity;
    c.delta_e = de;
    return c;
  }
  /// M(q): M11 = a1 + 2a3·cos q2 + 2a4·sin q2, M12 = M21 = a2 + a3·cos q2 + a4·sin q2, M22 = a2.
  [[nodiscard]] matrix_type mass_matrix(const vector_type& q) const noexcept {
    const S c = std::cos(q[1]), s = std::sin(q[1]);
    matrix_type m;
    m << a1 + 2 * a3 * c + 2 * a4 * s, a2 + a3 * c + a4 * s, a2 + a3 * c + a4 * s, a2;
    return m;
  }
  /// C(q, q̇) = [[−h·q̇2, −h·(q̇1 + q̇2)], [h·q̇1, 0]], h = a3·sin q2 − a4·cos q2.
  [[nodiscard]] matrix_type coriolis_matrix(const vector_type& q,
                                            const vector_type& qd) const noexcept {
    const S h = a3 * std::sin(q[1]) - a4 * std::cos(q[1]);
    matrix_type m;
    m << -h * qd[1], -h * (qd[0] + qd[1]), h * qd[0], S{0};
    return m;
  }
  /// g(q): g2 = g_b·cos(q1 + q2 + δ_e), g1 = g_a·cos q1 + g2 (angles from the horizontal).
  [[nodiscard]] vector_type gravity_torque(const vector_type& q) const noexcept {
    const S g2 = g_b * std::cos(q[0] + q[1] + delta_e);
    return vector_type(g_a * std::cos(q[0]) + g2, g2);
  }
  /// C(q, q̇)·q̇ + g(q), written out.
  [[nodiscard]] vector_type bias(const vector_type& q, const vector_type& qd) const noexcept {
    const S h = a3 * std::sin(q[1]) - a4 * std::cos(q[1]);
    const S g2 = g_b * std::cos(q[0] + q[1] + delta_e);
    return vector_type(-h * qd[1] * qd[0] - h * (qd[0] + qd[1]) * qd[1] + g_a * std::cos(q[0]) + g2,
                       h * qd[0] * qd[0] + g2);
  }
  /// The kinetic energy ½·q̇ᵀM(q)q̇.
  [[nodiscard]] S kinetic_energy(const vector_type& q, const vector_type& qd) const noexcept {
    return S(0.5) * qd.dot(mass_matrix(q) * qd);
  }
  /// The potential energy, g_a·sin q1 + g_b·sin(q1 + q2 + δ_e) (its gradient is g(q)).
  [[nodiscard]] S potential_energy(const vector_type& q) const noexcept {
    return g_a * std::sin(q[0]) + g_b * std::sin(q[0] + q[1] + delta_e);
  }
};

/// The two-link arm of Slotine & Li 1991, Sec. 9.2, in the vertical plane,
///
///     M(q)·q̈ + C(q, q̇)·q̇ + g(q) = τ + d(t)
///
/// (M, C, g in TwoLinkArmCoefficients). State x = (q1, q2, q̇1, q̇2), input the joint torques
/// τ = (τ1, τ2) [N·m], measured output the full state. M(q) is symmetric positive definite and
/// Ṁ − 2C is skew-symmetric. Fully actuated: vector relative degree (2, 2) from τ to q (q̈ =
/// M⁻¹(τ + d − C·q̇ − g), M⁻¹ invertible everywhere), so σ_i = ė_i + λ_i·e_i has relative degree
/// 1 from τ through the input matrix M(q)⁻¹. `Disturbance`: a callable d(t) -> 2-vector, default
/// none. Parameters cited in TwoLinkArmParameters. Models Plant.
template <std::floating_point S, class Disturbance = NoInputDisturbance>
class TwoLinkArm {
 public:
  /// The scalar type.
  using scalar_type = S;
  /// (q1, q2, q̇1, q̇2).
  using state_type = Eigen::Matrix<S, 4, 1>;
  /// τ = (τ1, τ2) [N·m].
  using input_type = Eigen::Matrix<S, 2, 1>;
  /// The full state.
  using output_type = state_type;
  /// The parameters.
  using parameters_type = TwoLinkArmParameters<S>;
  /// Relative degree from τ_i to q_i.
  static constexpr int relative_degree = 2;

  /// Preconditions as in `check` (else std::invalid_argument).
  explicit TwoLinkArm(parameters_type p = parameters_type{}, state_type x0 = state_type::Zero(),
                      Disturbance d = Disturbance{})
      : p_(p), c_(TwoLinkArmCoefficients<S>::from(p)), x0_(x0), d_(std::move(d)) {
    enforce(check(p, x0));
  }
  /// The check the constructor enforces, without throwing: masses and lengths finite and > 0,
  /// l_c1 ≤ l1, inertias and g0 finite and ≥ 0, δ_e and x0 finite.
  [[nodiscard]] static ConfigStatus check(const parameters_type& p,
                                          const state_type& x0 = state_type::Zero()) noexcept {
    constexpr const char* c = "TwoLinkArm";
    ConfigStatus s = config::first_error(
        config::positive(c, "link1_mass", p.link1_mass),
        config::positive(c, "link1_length", p.link1_length),
        config::positive(c, "link1_com", p.link1_com),
        config::non_negative(c, "link1_inertia", p.link1_inertia),
        config::positive(c, "end_mass", p.end_mass), config::positive(c, "end_com", p.end_com),
        config::non_negative(c, "end_inertia", p.end_inertia),
        config::finite(c, "end_angle", p.end_angle),
        config::non_negative(c, "gravity", p.gravity));
    if (s.ok())
      s = config::require(p.link1_com <= p.link1_length, c, "link1_com",
                          static_cast<double>(p.link1_com), "<= link1_length");
    for (int i = 0; s.ok() && i < 4; ++i) s = config::finite(c, "x0", x0[i]);
    return s;
  }

  /// x(0).
  [[nodiscard]] state_type initial_state() const noexcept { return x0_; }
  /// dx/dt = (q̇, M(q)⁻¹·(τ + d(t) − C(q, q̇)·q̇ − g(q))).
  [[nodiscard]] state_type derivative(S t, const state_type& x,
                                      const input_type& tau) const noexcept {
    const input_type q(x[0], x[1]), qd(x[2], x[3]);
    input_type rhs;
    if constexpr (std::is_same_v<Disturbance, NoInputDisturbance>)
      rhs = tau - c_.bias(q, qd);
    else
      rhs = tau + d_(t) - c_.bias(q, qd);
    const input_type qdd = c_.mass_matrix(q).lu().solve(rhs);
    return state_type(x[2], x[3], qdd[0], qdd[1]);
  }
  /// The full state.
  [[nodiscard]] output_type output(S, const state_type& x) const noexcept { return x; }

  /// M(q), C(q, q̇), g(q) and the energies.
  [[nodiscard]] const TwoLinkArmCoefficients<S>& model() const noexcept { return c_; }
  /// The parameters.
  [[nodiscard]] const parameters_type& parameters() const noexcept { return p_; }
  /// The disturbance d.
  [[nodiscard]] const Disturbance& disturbance() const noexcept { return d_; }

 private:
  parameters_type p_;
  TwoLinkArmCoefficients<S> c_;
  state_type x0_;
  Disturbance d_;
};

}  // namespace hosm
