#pragma once
/// @file
/// Disturbance compensation, eq. (11): the term −f̂_smooth, from a disturbance observer and a
/// low-pass filter on its estimate.
/// Equations: `docs/equations.md#eq-11`, `docs/equations.md#order-of-operations`.

#include "hosm/core/concepts.hpp"
#include "hosm/core/hot_path.hpp"
#include "hosm/core/parts.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"
#include "hosm/core/tuning.hpp"

#include <concepts>
#include <tuple>
#include <utility>

namespace hosm {

/// u = −f̂_smooth, with f̂ from `Observer` (eq. 12/15) and f̂_smooth = `LowPass` applied to f̂
/// (eq. 13/16). Order within a sample (`docs/equations.md#order-of-operations`):
///  output: f̂_k = observer.estimate(σ_k); f̂_smooth,k = filter.output() (prior state);
///          return −f̂_smooth,k;
///  advance: filter.advance(f̂_k, T); observer.advance(σ_k, u_applied, T), where u_applied
///          is the TOTAL control applied at sample k (the whole law's, after saturation).
/// Models ControlLaw.
template <DisturbanceObserver Observer, Filter LowPass>
  requires std::same_as<typename Observer::signal_type, typename LowPass::signal_type>
class DisturbanceCompensation {
 public:
  /// The observer's signal type.
  using signal_type = typename Observer::signal_type;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<signal_type>;

  /// The gains of the observer and of the filter.
  struct Gains {
    /// The observer's gains (eq. 12/15).
    typename Observer::Gains observer;
    /// The filter's gains (eq. 13/16).
    typename LowPass::Gains filter;
    /// The observer's check, then the filter's.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::first_error(observer.check(), filter.check());
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The states of the observer and the filter. (The f̂_k and f̂_smooth,k that `output` caches
  /// for `advance` and for telemetry are recomputed at every output: not state.)
  struct State {
    /// The observer's state.
    typename Observer::State observer;
    /// The filter's state.
    typename LowPass::State filter;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// `observer` estimates f̂ (eq. 12/15), `filter` smooths it into f̂_smooth (eq. 13/16).
  DisturbanceCompensation(Observer observer, LowPass filter)
      : observer_(std::move(observer)), filter_(std::move(filter)) {}

  /// −f̂_smooth,k: caches f̂_k = observer.estimate(σ_k) and the filter's prior output.
  [[nodiscard]] HOSM_HOT_PATH signal_type output(const Sample<signal_type>& s) {
    f_hat_ = observer_.estimate(s.sigma);
    f_smooth_ = filter_.output();
    return signal_type(-f_smooth_);
  }

  /// Advances the filter with f̂_k, then the observer with σ_k and the total applied control.
  HOSM_HOT_PATH void advance(const Sample<signal_type>& s, const signal_type& u_applied) {
    filter_.advance(f_hat_, s.period);
    observer_.advance(s.sigma, u_applied, s.period);
  }

  /// Channel i of `output` (ChannelwiseLaw, when the observer and the filter have channel
  /// kernels): f̂_i from the observer, f̂_smooth,i from the filter's prior state, −f̂_smooth,i.
  [[nodiscard]] scalar_type output_channel(const Sample<scalar_type>& s, int i)
    requires(ChannelwiseObserver<Observer> && ChannelwiseFilter<LowPass>)
  {
    channel(f_hat_, i) = observer_.estimate_channel(s.sigma, i);
    const scalar_type smooth = filter_.output_channel(i);
    channel(f_smooth_, i) = smooth;
    return -smooth;
  }
  /// Channel i of `advance`, in the same order (filter, then observer).
  void advance_channel(const Sample<scalar_type>& s, scalar_type u_applied, int i)
    requires(ChannelwiseObserver<Observer> && ChannelwiseFilter<LowPass>)
  {
    filter_.advance_channel(channel(f_hat_, i), s.period, i);
    observer_.advance_channel(s.sigma, u_applied, s.period, i);
  }

  /// Resets observer and filter; the cached f̂ and f̂_smooth = 0.
  void reset() {
    observer_.reset();
    filter_.reset();
    f_hat_ = zero_signal<signal_type>();
    f_smooth_ = zero_signal<signal_type>();
  }

  /// f̂_k of the last output.
  [[nodiscard]] const signal_type& estimate() const noexcept { return f_hat_; }
  /// f̂_smooth,k of the last output.
  [[nodiscard]] const signal_type& smooth_estimate() const noexcept { return f_smooth_; }
  /// The observer.
  [[nodiscard]] const Observer& observer() const noexcept { return observer_; }
  /// The low-pass filter.
  [[nodiscard]] const LowPass& filter() const noexcept { return filter_; }

  /// The observer's and the filter's gains now.
  [[nodiscard]] Gains gains() const noexcept
    requires(Tunable<Observer> && Tunable<LowPass>)
  {
    return {observer_.gains(), filter_.gains()};
  }
  /// Replaces both parts' gains when `g.check()` passes (both checked before either changes)
  /// and returns its status; otherwise changes nothing. Every state is kept.
  ConfigStatus set_gains(const Gains& g) noexcept
    requires(Tunable<Observer> && Tunable<LowPass>)
  {
    const ConfigStatus status = g.check();
    if (status.ok()) {
      (void)observer_.set_gains(g.observer);
      (void)filter_.set_gains(g.filter);
    }
    return status;
  }
  /// A snapshot of every state.
  [[nodiscard]] State state() const noexcept
    requires(Restorable<Observer> && Restorable<LowPass>)
  {
    return {observer_.state(), filter_.state()};
  }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept
    requires(Restorable<Observer> && Restorable<LowPass>)
  {
    observer_.set_state(s.observer);
    filter_.set_state(s.filter);
  }

  /// The observer and the filter, for `get<T>()` (Composite).
  [[nodiscard]] auto parts() const noexcept { return std::tie(observer_, filter_); }
  /// The one component of type T inside (the observer or the filter), see find_part.
  template <class T>
  [[nodiscard]] const T& get() const noexcept {
    return find_part<T>(*this);
  }

  /// Plain telemetry: f̂_k and f̂_smooth,k of the last output.
  struct Telemetry {
    /// f̂_k, the observer's estimate (eq. 12).
    signal_type estimate;
    /// f̂_smooth,k, the filter's output (eq. 13); the term outputs −f̂_smooth,k.
    signal_type smooth_estimate;
  };
  /// The snapshot at the last output.
  [[nodiscard]] Telemetry telemetry() const noexcept { return {f_hat_, f_smooth_}; }

 private:
  Observer observer_;
  LowPass filter_;
  signal_type f_hat_ = zero_signal<signal_type>();
  signal_type f_smooth_ = zero_signal<signal_type>();
};

/// Deduces the observer and filter types.
template <class O, class F>
DisturbanceCompensation(O, F) -> DisturbanceCompensation<O, F>;

}  // namespace hosm
