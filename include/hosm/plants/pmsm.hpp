#pragma once
/// @file
/// The permanent-magnet synchronous motor, dq model in the rotor frame (Pillay & Krishnan,
/// "Modeling, simulation, and analysis of permanent-magnet motor drives, Part I: The
/// permanent-magnet synchronous motor drive", IEEE Trans. Industry Applications 25(2), 1989),
/// with a published 2.2-kW interior-magnet parameter set.
/// Equations: `docs/equations.md#pmsm`.

#include "hosm/core/config_error.hpp"
#include "hosm/plants/double_integrator.hpp"  // NoInputDisturbance (T_L = 0)

#include <Eigen/Core>

#include <concepts>
#include <utility>

namespace hosm {

/// The parameters of PMSM. Defaults: the 2.2-kW interior-magnet PMSM of the open-source drive
/// simulator *motulator* (Aalto University; its "2.2-kW PMSM" examples): p = 3 pole pairs,
/// R = 3.6 Ω, L_d = 36 mH, L_q = 51 mH, ψ_f = 0.545 Wb, J = 0.015 kg·m² (rated 370 V, 4.3 A,
/// 75 Hz, 14 N·m). That source gives no viscous friction: B = 0 here. Not checked against a
/// measurement report of the machine itself (`docs/equations.md#pmsm`).
template <std::floating_point S>
struct PMSMParameters {
  int pole_pairs = 3;                 ///< p
  S resistance = S(3.6);              ///< R [Ω], stator, per phase
  S inductance_d = S(0.036);          ///< L_d [H]
  S inductance_q = S(0.051);          ///< L_q [H]
  S magnet_flux = S(0.545);           ///< ψ_f [Wb], the magnets' flux linkage
  S inertia = S(0.015);               ///< J [kg·m²]
  S friction = S(0);                  ///< B [N·m·s], viscous
};

/// The PMSM in the rotor (dq) frame, amplitude-invariant transformation (Pillay & Krishnan
/// 1989, eqs. for the dq model; torque factor 3/2):
///
///     L_d·di_d/dt = −R·i_d + p·ω·L_q·i_q + u_d
///     L_q·di_q/dt = −R·i_q − p·ω·L_d·i_d − p·ω·ψ_f + u_q
///     J·dω/dt     = 1.5·p·(ψ_f·i_q + (L_d − L_q)·i_d·i_q) − B·ω − T_L(t)
///
/// State x = (i_d, i_q, ω) (ω the mechanical speed [rad/s]), input u = (u_d, u_q) [V],
/// measured output the full state. `LoadTorque` is a callable T_L(t) -> S, default none.
/// Relative degree 1 from u_d to i_d and from u_q to i_q (gains 1/L_d, 1/L_q); 2 from u_q to ω
/// wherever ψ_f + (L_d − L_q)·i_d ≠ 0 (the usual speed loop: σ = ė_ω + c·e_ω, relative degree
/// 1). Parameters cited in PMSMParameters. Models Plant.
template <std::floating_point S, class LoadTorque = NoInputDisturbance>
class PMSM {
 public:
  /// The scalar type.
  using scalar_type = S;
  /// (i_d [A], i_q [A], ω [rad/s]).
  using state_type = Eigen::Matrix<S, 3, 1>;
  /// (u_d, u_q) [V].
  using input_type = Eigen::Matrix<S, 2, 1>;
  /// The full state.
  using output_type = state_type;
  /// The parameters.
  using parameters_type = PMSMParameters<S>;
  /// Relative degree from u_q to ω (1 from u_d to i_d and from u_q to i_q).
  static constexpr int relative_degree = 2;

  /// Preconditions as in `check` (else std::invalid_argument).
  explicit PMSM(parameters_type p = parameters_type{}, state_type x0 = state_type::Zero(),
                LoadTorque load = LoadTorque{})
      : p_(p), x0_(x0), load_(std::move(load)) {
    enforce(check(p, x0));
  }
  /// The check the constructor enforces, without throwing: p ≥ 1; R, L_d, L_q, ψ_f, J finite
  /// and > 0; B finite and ≥ 0; x0 finite.
  [[nodiscard]] static ConfigStatus check(const parameters_type& p,
                                          const state_type& x0 = state_type::Zero()) noexcept {
    constexpr const char* c = "PMSM";
    ConfigStatus s = config::first_error(
        config::require(p.pole_pairs >= 1, c, "pole_pairs", static_cast<double>(p.pole_pairs),
                        ">= 1"),
        config::positive(c, "resistance", p.resistance),
        config::positive(c, "inductance_d", p.inductance_d),
        config::positive(c, "inductance_q", p.inductance_q),
        config::positive(c, "magnet_flux", p.magnet_flux),
        config::positive(c, "inertia", p.inertia), config::non_negative(c, "friction", p.friction));
    for (int i = 0; s.ok() && i < 3; ++i) s = config::finite(c, "x0", x0[i]);
    return s;
  }

  /// x(0).
  [[nodiscard]] state_type initial_state() const noexcept { return x0_; }
  /// dx/dt from the dq model (class comment).
  [[nodiscard]] state_type derivative(S t, const state_type& x, const input_type& u) const noexcept {
    const S pw = static_cast<S>(p_.pole_pairs) * x[2];  // electrical speed p·ω
    const S did = (-p_.resistance * x[0] + pw * p_.inductance_q * x[1] + u[0]) / p_.inductance_d;
    const S diq = (-p_.resistance * x[1] - pw * (p_.inductance_d * x[0] + p_.magnet_flux) + u[1]) /
                  p_.inductance_q;
    const S dw = (torque(x) - p_.friction * x[2] - load_(t)) / p_.inertia;
    return state_type(did, diq, dw);
  }
  /// The full state.
  [[nodiscard]] output_type output(S, const state_type& x) const noexcept { return x; }

  /// The electromagnetic torque 1.5·p·(ψ_f·i_q + (L_d − L_q)·i_d·i_q) [N·m].
  [[nodiscard]] S torque(const state_type& x) const noexcept {
    return S(1.5) * static_cast<S>(p_.pole_pairs) *
           (p_.magnet_flux + (p_.inductance_d - p_.inductance_q) * x[0]) * x[1];
  }
  /// The stored energy 1.5·(L_d·i_d² + L_q·i_q²)/2 + J·ω²/2; its rate is
  /// 1.5·(u_d·i_d + u_q·i_q) − 1.5·R·(i_d² + i_q²) − B·ω² − T_L·ω.
  [[nodiscard]] S energy(const state_type& x) const noexcept {
    return S(0.75) * (p_.inductance_d * x[0] * x[0] + p_.inductance_q * x[1] * x[1]) +
           S(0.5) * p_.inertia * x[2] * x[2];
  }
  /// The parameters.
  [[nodiscard]] const parameters_type& parameters() const noexcept { return p_; }
  /// The load torque T_L.
  [[nodiscard]] const LoadTorque& load_torque() const noexcept { return load_; }

 private:
  parameters_type p_;
  state_type x0_;
  LoadTorque load_;
};

}  // namespace hosm
