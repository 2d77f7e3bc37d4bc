#pragma once
/// @file
/// Stage 1 of the paper's low-pass filter cascade, eq. (16): a super-twisting filter.
/// Equations: `docs/equations.md#eq-16-stage-1`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/convergence.hpp"
#include "hosm/core/integral_clamp.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/signal.hpp"

#include <concepts>

namespace hosm {

/// z3 tracks its input x (the observer's f̂) in finite time (eq. 16, first line):
///   dz3/dt = λ1·sig(x − z3)^½ + λ0·∫sign(x − z3)dτ,  λ1 = 1.5, λ0 = 2 in the paper.
/// Forward Euler at T: z3_{k+1} = z3_k + T·(λ1·sig(e_k)^½ + λ0·w_k), w_{k+1} = w_k + T·sign(e_k),
/// e_k = x_k − z3_k. Output y_k = z3_k. Preconditions: λ1, λ0 > 0. Models Filter.
template <Signal V, class Clamp = NoIntegralClamp>
class SuperTwistingFilter {
 public:
  /// The signal type: a scalar or a fixed-size Eigen vector, one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;

  /// The gains (λ1, λ0) of eq. (16), first line, for `gains()` / `set_gains()`.
  struct Gains {
    /// λ1 > 0, the gain of sig(x − z3)^½: one per channel, or one for all.
    Gain<V> lambda1;
    /// λ0 > 0, the gain of ∫sign(x − z3)dτ; must exceed sup|ẍ|: one per channel, or one for all.
    Gain<V> lambda0;
    /// λ1, λ0 finite and > 0; the error names the first that is not.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::first_error(config::positive("SuperTwistingFilter", "lambda1", lambda1),
                                 config::positive("SuperTwistingFilter", "lambda0", lambda0));
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The state: z3, w and the monitor's counters.
  struct State {
    /// z3, the filtered signal.
    V z3;
    /// w = ∫sign(x − z3)dτ.
    V integral;
    /// The convergence monitor's measure and counts.
    typename ConvergenceMonitor<V>::State monitor;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// From the Gains aggregate; the same preconditions.
  explicit SuperTwistingFilter(const Gains& g, Clamp clamp = Clamp{})
      : SuperTwistingFilter(g.lambda1, g.lambda0, clamp) {}
  /// λ1, λ0 > 0 (else std::invalid_argument), required: λ0 must exceed the plant's
  /// sup|d²f̂/dt²| (design::filter); eq. 16's 1.5 and 2 are in paper::paper_filter_cascade.
  /// `clamp` limits w.
  SuperTwistingFilter(Gain<V> lambda1, Gain<V> lambda0, Clamp clamp = Clamp{})
      : lambda1_(lambda1), lambda0_(lambda0), clamp_(clamp) {
    enforce(check(lambda1, lambda0, clamp));
  }
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(Gain<V> lambda1, Gain<V> lambda0,
                                          const Clamp& clamp = Clamp{}) noexcept {
    return config::first_error(Gains{lambda1, lambda0}.check(), clamp.check());
  }

  /// y_k = z3_k, from the prior state.
  [[nodiscard]] const V& output() const noexcept { return z3_; }

  /// One forward-Euler step of z3 and w with the input x_k (the observer's f̂_k).
  void advance(const V& input, scalar_type T) noexcept {
    for_each_channel<V>([&](int i) { advance_channel(channel(input, i), T, i); });
  }

  /// Channel i of `output()` (ChannelwiseFilter).
  [[nodiscard]] scalar_type output_channel(int i) const noexcept { return channel(z3_, i); }
  /// Channel i of `advance`: e_i = x_i − z3_i, z3_i += T·(λ1·sig(e_i)^½ + λ0·w_i),
  /// w_i += T·sign(e_i), then the clamp.
  void advance_channel(scalar_type input, scalar_type T, int i) noexcept {
    const scalar_type z3 = channel(z3_, i);
    const scalar_type w = channel(w_, i);
    const scalar_type e = input - z3;
    channel(z3_, i) =
        flush_subnormal(scalar_type(
            z3 + T * (channel(lambda1_, i) * sig_half(e) + channel(lambda0_, i) * w)));
    scalar_type w_next = w + T * sign(e);
    apply_clamp(clamp_, w_next);
    channel(w_, i) = w_next;
    monitor_.record(std::fabs(e), i);
  }

  /// z3 = w = 0.
  void reset() noexcept {
    monitor_.reset();
    z3_ = zero_signal<V>();
    w_ = zero_signal<V>();
  }

  /// z3, the filtered signal.
  [[nodiscard]] const V& z3() const noexcept { return z3_; }
  /// w = ∫sign(x − z3)dτ.
  [[nodiscard]] const V& integral() const noexcept { return w_; }
  /// λ1, the gain of sig(x − z3)^½.
  [[nodiscard]] Gain<V> lambda1() const noexcept { return lambda1_; }
  /// λ0, the gain of ∫sign(x − z3)dτ; must exceed sup|ẍ|.
  [[nodiscard]] Gain<V> lambda0() const noexcept { return lambda0_; }

  /// The gains now.
  [[nodiscard]] Gains gains() const noexcept { return {lambda1_, lambda0_}; }
  /// Replaces the gains when `g.check()` passes and returns its status; otherwise changes
  /// nothing. z3 and w are kept.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) {
      lambda1_ = g.lambda1;
      lambda0_ = g.lambda0;
    }
    return status;
  }
  /// A snapshot of the state.
  [[nodiscard]] State state() const noexcept { return {z3_, w_, monitor_.state()}; }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept {
    z3_ = s.z3;
    w_ = s.integral;
    monitor_.set_state(s.monitor);
  }

  /// Convergence monitor (core/convergence.hpp): the measure is the stage error |x_k − z3_k|
  /// at each advance; converged when it stayed within `rule.tolerance` for
  /// `rule.hold_samples` samples (hosm::design::filter_cascade gives the tolerance). It does
  /// not when λ0 is below sup|ẍ| (the input's second derivative): z3 then cannot follow x.
  /// Read it in `telemetry().convergence`.
  void set_convergence_rule(const ConvergenceRule<scalar_type>& rule) noexcept {
    monitor_.set_rule(rule);
  }

  /// What the filter holds now, as plain values.
  struct Telemetry {
    V z3;        ///< the output
    V integral;  ///< w = ∫sign(x − z3)dτ
    /// The convergence monitor: max |x_k − z3_k| over the channels and the samples within
    /// the band, and converged().
    ConvergenceTelemetry<scalar_type> convergence;
  };
  /// The telemetry now.
  [[nodiscard]] Telemetry telemetry() const noexcept { return {z3_, w_, monitor_.telemetry()}; }

 private:
  Gain<V> lambda1_;
  Gain<V> lambda0_;
  Clamp clamp_;
  V z3_ = zero_signal<V>();
  V w_ = zero_signal<V>();
  ConvergenceMonitor<V> monitor_{};
};

/// Deduces the scalar type from the gains.
template <std::floating_point S>
SuperTwistingFilter(S, S) -> SuperTwistingFilter<S>;

}  // namespace hosm
