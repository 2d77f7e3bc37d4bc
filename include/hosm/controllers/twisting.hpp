#pragma once
/// @file
/// Levant's twisting algorithm (Levant 1993), with dσ/dt from a robust exact differentiator,
/// and `Integrated<Law>`, which applies a law to du/dt: the standard way (Levant 1993) to use a
/// second-order algorithm on a relative-degree-one plant such as the paper's eq. (1).
/// Equations: `docs/equations.md#twisting`, `docs/equations.md#integrated`.

#include "hosm/core/concepts.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/integral_clamp.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"
#include "hosm/core/tuning.hpp"
#include "hosm/differentiators/levant_differentiator.hpp"

#include <concepts>
#include <utility>

namespace hosm {

/// The twisting algorithm (A. Levant, "Sliding order and sliding accuracy in sliding mode
/// control", Int. J. Control 58(6), 1993):
///     u = −r1·sign(σ) − r2·sign(dσ/dt),
/// for a sliding variable of relative degree two, d²σ/dt² = h + g·u with |h| ≤ C and
/// 0 < K_m ≤ g ≤ K_M. Sufficient conditions for finite-time convergence to σ = dσ/dt = 0
/// (Levant 1993; Shtessel, Edwards, Fridman & Levant, "Sliding Mode Control and Observation",
/// 2014):
///     r1 > r2 > 0,   (r1 + r2)·K_m − C > (r1 − r2)·K_M + C,   (r1 − r2)·K_m > C,
/// i.e. for g = 1: r2 > C and r1 − r2 > C. Sampled at period T with exact dσ/dt it keeps
/// σ = O(T²), dσ/dt = O(T).
///
/// dσ/dt is not measured: `Diff` (a DerivativeEstimator, by default Levant's first-order
/// differentiator, i.e. the super-twisting differentiator, with L ≥ sup|d²σ/dt²| ≤ C + r1 + r2)
/// estimates it from the samples of σ. At sample k the law uses the differentiator's prior
/// estimate of dσ/dt(t_k), then `advance` feeds it σ_k. Channel by channel.
/// For a relative-degree-one plant (dσ/dt = f + u), use `Integrated<Twisting<…>>`: then
/// d²σ/dt² = df/dt + du/dt and C bounds |df/dt|.
/// Channel i with its own r1, r2 (each one per channel, or one for all).
/// Preconditions: r1 > r2 > 0 (on every channel). Models ControlLaw.
template <Signal V, DerivativeEstimator Diff = LevantDifferentiator<V, 1>>
  requires std::same_as<typename Diff::signal_type, V>
class Twisting {
 public:
  /// The signal type: a scalar or a fixed-size Eigen vector, one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// The estimator of dσ/dt (a DerivativeEstimator).
  using differentiator_type = Diff;

  /// The gains (r1, r2), for `gains()` / `set_gains()` (the differentiator keeps its own).
  struct Gains {
    /// r1 > r2, the gain on sign(σ): one per channel, or one for all.
    Gain<V> r1;
    /// r2 > 0, the gain on sign(dσ/dt): one per channel, or one for all.
    Gain<V> r2;
    /// r2 finite and > 0, r1 finite and > r2 (channel by channel); the error names the first
    /// that is not.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::first_error(
          config::positive("Twisting", "r2", r2), config::finite("Twisting", "r1", r1),
          config::each_channel<V>([this](int i) {
            return config::require(channel(r1, i) > channel(r2, i), "Twisting", "r1",
                                   static_cast<double>(channel(r1, i)), "> r2");
          }));
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The state: the differentiator's (`Diff::State`; state() and set_state() need one).
  struct State {
    /// The differentiator's estimates of σ, dσ/dt and its monitor.
    typename Diff::State differentiator;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// From the Gains aggregate and the differentiator; the same preconditions.
  Twisting(const Gains& g, Diff differentiator)
      : Twisting(g.r1, g.r2, std::move(differentiator)) {}
  /// Gains r1 > r2 > 0 (else std::invalid_argument) and the differentiator of σ.
  Twisting(Gain<V> r1, Gain<V> r2, Diff differentiator)
      : r1_(r1), r2_(r2), diff_(std::move(differentiator)) {
    enforce(check(r1, r2));
  }
  /// The gain check the constructor enforces (r2 > 0, r1 > r2), without throwing.
  [[nodiscard]] static ConfigStatus check(Gain<V> r1, Gain<V> r2) noexcept {
    return Gains{r1, r2}.check();
  }
  /// The constructor's argument list check, for `try_make<Twisting>(r1, r2, diff)`.
  [[nodiscard]] static ConfigStatus check(Gain<V> r1, Gain<V> r2, const Diff&) noexcept {
    return check(r1, r2);
  }

  /// u_k = −r1·sign(σ_k) − r2·sign(ŝ_k), ŝ_k the differentiator's prior estimate of dσ/dt.
  [[nodiscard]] V output(const Sample<V>& s) const noexcept {
    const V& sigma = s.sigma;
    const V sigma_dot = V(diff_.derivative(1));
    return generate_channels<V>([this, &sigma, &sigma_dot](int i) noexcept {
      return -channel(r1_, i) * sign(channel(sigma, i)) -
             channel(r2_, i) * sign(channel(sigma_dot, i));
    });
  }
  /// Feeds σ_k to the differentiator (moves it to sample k+1).
  void advance(const Sample<V>& s, const V&) noexcept { diff_.advance(s.sigma, s.period); }
  /// Resets the differentiator.
  void reset() noexcept { diff_.reset(); }

  /// The estimate of dσ/dt at the current sample.
  [[nodiscard]] V sigma_dot() const noexcept { return V(diff_.derivative(1)); }
  /// The differentiator.
  [[nodiscard]] const Diff& differentiator() const noexcept { return diff_; }
  /// r1, the gain on sign(σ).
  [[nodiscard]] Gain<V> r1() const noexcept { return r1_; }
  /// r2, the gain on sign(dσ/dt).
  [[nodiscard]] Gain<V> r2() const noexcept { return r2_; }

  /// The gains now.
  [[nodiscard]] Gains gains() const noexcept { return {r1_, r2_}; }
  /// Replaces r1 and r2 when `g.check()` passes and returns its status; otherwise changes
  /// nothing. The differentiator's state is kept.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) {
      r1_ = g.r1;
      r2_ = g.r2;
    }
    return status;
  }
  /// A snapshot of the state.
  [[nodiscard]] State state() const noexcept
    requires Restorable<Diff>
  {
    return {diff_.state()};
  }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept
    requires Restorable<Diff>
  {
    diff_.set_state(s.differentiator);
  }

 private:
  Gain<V> r1_;
  Gain<V> r2_;
  Diff diff_;
};

/// Deduces the signal type from the gains and the differentiator.
template <std::floating_point S, class D>
Twisting(S, S, D) -> Twisting<S, D>;

/// A law applied to the control rate: u = ∫v dτ with v the output of `Law`, so a second-order
/// algorithm designed for d²σ/dt² = h + v (twisting, continuous twisting) runs on a
/// relative-degree-one plant dσ/dt = f + u, with h = df/dt (Levant 1993: "the real control u
/// is the integral of the twisting control"; the u of the plant becomes continuous).
/// Discrete form: v_k = law.output(sample k), w_{k+1} = clamp(w_k + T·v_k), u_k = w_{k+1}
/// (the integral including sample k, so σ_k acts on u_k without a sample of delay); the inner
/// law is advanced with its own v_k. `Clamp` limits w (anti-windup, IntegralClamp).
/// Models ControlLaw.
template <ControlLaw Law, class Clamp = NoIntegralClamp>
class Integrated {
 public:
  /// The inner law's signal type.
  using signal_type = typename Law::signal_type;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<signal_type>;
  /// The inner law, whose output is du/dt.
  using law_type = Law;
  /// The gains: the inner law's (Integrated itself has none).
  struct Gains {
    /// The inner law's gains.
    typename Law::Gains law;
    /// The inner law's check.
    [[nodiscard]] ConfigStatus check() const noexcept { return law.check(); }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The state: the inner law's and w = ∫v dτ. (The v_k that `output` caches for `advance`
  /// is recomputed at every output: not state.)
  struct State {
    /// The inner law's state.
    typename Law::State law;
    /// w = ∫v dτ.
    signal_type integral;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// Wraps `law`; `clamp` limits the integral w (anti-windup).
  explicit Integrated(Law law, Clamp clamp = Clamp{})
      : law_(std::move(law)), clamp_(clamp) {
    enforce(clamp_.check());
  }

  /// u_k = w_k + T·v_k with v_k = law.output(s) (cached for advance).
  [[nodiscard]] signal_type output(const Sample<signal_type>& s) noexcept(
      noexcept(std::declval<Law&>().output(s))) {
    rate_ = law_.output(s);
    return next(s);
  }
  /// w_{k+1} = w_k + T·v_k; advances the inner law with its own v_k.
  void advance(const Sample<signal_type>& s, const signal_type&) noexcept(
      noexcept(std::declval<Law&>().advance(s, std::declval<const signal_type&>()))) {
    w_ = next(s);
    law_.advance(s, rate_);
  }
  /// Resets the inner law; w = v = 0.
  void reset() noexcept(noexcept(std::declval<Law&>().reset())) {
    law_.reset();
    w_ = zero_signal<signal_type>();
    rate_ = zero_signal<signal_type>();
  }

  /// w = ∫v dτ, the integral state (u of the last advanced sample).
  [[nodiscard]] const signal_type& integral() const noexcept { return w_; }
  /// v_k, the inner law's output at the last `output` (the commanded du/dt).
  [[nodiscard]] const signal_type& rate() const noexcept { return rate_; }
  /// The inner law.
  [[nodiscard]] const Law& law() const noexcept { return law_; }

  /// The inner law's gains now.
  [[nodiscard]] Gains gains() const noexcept
    requires Tunable<Law>
  {
    return {law_.gains()};
  }
  /// The inner law's `set_gains` (w is kept).
  ConfigStatus set_gains(const Gains& g) noexcept
    requires Tunable<Law>
  {
    return law_.set_gains(g.law);
  }
  /// A snapshot of the state.
  [[nodiscard]] State state() const noexcept
    requires Restorable<Law>
  {
    return {law_.state(), w_};
  }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept
    requires Restorable<Law>
  {
    law_.set_state(s.law);
    w_ = s.integral;
  }

 private:
  [[nodiscard]] signal_type next(const Sample<signal_type>& s) const noexcept {
    return clamp_(signal_type(w_ + s.period * rate_));
  }

  Law law_;
  Clamp clamp_;
  signal_type w_ = zero_signal<signal_type>();
  signal_type rate_ = zero_signal<signal_type>();
};

/// Deduces the wrapped law's type.
template <class Law>
Integrated(Law) -> Integrated<Law>;
/// Deduces the wrapped law's and the clamp's types.
template <class Law, class Clamp>
Integrated(Law, Clamp) -> Integrated<Law, Clamp>;

}  // namespace hosm
