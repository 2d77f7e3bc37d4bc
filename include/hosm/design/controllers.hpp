#pragma once
/// @file
/// Whole controllers from stated bounds: the paper's smooth law with disturbance compensation
/// (the eq. 14 structure), super-twisting (eq. 6, with eq. 19's linear term) and twisting on
/// du/dt, each with its conditions and predicted accuracy; and ready SampledControllers.
/// Equations: `docs/equations.md#design-controllers`.

#include "hosm/controllers/disturbance_compensation.hpp"
#include "hosm/controllers/linear.hpp"
#include "hosm/controllers/sampled_controller.hpp"
#include "hosm/controllers/smooth_pi.hpp"
#include "hosm/controllers/sum.hpp"
#include "hosm/controllers/super_twisting.hpp"
#include "hosm/controllers/twisting.hpp"
#include "hosm/design/bounds.hpp"
#include "hosm/design/calibration.hpp"
#include "hosm/design/components.hpp"

#include <array>
#include <cmath>

namespace hosm::design {

/// Source of the smooth law's condition α0, α1 > 0 (the paper's Theorem, `docs/equations.md#theorem`).
inline constexpr const char* shtessel_2003_theorem =
    "Shtessel, Shkolnikov & Brown 2003, Theorem (Section V): alpha0, alpha1 > 0";
/// Source of the linear term's limit k·b·T < 2 (`docs/equations.md#linear-term-stability`).
inline constexpr const char* sampled_linear_term =
    "ZOH-sampled -k*sigma: sigma_{k+1} = (1 - k*b*T)*sigma_k is stable for k*b*T < 2";
/// Source of the linear term's limit with the actuator of eq. (17), k·b·μ < 2.
inline constexpr const char* lagged_linear_term =
    "Routh on k*b/(s*(mu*s + 1)^2) (the actuator of eq. 17): stable for k*b*mu < 2";
/// Source of the twisting conditions and of super-twisting's ρ0 > L1/b_min.
inline constexpr const char* levant_1993 =
    "Levant 1993, Sliding order and sliding accuracy in sliding mode control, Int. J. Control "
    "58(6)";

/// The rate of the linear term −k·σ (eqs. 14, 19: "to compensate mostly for the initial
/// condition"): the paper's 10 s⁻¹, lowered so that k·b_max·T ≤ 0.2 and k·b_max·μ ≤ 0.2
/// (a tenth of the stability limits above).
[[nodiscard]] inline double linear_gain(const Bounds& b) noexcept {
  double k = 10.0;
  const double by_T = 0.2 / (b.b_max * b.T);
  if (by_T < k) k = by_T;
  if (b.mu > 0.0) {
    const double by_mu = 0.2 / (b.b_max * b.mu);
    if (by_mu < k) k = by_mu;
  }
  return k;
}

/// α1 = α0 = smooth_pi_gain_factor·√(design_L1() + design_L2()) (see SmoothControllerDesign).
inline constexpr double smooth_pi_gain_factor = 2.0;

namespace detail {
inline void linear_conditions(const Bounds& b, double k, Condition* out) {
  out[0] = {"k", "k*b_max*T < 2", sampled_linear_term, k * b.b_max * b.T, 2.0, true, true};
  out[1] = {"k", "k*b_max*mu < 2 (mu = 0: no actuator)", lagged_linear_term,
            k * b.b_max * b.mu, 2.0, true, true};
}
}  // namespace detail

/// The law of eq. (14)'s structure: u = −k·σ − α1·sig(σ)^½ − α0·∫sig(σ)^⅓dτ − f̂_smooth,
/// with the observer of eq. (12) and the cascade of eq. (16).
template <Signal V>
using SmoothLaw =
    LawSum<Linear<V>, SmoothPI<V>,
           DisturbanceCompensation<SuperTwistingObserver<V>, FilterDesign::cascade_type<V>>>;
/// Super-twisting with the linear term (eq. 19's structure): u = −k·σ − ρ1·sig(σ)^½ − ρ0·∫sign σ.
template <Signal V>
using SuperTwistingLaw = LawSum<Linear<V>, SuperTwisting<V>>;

/// Gains for the eq. (14) structure:
///  - k = linear_gain(bounds);
///  - α1 = α0 = 2·√(L), L = design_L1() + design_L2() (= (L1 + L2)/b_min without L0). The Theorem asks only α0, α1 > 0 (f = 0): the
///    compensation takes f, the PI term the residual f − f̂_smooth. The values were chosen on
///    the calibration family (tests/design/test_calibration.cpp): the paper's α1 = 0.05,
///    α0 = 5 left max |σ| up to 500·(L1 + L2)·T² there (4·10⁻⁴ instead of 10⁻⁷ at
///    T = 1.5·10⁻⁴); among α1 ∈ {0.5, 2, 5}, α0 ∈ {1, 5}, fixed or ×√L, this had the smallest
///    worst case over 40 cases (4.4 against 8.4 for α1 = 2, α0 = 5, in units of (L1+L2)·T²);
///  - the observer and the filter of `observer(bounds)` and `filter_cascade(bounds)`.
/// predicted_max_abs_sigma = smooth_sigma·L·T², the calibrated band of max |σ|
/// over the second half of a run that starts at |σ(0)| ≤ 5 and lasts ≥ 8 s (calibration.hpp).
struct SmoothControllerDesign {
  /// Rate k [1/s] of the linear term, linear_gain(bounds).
  double k = 0.0;
  /// α1 = 2·√(C + C2), the gain of sig(σ)^½.
  double alpha1 = 0.0;
  /// α0 = α1, the gain of the integral of sig(σ)^⅓.
  double alpha0 = 0.0;
  /// The observer of eq. (12), observer(bounds).
  ObserverDesign observer{};
  /// The filter cascade of eq. (16), filter_cascade(bounds).
  FilterDesign filter{};
  /// The conditions on k (k·b_max·T < 2, k·b_max·μ < 2) and on α1, α0 (> 0).
  std::array<Condition, 4> conditions{};
  /// The calibrated band of max |σ|, smooth_sigma·(C + C2)·T².
  Band sigma_band{};
  /// sigma_band.value().
  double predicted_max_abs_sigma = 0.0;
  /// Sample period T [s].
  double T = 0.0;

  /// The law with these gains and every monitor's rule, for signal V (sample it at T).
  template <Signal V>
  [[nodiscard]] SmoothLaw<V> make_law() const {
    using S = scalar_of<V>;
    return SmoothLaw<V>{Linear<V>{static_cast<S>(k)},
                        SmoothPI<V>{static_cast<S>(alpha1), static_cast<S>(alpha0)},
                        DisturbanceCompensation{observer.template make<V>(),
                                                filter.template make<V>()}};
  }
};

/// The smooth controller design for `b` (needs L1, L2, T), or the ConfigStatus naming the bad bound.
[[nodiscard]] inline Result<SmoothControllerDesign> try_smooth_controller(const Bounds& b) {
  if (const ConfigStatus s = check(b, {.L1 = true, .L2 = true}); !s.ok()) return s;
  SmoothControllerDesign d;
  d.T = b.T;
  d.k = linear_gain(b);
  d.alpha1 = smooth_pi_gain_factor * std::sqrt(b.design_L1() + b.design_L2());
  d.alpha0 = d.alpha1;
  d.observer = try_observer(b).value();
  d.filter = try_filter_cascade(b).value();
  detail::linear_conditions(b, d.k, d.conditions.data());
  d.conditions[2] = {"alpha1", "alpha1 > 0", shtessel_2003_theorem, d.alpha1, 0.0, true};
  d.conditions[3] = {"alpha0", "alpha0 > 0", shtessel_2003_theorem, d.alpha0, 0.0, true};
  d.sigma_band = {calibration::smooth_sigma, b.design_L1() + b.design_L2(), 2.0, b.T,
                  calibration::calibration_sweep};
  d.predicted_max_abs_sigma = d.sigma_band.value();
  return d;
}
/// The same, throwing std::invalid_argument naming the bad bound.
[[nodiscard]] inline SmoothControllerDesign smooth_controller(const Bounds& b) {
  return detail::enforced(try_smooth_controller(b));
}

/// Gains for super-twisting with the linear term, u = −k·σ − ρ1·sig(σ)^½ − ρ0·∫sign(σ)dτ on
/// dσ/dt = f + b·u, b constant in [b_min, b_max]. With ξ = f − b·ρ0·∫sign σ the closed loop is
/// Levant's super-twisting with gains (b·ρ1, b·ρ0) and perturbation df/dt (the −kσ term
/// aside), so Levant's conditions (Levant 1993; in this form Levant 1998) at the worst b,
/// b_min, give ρ0 > L1/b_min and ρ1² ≥ 4·L1·(b_min·ρ0 + L1)/(b_min²·(b_min·ρ0 − L1)).
/// ρ0 = 2·L1/b_min (or L1/b_min + L0/b_min per second of integral_reaching_time, when L0 is
/// stated and that is larger), ρ1 = 1.1·√ of the bound (1.1·√(12·L1)/b_min for ρ0 = 2·L1/b_min).
/// (The paper's eq. 19, ρ1 = 1.05, ρ0 = 1.4, meets the
/// condition on ρ0 for L1 = 1 but not the one on ρ1; its −10σ term carries it.)
/// predicted_max_abs_sigma = super_twisting_sigma·L1/b_min·T² (calibration.hpp).
struct SuperTwistingDesign {
  /// Rate k [1/s] of the linear term, linear_gain(bounds).
  double k = 0.0;
  /// ρ1 = 1.1·√ of Levant's bound at b_min, the gain of sig(σ)^½.
  double rho1 = 0.0;
  /// ρ0 = max(2·L1, L1 + L0/1 s)/b_min, the gain of the integral of sign(σ).
  double rho0 = 0.0;
  /// The conditions on k, ρ0 and ρ1, with their margins.
  std::array<Condition, 4> conditions{};
  /// The calibrated band of max |σ|, super_twisting_sigma·(L1/b_min)·T².
  Band sigma_band{};
  /// sigma_band.value().
  double predicted_max_abs_sigma = 0.0;
  /// Sample period T [s].
  double T = 0.0;

  /// The law −k·σ + super-twisting with these gains, for signal V (sample it at T).
  template <Signal V>
  [[nodiscard]] SuperTwistingLaw<V> make_law() const {
    using S = scalar_of<V>;
    return SuperTwistingLaw<V>{Linear<V>{static_cast<S>(k)},
                               SuperTwisting<V>{static_cast<S>(rho1), static_cast<S>(rho0)}};
  }
};

/// The super-twisting design for `b` (needs L1, T), or the ConfigStatus naming the bad bound.
[[nodiscard]] inline Result<SuperTwistingDesign> try_super_twisting(const Bounds& b) {
  if (const ConfigStatus s = check(b, {.L1 = true, .L2 = false}); !s.ok()) return s;
  SuperTwistingDesign d;
  d.T = b.T;
  d.k = linear_gain(b);
  const double L1 = b.L1;
  const double bm = b.b_min;
  d.rho0 = integral_gain(L1 / bm, b.observed_L0());
  const auto rho1_squared_min = [&](double rho0) {
    return 4.0 * L1 * (bm * rho0 + L1) / (bm * bm * (bm * rho0 - L1));
  };
  d.rho1 = proportional_gain_factor * std::sqrt(rho1_squared_min(d.rho0));
  detail::linear_conditions(b, d.k, d.conditions.data());
  d.conditions[2] = {"rho0", "rho0 > L1/b_min", levant_1993, d.rho0, L1 / bm, true};
  d.conditions[3] = {"rho1", "rho1^2 >= 4*L1*(b_min*rho0 + L1)/(b_min^2*(b_min*rho0 - L1))",
                     levant_1998, d.rho1 * d.rho1, rho1_squared_min(d.rho0), false};
  d.sigma_band = {calibration::super_twisting_sigma, b.observed_L1(), 2.0, b.T,
                  calibration::calibration_sweep};
  d.predicted_max_abs_sigma = d.sigma_band.value();
  return d;
}
/// The same, throwing std::invalid_argument naming the bad bound.
[[nodiscard]] inline SuperTwistingDesign super_twisting(const Bounds& b) {
  return detail::enforced(try_super_twisting(b));
}

/// Gains for Levant's twisting algorithm applied to du/dt (Integrated<Twisting>, the standard
/// use on a relative-degree-one plant): d²σ/dt² = h + b·v, h = df/dt, |h| ≤ C = L1,
/// b ∈ [K_m, K_M] = [b_min, b_max]. Levant 1993's sufficient conditions:
///   r1 > r2 > 0,  (r1 − r2)·K_m > C,  (r1 + r2)·K_m − C > (r1 − r2)·K_M + C.
/// hosm takes r1 − r2 = 2·C/K_m and r1 + r2 = 1.5·(2·C + (r1 − r2)·K_M)/K_m. dσ/dt comes from
/// Levant's first-order differentiator with L = C + K_M·(r1 + r2) ≥ sup|d²σ/dt²|.
/// predicted_max_abs_sigma = twisting_sigma·L1/b_min·T² (calibration.hpp).
struct TwistingDesign {
  /// r1, the gain of sign(σ).
  double r1 = 0.0;
  /// r2 < r1, the gain of sign(dσ/dt).
  double r2 = 0.0;
  /// The first-order differentiator that estimates dσ/dt, designed for L = L1 + b_max·(r1 + r2).
  DifferentiatorDesign differentiator{};
  /// Levant 1993's three conditions on r1, r2, with their margins.
  std::array<Condition, 3> conditions{};
  /// The calibrated band of max |σ|, twisting_sigma·(L1/b_min)·T² (99th percentile).
  Band sigma_band{};
  /// sigma_band.value().
  double predicted_max_abs_sigma = 0.0;
  /// Sample period T [s].
  double T = 0.0;

  /// The law Integrated<Twisting> with these gains and the differentiator, for signal V.
  template <Signal V>
  [[nodiscard]] Integrated<Twisting<V>> make_law() const {
    using S = scalar_of<V>;
    return Integrated<Twisting<V>>{Twisting<V>{static_cast<S>(r1), static_cast<S>(r2),
                                               differentiator.template make<V, 1>()}};
  }
};

/// The twisting design for `b` (needs L1, T), or the ConfigStatus naming the bad bound.
[[nodiscard]] inline Result<TwistingDesign> try_twisting(const Bounds& b) {
  if (const ConfigStatus s = check(b, {.L1 = true, .L2 = false}); !s.ok()) return s;
  TwistingDesign d;
  d.T = b.T;
  const double C = b.L1;
  const double Km = b.b_min;
  const double KM = b.b_max;
  const double difference = integral_gain_factor * C / Km;
  const double total = 1.5 * (2.0 * C + difference * KM) / Km;
  d.r1 = 0.5 * (total + difference);
  d.r2 = 0.5 * (total - difference);
  d.differentiator = try_differentiator(1, C + KM * total, b.T).value();
  d.conditions[0] = {"r1, r2", "r1 > r2 > 0 (as r2 > 0)", levant_1993, d.r2, 0.0, true};
  d.conditions[1] = {"r1 - r2", "(r1 - r2)*K_m > C", levant_1993, difference * Km, C, true};
  d.conditions[2] = {"r1 + r2", "(r1 + r2)*K_m - C > (r1 - r2)*K_M + C", levant_1993,
                     total * Km - C, difference * KM + C, true};
  d.sigma_band = {calibration::twisting_sigma, b.observed_L1(), 2.0, b.T,
                  calibration::calibration_sweep};
  d.predicted_max_abs_sigma = d.sigma_band.value();
  return d;
}
/// The same, throwing std::invalid_argument naming the bad bound.
[[nodiscard]] inline TwistingDesign twisting(const Bounds& b) {
  return detail::enforced(try_twisting(b));
}

/// The designed eq. (14)-structure controller, sampled at bounds.T, with every monitor's rule.
template <Signal V>
[[nodiscard]] SampledController<SmoothLaw<V>> make_smooth_controller(const Bounds& b) {
  const SmoothControllerDesign d = smooth_controller(b);
  return SampledController<SmoothLaw<V>>(d.template make_law<V>(),
                                         static_cast<scalar_of<V>>(b.T));
}
/// The designed super-twisting controller (with −kσ), sampled at bounds.T.
template <Signal V>
[[nodiscard]] SampledController<SuperTwistingLaw<V>> make_super_twisting_controller(
    const Bounds& b) {
  const SuperTwistingDesign d = super_twisting(b);
  return SampledController<SuperTwistingLaw<V>>(d.template make_law<V>(),
                                                static_cast<scalar_of<V>>(b.T));
}

/// The observer, the filter's stages and the whole compensation of a SmoothLaw, for their
/// convergence monitors: `law.template term<2>()` is the DisturbanceCompensation.
template <Signal V>
[[nodiscard]] const auto& compensation(const SmoothLaw<V>& law) noexcept {
  return law.template term<2>();
}

}  // namespace hosm::design
