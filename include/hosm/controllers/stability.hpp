#pragma once
/// @file
/// check_stability: gains that make the sampled loop unstable at a sample period T,
/// reported, not rejected (a user may want them, e.g. to study the instability). The
/// example programs call it and print its findings as warnings.
///
/// The finding so far: a linear term u = −k·σ (Linear, the paper's "−10σ") on the
/// integrator-like plant σ̇ = u + f is, sampled with a zero-order hold, the map
/// σ_{k+1} = (1 − k·T)·σ_k, stable only for |1 − k·T| < 1, i.e. k·T < 2 (for k·T ≥ 1 it
/// already overshoots every sample: a warning too). FixedTimeSMC's β term, sampled, is stable
/// only from |σ0| below its escape radius (2/(k2·T))^{1/(β−1)} (a warning that names it: the
/// fixed-time claim of the sampled loop holds only inside it). Terms without a known
/// discrete-time condition report nothing.
/// Equations: `docs/equations.md#linear-term-stability`.

#include "hosm/controllers/deadband.hpp"
#include "hosm/controllers/fixed_time_smc.hpp"
#include "hosm/controllers/linear.hpp"
#include "hosm/controllers/sampled_controller.hpp"
#include "hosm/controllers/sum.hpp"

#include <cstddef>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

namespace hosm {

/// What check_stability found: one sentence per finding, empty when nothing was found.
struct StabilityReport {
  /// One sentence per finding, with the gain, T and the condition it breaks.
  std::vector<std::string> warnings;
  /// No finding: every term with a known discrete-time condition meets it.
  [[nodiscard]] bool stable() const noexcept { return warnings.empty(); }
};

namespace detail {

inline std::string gain_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

template <class Term>
void stability_findings(const Term&, double, StabilityReport&) {}  // no known condition

template <Signal V>
void stability_findings(const Linear<V>& term, double T, StabilityReport& r) {
  const double kT = static_cast<double>(term.gain()) * T;
  if (kT >= 2.0) {
    r.warnings.push_back("Linear gain k = " + gain_text(static_cast<double>(term.gain())) +
                         " at T = " + gain_text(T) + " s gives k*T = " + gain_text(kT) +
                         " >= 2: the sampled loop sigma_{k+1} = (1 - k*T)*sigma_k is unstable");
  } else if (kT >= 1.0) {
    r.warnings.push_back("Linear gain k = " + gain_text(static_cast<double>(term.gain())) +
                         " at T = " + gain_text(T) + " s gives k*T = " + gain_text(kT) +
                         " >= 1: the sampled loop overshoots zero every sample (stable only "
                         "below 2)");
  }
}

template <Signal V>
void stability_findings(const FixedTimeSMC<V>& term, double T, StabilityReport& r) {
  const auto g = term.gains();
  const double radius = static_cast<double>(term.sampled_escape_radius(static_cast<scalar_of<V>>(T)));
  r.warnings.push_back("FixedTimeSMC k2 = " + gain_text(static_cast<double>(g.k2)) + ", beta = " +
                       gain_text(static_cast<double>(g.beta)) + " at T = " + gain_text(T) +
                       " s: the sampled loop diverges from |sigma0| > (2/(k2*T))^(1/(beta-1)) = " +
                       gain_text(radius) + "; its settling-time bound holds only below that");
}

template <ControlLaw Term>
void stability_findings(const Deadbanded<Term>& d, double T, StabilityReport& r) {
  stability_findings(d.term(), T, r);
}

template <class... Terms>
void stability_findings(const LawSum<Terms...>& sum, double T, StabilityReport& r) {
  std::apply([&](const auto&... term) { (stability_findings(term, T, r), ...); }, sum.terms());
}

}  // namespace detail

/// The findings for `law` run at sample period T (seconds).
template <class Law>
[[nodiscard]] StabilityReport check_stability(const Law& law, double T) {
  StabilityReport r;
  detail::stability_findings(law, T, r);
  return r;
}

/// The findings for a controller's law at the controller's own sample period.
template <ControlLaw Law>
[[nodiscard]] StabilityReport check_stability(const SampledController<Law>& controller) {
  return check_stability(controller.law(), static_cast<double>(controller.sample_period()));
}

}  // namespace hosm
