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
#include "hosm/core/gain.hpp"

#include <cstddef>
#include <concepts>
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

/// Linear: per channel (a vector law's k_i checked on each channel; a finding names the
/// channel, "Linear gain k (channel 2) = ...", a scalar law's does not).
template <Signal V>
void stability_findings(const Linear<V>& term, double T, StabilityReport& r) {
  const Gain<V> gain = term.gain();
  for_each_channel<V>([&](int i) {
    const double k = static_cast<double>(channel(gain, i));
    const double kT = k * T;
    const std::string name =
        std::floating_point<V> ? std::string("Linear gain k")
                               : "Linear gain k (channel " + std::to_string(i) + ")";
    if (kT >= 2.0) {
      r.warnings.push_back(name + " = " + gain_text(k) + " at T = " + gain_text(T) +
                           " s gives k*T = " + gain_text(kT) +
                           " >= 2: the sampled loop sigma_{k+1} = (1 - k*T)*sigma_k is unstable");
    } else if (kT >= 1.0) {
      r.warnings.push_back(name + " = " + gain_text(k) + " at T = " + gain_text(T) +
                           " s gives k*T = " + gain_text(kT) +
                           " >= 1: the sampled loop overshoots zero every sample (stable only "
                           "below 2)");
    }
  });
}

/// FixedTimeSMC: per channel (a vector law's finding names the channel, a scalar law's not).
template <Signal V>
void stability_findings(const FixedTimeSMC<V>& term, double T, StabilityReport& r) {
  const auto g = term.gains();
  for_each_channel<V>([&](int i) {
    const double radius =
        static_cast<double>(term.sampled_escape_radius(static_cast<scalar_of<V>>(T), i));
    const std::string where =
        std::floating_point<V> ? std::string() : " (channel " + std::to_string(i) + ")";
    r.warnings.push_back("FixedTimeSMC" + where + " k2 = " +
                         gain_text(static_cast<double>(channel(g.k2, i))) + ", beta = " +
                         gain_text(static_cast<double>(channel(g.beta, i))) + " at T = " +
                         gain_text(T) +
                         " s: the sampled loop diverges from |sigma0| > (2/(k2*T))^(1/(beta-1)) = " +
                         gain_text(radius) + "; its settling-time bound holds only below that");
  });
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
