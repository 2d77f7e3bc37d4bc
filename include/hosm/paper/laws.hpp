#pragma once
/// @file
/// The control laws of the paper's Section VII, each as one declaration composed from hosm's
/// policies. Every gain is the paper's.
/// Equations: `docs/equations.md#eq-14`, `docs/equations.md#eq-18`, `docs/equations.md#eq-19`.

#include "hosm/controllers/deadband.hpp"
#include "hosm/controllers/disturbance_compensation.hpp"
#include "hosm/controllers/linear.hpp"
#include "hosm/controllers/sampled_controller.hpp"
#include "hosm/controllers/smooth_pi.hpp"
#include "hosm/controllers/sum.hpp"
#include "hosm/controllers/super_twisting.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/core/hot_path.hpp"
#include "hosm/core/tuning.hpp"
#include "hosm/differentiators/levant_differentiator.hpp"
#include "hosm/filters/filter_cascade.hpp"
#include "hosm/observers/super_twisting_observer.hpp"

#include <utility>
#include <limits>

namespace hosm::paper {

/// −f̂_smooth with the observer of eq. (15) (ρ1 = 3, ρ0 = 4) and the cascade of eq. (16).
template <Signal V>
using PaperCompensation = DisturbanceCompensation<SuperTwistingObserver<V>, PaperFilterCascade<V>>;

/// The observer of eq. (15) with the paper's gains ρ1 = 3, ρ0 = 4.
template <Signal V>
[[nodiscard]] SuperTwistingObserver<V> paper_observer() {
  return {scalar_of<V>(3), scalar_of<V>(4)};
}

/// The cascade of eq. (16) with the paper's gains: SuperTwistingFilter{1.5, 2}, then
/// NonlinearManifoldFilter{0.2, 10, 5}.
template <Signal V>
[[nodiscard]] PaperFilterCascade<V> paper_filter_cascade() {
  using S = scalar_of<V>;
  return {SuperTwistingFilter<V>{S(1.5), S(2)}, NonlinearManifoldFilter<V>{S(0.2), S(10), S(5)}};
}

/// The −f̂_smooth term of eqs. (14) and (18): observer (15) and cascade (16).
template <Signal V>
[[nodiscard]] PaperCompensation<V> paper_compensation() {
  return {paper_observer<V>(), paper_filter_cascade<V>()};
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

/// −f̂: eq. (11) with the observer's raw estimate and no low-pass filter, the study variant of
/// the accuracy-order sweep (scenario `smooth_no_filter`). output: f̂_k = observer.estimate(σ_k),
/// return −f̂_k; advance: observer.advance(σ_k, u_applied, T). `estimate()` and
/// `smooth_estimate()` both return f̂_k (there is no f̂_smooth). Models ControlLaw.
template <DisturbanceObserver Observer>
class ObserverCompensation {
 public:
  /// The observer's signal (σ, u, f̂).
  using signal_type = typename Observer::signal_type;
  /// The floating-point type of signal_type's channels.
  using scalar_type = scalar_of<signal_type>;

  /// The gains: the observer's.
  struct Gains {
    /// The observer's gains.
    typename Observer::Gains observer;
    /// The observer's check.
    [[nodiscard]] ConfigStatus check() const noexcept { return observer.check(); }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The state: the observer's. (The f̂_k that `output` caches for `advance` is recomputed at
  /// every output: not state.)
  struct State {
    /// The observer's state.
    typename Observer::State observer;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// The term around `observer` (its states at their initial values).
  explicit ObserverCompensation(Observer observer) : observer_(std::move(observer)) {}

  /// −f̂_k, f̂_k = observer.estimate(σ_k) from the observer's prior state.
  [[nodiscard]] HOSM_HOT_PATH signal_type output(const Sample<signal_type>& s) {
    f_hat_ = observer_.estimate(s.sigma);
    return signal_type(-f_hat_);
  }
  /// Advances the observer with σ_k and the total applied control u_applied over T.
  HOSM_HOT_PATH void advance(const Sample<signal_type>& s, const signal_type& u_applied) {
    observer_.advance(s.sigma, u_applied, s.period);
  }
  /// Resets the observer and the stored f̂.
  void reset() {
    observer_.reset();
    f_hat_ = zero_signal<signal_type>();
  }

  /// f̂_k of the last output.
  [[nodiscard]] const signal_type& estimate() const noexcept { return f_hat_; }
  /// f̂_k as well: the term applies the raw estimate.
  [[nodiscard]] const signal_type& smooth_estimate() const noexcept { return f_hat_; }
  /// The observer (its telemetry and convergence monitor).
  [[nodiscard]] const Observer& observer() const noexcept { return observer_; }

  /// The observer's gains now.
  [[nodiscard]] Gains gains() const noexcept
    requires Tunable<Observer>
  {
    return {observer_.gains()};
  }
  /// The observer's `set_gains` (every state kept).
  ConfigStatus set_gains(const Gains& g) noexcept
    requires Tunable<Observer>
  {
    return observer_.set_gains(g.observer);
  }
  /// A snapshot of the state.
  [[nodiscard]] State state() const noexcept
    requires Restorable<Observer>
  {
    return {observer_.state()};
  }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept
    requires Restorable<Observer>
  {
    observer_.set_state(s.observer);
  }

 private:
  Observer observer_;
  signal_type f_hat_ = zero_signal<signal_type>();
};

/// Eq. (14) with the raw observer estimate instead of f̂_smooth (no filter cascade (16)):
/// u = −10σ − 0.05·sig(σ)^½ − 5·∫sig(σ)^⅓dτ − f̂, observer (15) with ρ1 = 3, ρ0 = 4. Not a law
/// of the paper: the contrast that shows what the cascade costs in accuracy order.
template <Signal V>
[[nodiscard]] auto eq14_no_filter_law() {
  using S = scalar_of<V>;
  return Linear<V>{S(10)} + SmoothPI<V>{S(0.05), S(5)} +
         ObserverCompensation{paper_observer<V>()};
}

/// −f̂_smooth with the observer of eq. (15) (ρ1 = 3, ρ0 = 4) and, instead of the cascade (16),
/// Levant's second-order differentiator used as the filter (f̂_smooth = its z_0), with
/// L = 2 ≥ 2·sup|d³f/dt³| near σ = 0 (f = e^σ − 1 + sin t). Not the paper's: the option of
/// issue 18, which keeps the asymptotic order ≈ 2 or better where the cascade (16) falls to
/// ≈ 1.5, with hf_fraction < 0.05 (README, "Accuracy order").
template <Signal V>
using LevantFilteredCompensation =
    DisturbanceCompensation<SuperTwistingObserver<V>, LevantDifferentiator<V, 2>>;

/// The compensation above: observer (15) and Levant's differentiator of order 2 with L = `lipschitz` ≥ sup|d³f/dt³| (2 for the paper's f).
template <Signal V>
[[nodiscard]] LevantFilteredCompensation<V> levant_filtered_compensation(
    scalar_of<V> lipschitz = scalar_of<V>(2)) {
  return {SuperTwistingObserver<V>{scalar_of<V>(3), scalar_of<V>(4)},
          LevantDifferentiator<V, 2>{lipschitz}};
}

/// Eq. (14) with levant_filtered_compensation instead of paper_compensation (scenario
/// `smooth_levant_filter`): u = −10σ − 0.05·sig(σ)^½ − 5·∫sig(σ)^⅓dτ − z_0.
template <Signal V>
[[nodiscard]] auto eq14_levant_filter_law() {
  using S = scalar_of<V>;
  return Linear<V>{S(10)} + SmoothPI<V>{S(0.05), S(5)} + levant_filtered_compensation<V>();
}

/// The law type of eq. (14).
template <Signal V>
using Eq14Law = decltype(eq14_law<V>());
/// The law type of eq. (18).
template <Signal V>
using Eq18Law = decltype(eq18_law<V>());
/// The law type of eq. (19).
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
/// The law type of eq. (14) without the filter cascade.
template <Signal V>
using Eq14NoFilterLaw = decltype(eq14_no_filter_law<V>());
/// Eq. (14) without the filter cascade, at sample period T.
template <Signal V>
[[nodiscard]] SampledController<Eq14NoFilterLaw<V>> eq14_no_filter(
    scalar_of<V> T = scalar_of<V>(1e-3)) {
  return {eq14_no_filter_law<V>(), T};
}
/// The law type of eq. (14) with the Levant-differentiator filter.
template <Signal V>
using Eq14LevantFilterLaw = decltype(eq14_levant_filter_law<V>());
/// Eq. (14) with the Levant-differentiator filter, at sample period T.
template <Signal V>
[[nodiscard]] SampledController<Eq14LevantFilterLaw<V>> eq14_levant_filter(
    scalar_of<V> T = scalar_of<V>(1e-3)) {
  return {eq14_levant_filter_law<V>(), T};
}
/// The eq. (18) controller at sample period T (throws std::invalid_argument on a bad T).
template <Signal V>
[[nodiscard]] SampledController<Eq18Law<V>> eq18(
    scalar_of<V> T = scalar_of<V>(1e-3),
    scalar_of<V> max_abs_sigma = std::numeric_limits<scalar_of<V>>::infinity(),
    scalar_of<V> out_of_range_time = std::numeric_limits<scalar_of<V>>::infinity()) {
  return {eq18_law<V>(), T, max_abs_sigma, out_of_range_time};
}
/// The eq. (19) controller at sample period T (throws std::invalid_argument on a bad T).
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
/// try_eq14 for eq. (18).
template <Signal V>
[[nodiscard]] Result<SampledController<Eq18Law<V>>> try_eq18(
    scalar_of<V> T = scalar_of<V>(1e-3)) {
  return try_make<SampledController<Eq18Law<V>>>(eq18_law<V>(), T);
}
/// try_eq14 for eq. (19).
template <Signal V>
[[nodiscard]] Result<SampledController<Eq19Law<V>>> try_eq19(
    scalar_of<V> T = scalar_of<V>(1e-3)) {
  return try_make<SampledController<Eq19Law<V>>>(eq19_law<V>(), T);
}

}  // namespace hosm::paper
