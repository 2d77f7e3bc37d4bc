#pragma once
/// @file
/// The 3-DOF (surge, sway, yaw) surface vessel of Fossen, *Handbook of Marine Craft
/// Hydrodynamics and Motion Control*, Wiley, 2011, M·ν̇ + C(ν)·ν + D(ν)·ν = τ, η̇ = R(ψ)·ν, with
/// the CyberShip II parameters identified by Skjetne, Smogeli & Fossen, "Modeling,
/// identification, and adaptive maneuvering of CyberShip II: a complete design with
/// experiments", IFAC CAMS 2004.
/// Equations: `docs/equations.md#surface-vessel`.

#include "hosm/core/config_error.hpp"

#include <Eigen/Core>

#include <cmath>
#include <concepts>

namespace hosm {

/// The parameters of SurfaceVessel (SNAME notation; hydrodynamic derivatives as identified,
/// signs included). Defaults: CyberShip II, a 1:70 model of a supply ship (NTNU), as identified
/// by Skjetne, Smogeli & Fossen (IFAC CAMS 2004). Taken from public implementations that cite
/// that paper and agree to every digit, not read from the paper itself (docs/equations.md).
template <std::floating_point S>
struct SurfaceVesselParameters {
  S mass = S(23.8);         ///< m [kg]
  S inertia_z = S(1.76);    ///< I_z [kg·m²]
  S x_g = S(0.046);         ///< x_g [m], centre of gravity ahead of the body origin
  S X_udot = S(-2.0);       ///< X_u̇ [kg], added mass
  S Y_vdot = S(-10.0);      ///< Y_v̇ [kg]
  S Y_rdot = S(0);          ///< Y_ṙ = N_v̇ [kg·m] (the model keeps M symmetric)
  S N_rdot = S(-1.0);       ///< N_ṙ [kg·m²]
  S X_u = S(-0.72253);      ///< X_u [kg/s]
  S X_uu = S(-1.32742);     ///< X_|u|u [kg/m]
  S X_uuu = S(-5.86643);    ///< X_uuu [kg·s/m²]
  S Y_v = S(-0.88965);      ///< Y_v [kg/s]
  S Y_vv = S(-36.47287);    ///< Y_|v|v [kg/m]
  S Y_rv = S(-0.805);       ///< Y_|r|v [kg]
  S Y_r = S(-7.250);        ///< Y_r [kg·m/s]
  S Y_vr = S(-0.845);       ///< Y_|v|r [kg]
  S Y_rr = S(-3.450);       ///< Y_|r|r [kg·m]
  S N_v = S(0.03130);       ///< N_v [kg·m/s]
  S N_vv = S(3.95645);      ///< N_|v|v [kg]
  S N_rv = S(0.130);        ///< N_|r|v [kg·m]
  S N_r = S(-1.900);        ///< N_r [kg·m²/s]
  S N_vr = S(0.080);        ///< N_|v|r [kg·m]
  S N_rr = S(-0.750);       ///< N_|r|r [kg·m²]
};

/// The 3-DOF horizontal-plane vessel (Fossen 2011, ch. 6–7; damping as identified for
/// CyberShip II by Skjetne, Smogeli & Fossen 2004):
///
///     η̇ = R(ψ)·ν,   M·ν̇ + C(ν)·ν + D(ν)·ν = τ
///
/// η = (x, y, ψ) in the earth frame, ν = (u, v, r) in the body frame, M = M_RB + M_A =
/// [[m − X_u̇, 0, 0], [0, m − Y_v̇, m·x_g − Y_ṙ], [0, m·x_g − Y_ṙ, I_z − N_ṙ]] (symmetric),
/// C(ν) = [[0, 0, −m22·v − m23·r], [0, 0, m11·u], [m22·v + m23·r, −m11·u, 0]] (skew-symmetric),
/// D(ν) = [[d11, 0, 0], [0, d22, d23], [0, d32, d33]] with d11 = −X_u − X_|u|u·|u| − X_uuu·u²,
/// d22 = −Y_v − Y_|v|v·|v| − Y_|r|v·|r|, d23 = −Y_r − Y_|v|r·|v| − Y_|r|r·|r|,
/// d32 = −N_v − N_|v|v·|v| − N_|r|v·|r|, d33 = −N_r − N_|v|r·|v| − N_|r|r·|r|.
/// State (x, y, ψ, u, v, r), input τ = (τ_u, τ_v, τ_r) [N, N, N·m], output the full state.
/// Fully actuated (CyberShip II's thrusters give all three): vector relative degree (2, 2, 2)
/// from τ to η (M and R(ψ) invertible), 1 from τ to ν. The kinetic energy ½·νᵀMν has rate
/// νᵀτ − νᵀD(ν)ν; with the identified CyberShip II derivatives νᵀD(ν)ν is negative for some
/// small sway–yaw velocities (the linear part's symmetric part is indefinite), so unforced
/// motion is not dissipative everywhere. Parameters cited in SurfaceVesselParameters. Models Plant.
template <std::floating_point S>
class SurfaceVessel {
 public:
  /// The scalar type.
  using scalar_type = S;
  /// (x, y, ψ, u, v, r).
  using state_type = Eigen::Matrix<S, 6, 1>;
  /// τ = (τ_u, τ_v, τ_r).
  using input_type = Eigen::Matrix<S, 3, 1>;
  /// The full state.
  using output_type = state_type;
  /// The parameters.
  using parameters_type = SurfaceVesselParameters<S>;
  /// A 3-vector (η, ν or τ).
  using vector_type = Eigen::Matrix<S, 3, 1>;
  /// A 3×3 matrix.
  using matrix_type = Eigen::Matrix<S, 3, 3>;
  /// Relative degree from τ to η.
  static constexpr int relative_degree = 2;

  /// Preconditions as in `check` (else std::invalid_argument).
  explicit SurfaceVessel(parameters_type p = parameters_type{}, state_type x0 = state_type::Zero())
      : p_(p), x0_(x0) {
    enforce(check(p, x0));
    m11_ = p.mass - p.X_udot;
    m22_ = p.mass - p.Y_vdot;
    m23_ = p.mass * p.x_g - p.Y_rdot;
    m33_ = p.inertia_z - p.N_rdot;
  }
  /// The check the constructor enforces, without throwing: m, I_z finite and > 0; every
  /// derivative finite; m − X_u̇ > 0 and the sway–yaw block of M positive definite
  /// ((m − Y_v̇)(I_z − N_ṙ) > (m·x_g − Y_ṙ)²); x0 finite.
  [[nodiscard]] static ConfigStatus check(const parameters_type& p,
                                          const state_type& x0 = state_type::Zero()) noexcept {
    constexpr const char* c = "SurfaceVessel";
    ConfigStatus s = config::first_error(
        config::positive(c, "mass", p.mass), config::positive(c, "inertia_z", p.inertia_z),
        config::finite(c, "x_g", p.x_g), config::finite(c, "X_udot", p.X_udot),
        config::finite(c, "Y_vdot", p.Y_vdot), config::finite(c, "Y_rdot", p.Y_rdot),
        config::finite(c, "N_rdot", p.N_rdot));
    const S damping[] = {p.X_u, p.X_uu, p.X_uuu, p.Y_v, p.Y_vv, p.Y_rv, p.Y_r,
                         p.Y_vr, p.Y_rr, p.N_v, p.N_vv, p.N_rv, p.N_r, p.N_vr, p.N_rr};
    constexpr const char* names[] = {"X_u", "X_uu", "X_uuu", "Y_v", "Y_vv", "Y_rv", "Y_r", "Y_vr",
                                     "Y_rr", "N_v", "N_vv", "N_rv", "N_r", "N_vr", "N_rr"};
    for (int i = 0; s.ok() && i < 15; ++i) s = config::finite(c, names[i], damping[i]);
    if (s.ok()) s = config::positive(c, "X_udot (m - X_udot)", p.mass - p.X_udot);
    if (s.ok()) s = config::positive(c, "Y_vdot (m - Y_vdot)", p.mass - p.Y_vdot);
    if (s.ok()) {
      const S m23 = p.mass * p.x_g - p.Y_rdot;
      s = config::positive(c, "N_rdot (det of M's sway-yaw block)",
                           (p.mass - p.Y_vdot) * (p.inertia_z - p.N_rdot) - m23 * m23);
    }
    for (int i = 0; s.ok() && i < 6; ++i) s = config::finite(c, "x0", x0[i]);
    return s;
  }

  /// x(0).
  [[nodiscard]] state_type initial_state() const noexcept { return x0_; }
  /// dx/dt = (R(ψ)·ν, M⁻¹·(τ − C(ν)·ν − D(ν)·ν)), M⁻¹ in closed form.
  [[nodiscard]] state_type derivative(S, const state_type& x, const input_type& tau) const noexcept {
    const vector_type nu = x.template tail<3>();
    const vector_type eta_dot = rotation(x[2]) * nu;
    const vector_type f = tau - coriolis_matrix(nu) * nu - damping_matrix(nu) * nu;
    const S det = m22_ * m33_ - m23_ * m23_;
    state_type dx;  // element by element (a comma initializer from a 3-vector trips
                    // GCC 12's -Warray-bounds on aarch64 -O3 through Eigen's packets)
    dx[0] = eta_dot[0];
    dx[1] = eta_dot[1];
    dx[2] = eta_dot[2];
    dx[3] = f[0] / m11_;
    dx[4] = (m33_ * f[1] - m23_ * f[2]) / det;
    dx[5] = (m22_ * f[2] - m23_ * f[1]) / det;
    return dx;
  }
  /// The full state.
  [[nodiscard]] output_type output(S, const state_type& x) const noexcept { return x; }

  /// R(ψ) = [[cos ψ, −sin ψ, 0], [sin ψ, cos ψ, 0], [0, 0, 1]].
  [[nodiscard]] static matrix_type rotation(S psi) noexcept {
    const S c = std::cos(psi), s = std::sin(psi);
    matrix_type m;
    m << c, -s, S{0}, s, c, S{0}, S{0}, S{0}, S{1};
    return m;
  }
  /// M = M_RB + M_A.
  [[nodiscard]] matrix_type mass_matrix() const noexcept {
    matrix_type m;
    m << m11_, S{0}, S{0}, S{0}, m22_, m23_, S{0}, m23_, m33_;
    return m;
  }
  /// C(ν) (class comment).
  [[nodiscard]] matrix_type coriolis_matrix(const vector_type& nu) const noexcept {
    const S a = m22_ * nu[1] + m23_ * nu[2];
    const S b = m11_ * nu[0];
    matrix_type m;
    m << S{0}, S{0}, -a, S{0}, S{0}, b, a, -b, S{0};
    return m;
  }
  /// D(ν) (class comment).
  [[nodiscard]] matrix_type damping_matrix(const vector_type& nu) const noexcept {
    const S au = std::fabs(nu[0]), av = std::fabs(nu[1]), ar = std::fabs(nu[2]);
    matrix_type m = matrix_type::Zero();
    m(0, 0) = -p_.X_u - p_.X_uu * au - p_.X_uuu * nu[0] * nu[0];
    m(1, 1) = -p_.Y_v - p_.Y_vv * av - p_.Y_rv * ar;
    m(1, 2) = -p_.Y_r - p_.Y_vr * av - p_.Y_rr * ar;
    m(2, 1) = -p_.N_v - p_.N_vv * av - p_.N_rv * ar;
    m(2, 2) = -p_.N_r - p_.N_vr * av - p_.N_rr * ar;
    return m;
  }
  /// The kinetic energy ½·νᵀMν of the state x.
  [[nodiscard]] S kinetic_energy(const state_type& x) const noexcept {
    const vector_type nu = x.template tail<3>();
    return S(0.5) * nu.dot(mass_matrix() * nu);
  }
  /// The parameters.
  [[nodiscard]] const parameters_type& parameters() const noexcept { return p_; }

 private:
  parameters_type p_;
  state_type x0_;
  S m11_{}, m22_{}, m23_{}, m33_{};
};

}  // namespace hosm
