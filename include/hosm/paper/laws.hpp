#pragma once
/// @file
/// The control laws of the paper's Section VII, each as one declaration composed from hosm's
/// policies. Every gain is the paper's.

#include "hosm/controllers/deadband.hpp"
#include "hosm/controllers/disturbance_compensation.hpp"
#include "hosm/controllers/linear.hpp"
#include "hosm/controllers/sampled_controller.hpp"
#include "hosm/controllers/smooth_pi.hpp"
#include "hosm/controllers/sum.hpp"
#include "hosm/controllers/super_twisting.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/filters/filter_cascade.hpp"
#include "hosm/observers/super_twisting_observer.hpp"

#include <limits>

namespace hosm::paper {

/// −f̂_smooth with the observer of eq. (15) (ρ1 = 3, ρ0 = 4) and the cascade of eq. (16).
template <Signal V>
using PaperCompensation = DisturbanceCompensation<SuperTwistingObserver<V>, PaperFilterCascade<V>>;

template <Signal V>
[[nodiscard]] PaperCompensation<V> paper_compensation() {
  return {SuperTwistingObserver<V>{scalar_of<V>(3), scalar_of<V>(4)}, paper_filter_cascade<V>()};
}

/// Eq. (14), Figs. 1–3: u = −10σ − 0.05·sig(σ)^½ − 5·∫sig(σ)^⅓dτ − f̂_smooth.
template <Signal V>
[[nodiscard]] auto eq14_law() {
  using S = scalar_of<V>;
  return Linear<V>{S(10)} + SmoothPI<V>{S(0.05), S(5)} + paper_compensation<V>();
}

/// Eq. (18), Figs. 4–5: u = −10σ − u1 − f̂_smooth, u1 = 0.01·sig(σ_db)^½ + 1·∫sig(σ_db)^⅓dτ,
/// σ_db = σ outside the deadband |σ| ≤ 2.5·10⁻⁶ (only u1 sees σ_db).
template <Signal V>
[[nodiscard]] auto eq18_law() {
  using S = scalar_of<V>;
  return Linear<V>{S(10)} +
         Deadbanded{SmoothPI<V>{S(0.01), S(1)}, Deadband<S>{S(2.5e-6)}} +
         paper_compensation<V>();
}

/// Eq. (19), Figs. 6–9: super-twisting, u = −10σ − 1.05·sig(σ)^½ − 1.4·∫sign(σ)dτ.
template <Signal V>
[[nodiscard]] auto eq19_law() {
  using S = scalar_of<V>;
  return Linear<V>{S(10)} + SuperTwisting<V>{S(1.05), S(1.4)};
}

template <Signal V>
using Eq14Law = decltype(eq14_law<V>());
template <Signal V>
using Eq18Law = decltype(eq18_law<V>());
template <Signal V>
using Eq19Law = decltype(eq19_law<V>());

/// The controllers, at sample period T (the paper's T = 10⁻³ s), with an optional plausible
/// range ±max_abs_sigma for σ and the time after which a σ beyond it is taken as real
/// (SampledController; defaults +Inf: only a non-finite σ is a fault, as in the paper's runs).
template <Signal V>
[[nodiscard]] SampledController<Eq14Law<V>> eq14(
    scalar_of<V> T = scalar_of<V>(1e-3),
    scalar_of<V> max_abs_sigma = std::numeric_limits<scalar_of<V>>::infinity(),
    scalar_of<V> out_of_range_time = std::numeric_limits<scalar_of<V>>::infinity()) {
  return {eq14_law<V>(), T, max_abs_sigma, out_of_range_time};
}
template <Signal V>
[[nodiscard]] SampledController<Eq18Law<V>> eq18(
    scalar_of<V> T = scalar_of<V>(1e-3),
    scalar_of<V> max_abs_sigma = std::numeric_limits<scalar_of<V>>::infinity(),
    scalar_of<V> out_of_range_time = std::numeric_limits<scalar_of<V>>::infinity()) {
  return {eq18_law<V>(), T, max_abs_sigma, out_of_range_time};
}
template <Signal V>
[[nodiscard]] SampledController<Eq19Law<V>> eq19(
    scalar_of<V> T = scalar_of<V>(1e-3),
    scalar_of<V> max_abs_sigma = std::numeric_limits<scalar_of<V>>::infinity(),
    scalar_of<V> out_of_range_time = std::numeric_limits<scalar_of<V>>::infinity()) {
  return {eq19_law<V>(), T, max_abs_sigma, out_of_range_time};
}

/// The same controllers without exceptions (for `-fno-exceptions` builds, or to report a bad
/// T as a value): a `Result` holding the controller, or the ConfigStatus naming the bad
/// sample period. The laws' own gains are the paper's constants and always valid.
template <Signal V>
[[nodiscard]] Result<SampledController<Eq14Law<V>>> try_eq14(
    scalar_of<V> T = scalar_of<V>(1e-3)) {
  return try_make<SampledController<Eq14Law<V>>>(eq14_law<V>(), T);
}
template <Signal V>
[[nodiscard]] Result<SampledController<Eq18Law<V>>> try_eq18(
    scalar_of<V> T = scalar_of<V>(1e-3)) {
  return try_make<SampledController<Eq18Law<V>>>(eq18_law<V>(), T);
}
template <Signal V>
[[nodiscard]] Result<SampledController<Eq19Law<V>>> try_eq19(
    scalar_of<V> T = scalar_of<V>(1e-3)) {
  return try_make<SampledController<Eq19Law<V>>>(eq19_law<V>(), T);
}

}  // namespace hosm::paper
