#pragma once
/// @file
/// Gains of the paper's observer (eqs. 12, 15) and filter cascade (eq. 16), and of Levant's
/// differentiator, from stated bounds; each with the conditions it satisfies and the band its
/// convergence monitor uses.
///
/// The super-twisting conditions used throughout are Levant's (A. Levant, "Robust exact
/// differentiation via sliding mode technique", Automatica 34(3):379–384, 1998): the error
/// dynamics ė = −λ·sig(e)^½ + ξ, dξ/dt = −α·sign(e) + p(t) with |p| ≤ C converge to
/// e = ξ = 0 in finite time if
///     α > C   and   λ² ≥ 4·C·(α + C)/(α − C).
/// hosm chooses α = 2·C and λ = 1.1·√(4·C·(α + C)/(α − C)) = 1.1·√(12·C), i.e. 100 % margin
/// on α and 21 % on λ². (Levant's own simulation choice α = 1.1·C, λ = 1.5·√C does not meet
/// the sufficient condition on λ; the paper's observer ρ1 = 3, ρ0 = 4 meets it for C ≤ 1.)
/// Equations: `docs/equations.md#levant-1998-condition`, `docs/equations.md#design-observer-filter`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/convergence.hpp"
#include "hosm/core/signal.hpp"
#include "hosm/design/bounds.hpp"
#include "hosm/design/calibration.hpp"
#include "hosm/differentiators/levant_differentiator.hpp"
#include "hosm/filters/filter_cascade.hpp"
#include "hosm/filters/nonlinear_manifold_filter.hpp"
#include "hosm/filters/super_twisting_filter.hpp"
#include "hosm/observers/super_twisting_observer.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace hosm::design {

/// Source of the super-twisting convergence condition α > C, λ² ≥ 4C(α + C)/(α − C).
inline constexpr const char* levant_1998 =
    "Levant 1998, Robust exact differentiation via sliding mode technique, Automatica 34(3)";
/// Source of the differentiator's L-scaling of the gains, k_i = λ_{n−i}·L^{(i+1)/(n+1)}.
inline constexpr const char* levant_2003 =
    "Levant 2003, Higher-order sliding modes, differentiation and output-feedback control, "
    "Int. J. Control 76(9-10)";
/// Source of the differentiator's λ table (levant_lambdas).
inline constexpr const char* levant_2018 =
    "Levant 2018, Sliding-mode-based differentiation and filtering, IEEE Trans. Automatic "
    "Control";
/// Source of the observer condition ρ0 > sup|df/dt| (the paper, eqs. 12–13).
inline constexpr const char* shtessel_2003_eq12 =
    "Shtessel, Shkolnikov & Brown 2003, eqs. 12-13: f_hat reaches f in finite time for |df/dt| "
    "bounded below rho0";
/// Source of the filter conditions (the paper, eq. 16).
inline constexpr const char* shtessel_2003_eq16 =
    "Shtessel, Shkolnikov & Brown 2003, eq. 16: each stage is a finite-time super-twisting "
    "filter; it tracks its input while the input's second derivative stays below its "
    "integral gain";

/// Gain factor on the integral gains over their bound C (α = 2·C).
inline constexpr double integral_gain_factor = 2.0;
/// Factor on the proportional gains over Levant's sufficient value.
inline constexpr double proportional_gain_factor = 1.1;
/// With L0 stated, integral gains are at least C + L0/integral_reaching_time [s], so that the
/// integral state (rate gain − C at worst) reaches |f| ≤ L0 within this time.
inline constexpr double integral_reaching_time = 1.0;

/// The integral gain for a perturbation bound C: 2·C, or C + L0/t_r when that is larger.
[[nodiscard]] inline double integral_gain(double C, double L0) noexcept {
  const double by_reach = C + L0 / integral_reaching_time;
  return integral_gain_factor * C > by_reach ? integral_gain_factor * C : by_reach;
}

namespace detail {
/// Levant's sufficient λ² for a given α and perturbation bound C (see the file comment).
[[nodiscard]] inline double levant_lambda_squared(double alpha, double C) noexcept {
  return 4.0 * C * (alpha + C) / (alpha - C);
}
/// Samples in the monitors' hold window: 50 ms of samples, at least 10.
[[nodiscard]] inline std::int64_t hold_samples(double T) noexcept {
  const double n = std::ceil(0.05 / T);
  return n < 10.0 ? 10 : static_cast<std::int64_t>(n);
}
/// Throws (or aborts) on a bad status; returns the value otherwise.
template <class D>
[[nodiscard]] D enforced(Result<D> r) {
  enforce(r.error());
  return std::move(r).value();
}
}  // namespace detail

/// The observer of eq. (12) (eq. 15 is its instance ρ1 = 3, ρ0 = 4):
///   f̂ = ρ1·sig(σ − σ̂)^½ + ρ0·∫sign(σ − σ̂)dτ,  dσ̂/dt = f̂ + u.
/// Its error e = σ − σ̂ is Levant's first-order differentiator error with the perturbation
/// d/dt of what it estimates, bounded by L1/b_min; it is designed for C = Bounds::design_L1()
/// = max(L1, L0/1 s)/b_min ≥ that bound: ρ0 = 2·C and ρ1 = 1.1·√(12·C). The monitor band is
/// |e| ≤ observer_error·(C + C2)·T², C2 = Bounds::design_L2() (C alone without L2).
struct ObserverDesign {
  /// ρ1 = 1.1·√(12·C), the gain of sig(σ − σ̂)^½.
  double rho1 = 0.0;
  /// ρ0 = 2·C, the gain of the integral of sign(σ − σ̂).
  double rho0 = 0.0;
  double C = 0.0;  ///< the perturbation bound designed for, Bounds::design_L1()
  /// ρ0 > L1/b_min and Levant's condition on ρ1, with their margins.
  std::array<Condition, 2> conditions{};
  /// The expected band of |σ − σ̂| after convergence (the monitor's tolerance).
  Band error_band{};
  /// The monitor's rule: tolerance error_band.value(), hold 50 ms of samples (at least 10).
  ConvergenceRule<double> rule{};

  /// The observer with these gains and its convergence rule.
  template <Signal V>
  [[nodiscard]] SuperTwistingObserver<V> make() const {
    using S = scalar_of<V>;
    SuperTwistingObserver<V> o{static_cast<S>(rho1), static_cast<S>(rho0)};
    o.set_convergence_rule({static_cast<S>(rule.tolerance), rule.hold_samples});
    return o;
  }
};

/// The observer design for `b` (needs L1, T), or the ConfigStatus naming the bad bound.
[[nodiscard]] inline Result<ObserverDesign> try_observer(const Bounds& b) {
  if (const ConfigStatus s = check(b, {.L1 = true, .L2 = false}); !s.ok()) return s;
  ObserverDesign d;
  d.C = b.design_L1();
  d.rho0 = integral_gain_factor * d.C;
  d.rho1 = proportional_gain_factor * std::sqrt(detail::levant_lambda_squared(d.rho0, d.C));
  d.conditions[0] = {"rho0", "rho0 > L1/b_min", shtessel_2003_eq12, d.rho0, b.observed_L1(),
                     true};
  d.conditions[1] = {"rho1",
                     "rho1^2 >= 4*C*(rho0 + C)/(rho0 - C), C = max(L1, L0/1s)/b_min",
                     levant_1998,
                     d.rho1 * d.rho1,
                     detail::levant_lambda_squared(d.rho0, d.C),
                     false};
  // With L2 stated, the band grows with it: the observer's input f + (b − 1)·u carries the
  // closed loop's sampled ripple in u, which the filter's bound sets (one case of the property
  // test with b = 1.93, L2 = 8.6 had |e| = 67·C·T²).
  const double L = std::isnan(b.L2) ? d.C : d.C + b.design_L2();
  d.error_band = {calibration::observer_error, L, 2.0, b.T, calibration::calibration_sweep};
  d.rule = {d.error_band.value(), detail::hold_samples(b.T)};
  return d;
}
/// The same, throwing std::invalid_argument naming the bad bound.
[[nodiscard]] inline ObserverDesign observer(const Bounds& b) {
  return detail::enforced(try_observer(b));
}

/// The filter cascade of eq. (16): stage 1, a super-twisting filter
///   dz3/dt = λ1·sig(f̂ − z3)^½ + λ0·∫sign(f̂ − z3)dτ,
/// whose error has the perturbation d²f̂/dt², bounded by L2/b_min once the observer has
/// converged (f̂ = f/b); it is designed for C2 = Bounds::design_L2() = max(L2, L0/1 s²)/b_min:
/// λ0 = 2·C2, λ1 = 1.1·√(12·C2); stage 2, the manifold filter
///   J = (z3 − z1) + c·∫sig(z3 − z1)^⅔dτ,  dz1/dt = z2 + k1·sig(J)^½,  dz2/dt = k2·sign(J),
/// a super-twisting on J whose perturbation is d²z3/dt² + (2/3)·c²·sig(z3 − z1)^⅓ on J = 0,
/// bounded by C_J = C2 + (2/3)·c² while |z3 − z1| ≤ 1, so k2 = 2·C_J, k1 = 1.1·√(12·C_J).
/// c = 0.2 (the paper's; any c > 0 makes z1 reach z3 on J = 0, in 3·|z3 − z1|^⅓/c).
/// On the DC motor of the "real plants" issue the paper's λ0 = 2 was below C2 ≈ 3.6: this
/// design gives λ0 = 7.2 there. Monitor bands: |f̂ − z3| ≤ filter_stage_error·(C + C2)·T and
/// |J| ≤ filter_manifold·(C + C2)·T, C = Bounds::design_L1().
struct FilterDesign {
  /// Stage 1 λ1 = 1.1·√(12·C2), the gain of sig(f̂ − z3)^½.
  double lambda1 = 0.0;
  /// Stage 1 λ0 = 2·C2, the gain of the integral of sign(f̂ − z3).
  double lambda0 = 0.0;
  /// Stage 2 manifold gain c of J = (z3 − z1) + c·∫sig(z3 − z1)^⅔dτ (the paper's 0.2).
  double manifold_gain = 0.2;
  /// Stage 2 k1 = 1.1·√(12·C_J), the gain of sig(J)^½.
  double k1 = 0.0;
  /// Stage 2 k2 = 2·C_J, the gain of sign(J).
  double k2 = 0.0;
  double C2 = 0.0;  ///< Bounds::design_L2()
  double CJ = 0.0;  ///< C2 + (2/3)·c²
  /// The five conditions (λ0, λ1, c, k2, k1) with their margins.
  std::array<Condition, 5> conditions{};
  /// The expected band of stage 1's |f̂ − z3| after convergence (r = 1).
  Band stage_error_band{};
  /// The expected band of stage 2's |J| after convergence (r = 1).
  Band manifold_band{};
  /// Stage 1's monitor rule (tolerance stage_error_band.value()).
  ConvergenceRule<double> stage_rule{};
  /// Stage 2's monitor rule (tolerance manifold_band.value()).
  ConvergenceRule<double> manifold_rule{};

  /// The cascade type of eq. (16) for signal V: super-twisting filter, then manifold filter.
  template <Signal V>
  using cascade_type = FilterCascade<SuperTwistingFilter<V>, NonlinearManifoldFilter<V>>;

  /// The cascade with these gains and both stages' convergence rules.
  template <Signal V>
  [[nodiscard]] cascade_type<V> make() const {
    using S = scalar_of<V>;
    SuperTwistingFilter<V> first{static_cast<S>(lambda1), static_cast<S>(lambda0)};
    first.set_convergence_rule({static_cast<S>(stage_rule.tolerance), stage_rule.hold_samples});
    NonlinearManifoldFilter<V> second{static_cast<S>(manifold_gain), static_cast<S>(k1),
                                      static_cast<S>(k2)};
    second.set_convergence_rule(
        {static_cast<S>(manifold_rule.tolerance), manifold_rule.hold_samples});
    return {first, second};
  }
};

/// The filter cascade design for `b` (needs L1, L2, T), or the ConfigStatus naming the bad bound.
[[nodiscard]] inline Result<FilterDesign> try_filter_cascade(const Bounds& b) {
  if (const ConfigStatus s = check(b, {.L1 = true, .L2 = true}); !s.ok()) return s;
  FilterDesign d;
  d.C2 = b.design_L2();
  d.lambda0 = integral_gain_factor * d.C2;
  d.lambda1 = proportional_gain_factor * std::sqrt(detail::levant_lambda_squared(d.lambda0, d.C2));
  d.CJ = d.C2 + (2.0 / 3.0) * d.manifold_gain * d.manifold_gain;
  d.k2 = integral_gain_factor * d.CJ;
  d.k1 = proportional_gain_factor * std::sqrt(detail::levant_lambda_squared(d.k2, d.CJ));
  d.conditions[0] = {"lambda0", "lambda0 > L2/b_min (sup of f_hat'')", shtessel_2003_eq16,
                     d.lambda0, b.observed_L2(), true};
  d.conditions[1] = {"lambda1",
                     "lambda1^2 >= 4*C2*(lambda0 + C2)/(lambda0 - C2), C2 = max(L2, L0/1s^2)/b_min",
                     levant_1998,
                     d.lambda1 * d.lambda1, detail::levant_lambda_squared(d.lambda0, d.C2),
                     false};
  d.conditions[2] = {"manifold_gain", "c > 0 (z1 reaches z3 on J = 0)", shtessel_2003_eq16,
                     d.manifold_gain, 0.0, true};
  d.conditions[3] = {"k2", "k2 > CJ = C2 + (2/3)*c^2", levant_1998, d.k2, d.CJ, true};
  d.conditions[4] = {"k1", "k1^2 >= 4*CJ*(k2 + CJ)/(k2 - CJ)", levant_1998, d.k1 * d.k1,
                     detail::levant_lambda_squared(d.k2, d.CJ), false};
  const double L = b.design_L1() + d.C2;
  d.stage_error_band = {calibration::filter_stage_error, L, 1.0, b.T,
                        calibration::calibration_sweep};
  d.manifold_band = {calibration::filter_manifold, L, 1.0, b.T, calibration::calibration_sweep};
  d.stage_rule = {d.stage_error_band.value(), detail::hold_samples(b.T)};
  d.manifold_rule = {d.manifold_band.value(), detail::hold_samples(b.T)};
  return d;
}
/// The same, throwing std::invalid_argument naming the bad bound.
[[nodiscard]] inline FilterDesign filter_cascade(const Bounds& b) {
  return detail::enforced(try_filter_cascade(b));
}

/// Levant's differentiator of order n (1 … 7) for a signal with |f^{(n+1)}| ≤ L: the gains
/// k_i = λ_{n−i}·L^{(i+1)/(n+1)} of the non-recursive form (Levant 2003: the L-scaling keeps
/// the standard λ valid for every L), λ from levant_lambdas<n>() (Levant 2018).
/// With T > 0 it also gives the monitor's band on the innovation |z0 − f|:
/// differentiator_innovation[n]·L·T^{n+1} (the sampled differentiator's accuracy order on z0,
/// Levant 2003 / Livne & Levant 2014), for the orders calibrated (n ≤ 3); otherwise no band.
struct DifferentiatorDesign {
  /// Order n of the differentiator (1 … 7).
  int n = 0;
  /// The stated L ≥ sup|f^{(n+1)}|.
  double L = 0.0;
  /// Sample period T [s] of the monitor band; NaN: no band.
  double T = 0.0;
  std::array<double, 8> lambdas{};  ///< λ_0 … λ_n
  std::array<double, 8> gains{};    ///< k_0 … k_n
  /// L ≥ sup|f^{(n+1)}|, the user's statement the λ rely on (not checkable here).
  std::array<Condition, 1> conditions{};
  /// The expected band of |z0 − f| (r = n + 1), for n ≤ 3 and T given; else empty.
  Band innovation_band{};
  /// The monitor's rule (no rule when there is no band).
  ConvergenceRule<double> rule{};

  /// The differentiator of order N = n with these gains and the rule.
  template <Signal V, int N, class Sampling = HomogeneousDiscrete>
  [[nodiscard]] LevantDifferentiator<V, N, Sampling> make() const {
    using S = scalar_of<V>;
    LevantDifferentiator<V, N, Sampling> d{static_cast<S>(L)};
    if (rule.enabled()) d.set_convergence_rule({static_cast<S>(rule.tolerance), rule.hold_samples});
    return d;
  }
};

/// The differentiator design of order `n` for `L` (and the monitor band at sample period `T`), or the ConfigStatus naming the bad parameter.
[[nodiscard]] inline Result<DifferentiatorDesign> try_differentiator(
    int n, double L, double T = std::numeric_limits<double>::quiet_NaN()) {
  constexpr const char* who = "design::differentiator";
  if (const ConfigStatus s = config::first_error(
          config::require(n >= 1 && n <= 7, who, "n", n, "an integer from 1 to 7"),
          config::positive(who, "L", L),
          config::require(std::isnan(T) || (std::isfinite(T) && T > 0.0), who, "T", T,
                          "finite and > 0 (or NaN: no monitor band)"));
      !s.ok())
    return s;
  DifferentiatorDesign d;
  d.n = n;
  d.L = L;
  d.T = T;
  // Each table has n + 1 entries: bounded by its size, the copy needs no knowledge of n.
  const auto fill = [&](const auto& table) {
    for (std::size_t i = 0; i < table.size(); ++i) d.lambdas[i] = table[i];
  };
  switch (n) {
    case 1: fill(levant_lambdas<1>()); break;
    case 2: fill(levant_lambdas<2>()); break;
    case 3: fill(levant_lambdas<3>()); break;
    case 4: fill(levant_lambdas<4>()); break;
    case 5: fill(levant_lambdas<5>()); break;
    case 6: fill(levant_lambdas<6>()); break;
    default: fill(levant_lambdas<7>()); break;
  }
  for (int i = 0; i <= n; ++i)
    d.gains[static_cast<std::size_t>(i)] =
        d.lambdas[static_cast<std::size_t>(n - i)] *
        std::pow(L, static_cast<double>(i + 1) / static_cast<double>(n + 1));
  d.conditions[0] = {"L", "L >= sup|f^(n+1)| (stated by the user; the lambdas are then valid)",
                     levant_2003, L, L, false};
  const double c = calibration::differentiator_innovation[static_cast<std::size_t>(n)];
  if (!std::isnan(T) && !std::isnan(c)) {
    d.innovation_band = {c, L, static_cast<double>(n + 1), T, calibration::calibration_sweep};
    d.rule = {d.innovation_band.value(), detail::hold_samples(T)};
  }
  return d;
}
/// The same, throwing std::invalid_argument naming the bad parameter.
[[nodiscard]] inline DifferentiatorDesign differentiator(
    int n, double L, double T = std::numeric_limits<double>::quiet_NaN()) {
  return detail::enforced(try_differentiator(n, L, T));
}

}  // namespace hosm::design
