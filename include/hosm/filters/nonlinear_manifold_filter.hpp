#pragma once
/// @file
/// Stage 2 of the paper's low-pass filter cascade, eq. (16): a filter on a nonlinear dynamic
/// sliding manifold J (the paper's ref. [18]).
/// Equations: `docs/equations.md#eq-16-stage-2`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/convergence.hpp"
#include "hosm/core/integral_clamp.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/signal.hpp"

#include <concepts>

namespace hosm {

/// z1 tracks its input z3 through the manifold J (eq. 16, with the paper's c = 0.2,
/// k1 = 10, k2 = 5):
///   J = (z3 − z1) + c·∫sig(z3 − z1)^⅔dτ,  dz1/dt = z2 + k1·sig(J)^½,  dz2/dt = k2·sign(J).
/// Reconstruction: signs +k1, +k2 (`docs/equations.md#eq-16`): a super-twisting on J drives
/// J → 0 in finite time, and on J = 0, d(z3 − z1)/dt = −c·sig(z3 − z1)^⅔, so z1 reaches z3
/// in finite time too.
/// Forward Euler at T with d_k = x_k − z1_k, J_k = d_k + c·q_k:
///   z1 += T·(z2 + k1·sig(J_k)^½),  z2 += T·k2·sign(J_k),  q += T·sig(d_k)^⅔.
/// Output y_k = z1_k. Preconditions: c, k1, k2 > 0. `Clamp` limits z2 and q. Models Filter.
template <Signal V, class Clamp = NoIntegralClamp>
class NonlinearManifoldFilter {
 public:
  /// The signal type: a scalar or a fixed-size Eigen vector, one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;

  /// The gains (c, k1, k2) of eq. (16), second stage, for `gains()` / `set_gains()`.
  struct Gains {
    /// c > 0, the gain of ∫sig(z3 − z1)^⅔dτ in J: one per channel, or one for all.
    Gain<V> manifold_gain;
    /// k1 > 0, the gain of sig(J)^½ in dz1/dt: one per channel, or one for all.
    Gain<V> k1;
    /// k2 > 0, the gain of sign(J) in dz2/dt: one per channel, or one for all.
    Gain<V> k2;
    /// c, k1, k2 finite and > 0; the error names the first that is not.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::first_error(
          config::positive("NonlinearManifoldFilter", "manifold_gain", manifold_gain),
          config::positive("NonlinearManifoldFilter", "k1", k1),
          config::positive("NonlinearManifoldFilter", "k2", k2));
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The state: z1, z2, q, the J of the last advance and the monitor's counters.
  struct State {
    /// z1, the output.
    V z1;
    /// z2, the super-twisting integral state on J.
    V z2;
    /// q = ∫sig(z3 − z1)^⅔dτ.
    V integral;
    /// J of the last advance.
    V manifold;
    /// The convergence monitor's measure and counts.
    typename ConvergenceMonitor<V>::State monitor;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// From the Gains aggregate; the same preconditions.
  explicit NonlinearManifoldFilter(const Gains& g, Clamp clamp = Clamp{})
      : NonlinearManifoldFilter(g.manifold_gain, g.k1, g.k2, clamp) {}
  /// c, k1, k2 > 0 (else std::invalid_argument), required (design::filter); eq. 16's 0.2, 10
  /// and 5 are in paper::paper_filter_cascade. `clamp` limits z2 and q.
  NonlinearManifoldFilter(Gain<V> manifold_gain, Gain<V> k1, Gain<V> k2,
                          Clamp clamp = Clamp{})
      : c_(manifold_gain), k1_(k1), k2_(k2), clamp_(clamp) {
    enforce(check(manifold_gain, k1, k2, clamp));
  }
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(Gain<V> manifold_gain, Gain<V> k1,
                                          Gain<V> k2, const Clamp& clamp = Clamp{}) noexcept {
    return config::first_error(Gains{manifold_gain, k1, k2}.check(), clamp.check());
  }

  /// y_k = z1_k, from the prior state (f̂_smooth,k in the paper's cascade).
  [[nodiscard]] const V& output() const noexcept { return z1_; }

  /// One forward-Euler step of z1, z2 and q with the input x_k = z3_k.
  void advance(const V& input, scalar_type T) noexcept {
    for_each_channel<V>([&](int i) { advance_channel(channel(input, i), T, i); });
  }

  /// Channel i of `output()` (ChannelwiseFilter).
  [[nodiscard]] scalar_type output_channel(int i) const noexcept { return channel(z1_, i); }
  /// Channel i of `advance`: d_i = x_i − z1_i, J_i = d_i + c·q_i,
  /// z1_i += T·(z2_i + k1·sig(J_i)^½), z2_i += T·k2·sign(J_i), q_i += T·sig(d_i)^⅔,
  /// with the clamp on z2_i and q_i.
  void advance_channel(scalar_type input, scalar_type T, int i) noexcept {
    const scalar_type z1 = channel(z1_, i);
    const scalar_type z2 = channel(z2_, i);
    const scalar_type q = channel(q_, i);
    const scalar_type d = input - z1;
    const scalar_type manifold = flush_subnormal(scalar_type(d + channel(c_, i) * q));
    channel(manifold_, i) = manifold;
    channel(z1_, i) =
        flush_subnormal(scalar_type(z1 + T * (z2 + channel(k1_, i) * sig_half(manifold))));
    scalar_type z2_next = z2 + T * (channel(k2_, i) * sign(manifold));
    apply_clamp(clamp_, z2_next);
    channel(z2_, i) = z2_next;
    scalar_type q_next = q + T * sig_two_thirds(d);
    apply_clamp(clamp_, q_next);
    channel(q_, i) = q_next;
    monitor_.record(std::fabs(manifold), i);
  }

  /// z1 = z2 = q = 0, and the cached J = 0.
  void reset() noexcept {
    monitor_.reset();
    z1_ = zero_signal<V>();
    z2_ = zero_signal<V>();
    q_ = zero_signal<V>();
    manifold_ = zero_signal<V>();
  }

  /// z1, the smooth output (f̂_smooth in the cascade).
  [[nodiscard]] const V& z1() const noexcept { return z1_; }
  /// z2, the super-twisting integral state on J.
  [[nodiscard]] const V& z2() const noexcept { return z2_; }
  /// J of the last advance.
  [[nodiscard]] const V& manifold() const noexcept { return manifold_; }
  /// q = ∫sig(z3 − z1)^⅔dτ.
  [[nodiscard]] const V& integral() const noexcept { return q_; }
  /// c, the gain of ∫sig(z3 − z1)^⅔dτ in J.
  [[nodiscard]] Gain<V> manifold_gain() const noexcept { return c_; }
  /// k1, the gain of sig(J)^½ in dz1/dt.
  [[nodiscard]] Gain<V> k1() const noexcept { return k1_; }
  /// k2, the gain of sign(J) in dz2/dt.
  [[nodiscard]] Gain<V> k2() const noexcept { return k2_; }

  /// The gains now.
  [[nodiscard]] Gains gains() const noexcept { return {c_, k1_, k2_}; }
  /// Replaces the gains when `g.check()` passes and returns its status; otherwise changes
  /// nothing. z1, z2 and q are kept.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) {
      c_ = g.manifold_gain;
      k1_ = g.k1;
      k2_ = g.k2;
    }
    return status;
  }
  /// A snapshot of the state.
  [[nodiscard]] State state() const noexcept {
    return {z1_, z2_, q_, manifold_, monitor_.state()};
  }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept {
    z1_ = s.z1;
    z2_ = s.z2;
    q_ = s.integral;
    manifold_ = s.manifold;
    monitor_.set_state(s.monitor);
  }

  /// Convergence monitor (core/convergence.hpp): the measure is the manifold |J_k| at each
  /// advance; converged when it stayed within `rule.tolerance` for `rule.hold_samples`
  /// samples (hosm::design::filter_cascade gives the tolerance). Read it in
  /// `telemetry().convergence`.
  void set_convergence_rule(const ConvergenceRule<scalar_type>& rule) noexcept {
    monitor_.set_rule(rule);
  }

  /// What the filter holds now, as plain values.
  struct Telemetry {
    V z1;        ///< the output
    V z2;        ///< the super-twisting integral state on J
    V integral;  ///< q = ∫sig(z3 − z1)^⅔dτ
    V manifold;  ///< J, the manifold
    /// The convergence monitor: max |J_k| over the channels and the samples within the band,
    /// and converged().
    ConvergenceTelemetry<scalar_type> convergence;
  };
  /// The telemetry now.
  [[nodiscard]] Telemetry telemetry() const noexcept {
    return {z1_, z2_, q_, manifold_, monitor_.telemetry()};
  }

 private:
  Gain<V> c_;
  Gain<V> k1_;
  Gain<V> k2_;
  Clamp clamp_;
  V z1_ = zero_signal<V>();
  V z2_ = zero_signal<V>();
  V q_ = zero_signal<V>();
  V manifold_ = zero_signal<V>();
  ConvergenceMonitor<V> monitor_{};
};

/// Deduces the scalar type from the gains.
template <std::floating_point S>
NonlinearManifoldFilter(S, S, S) -> NonlinearManifoldFilter<S>;

}  // namespace hosm
