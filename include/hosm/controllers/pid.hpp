#pragma once
/// @file
/// The PID baseline: parallel form with a first-order derivative filter and anti-windup, in the
/// sampled form of Åström & Murray, *Feedback Systems* (2008), Sections 10.4 "Integrator
/// windup" and 10.5 "Implementation".
/// Equations: `docs/equations.md#pid`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/integral_clamp.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"

#include <concepts>

namespace hosm {

/// Anti-windup by back-calculation (Åström & Murray 2008, Section 10.4): the integral is corrected
/// by (T/T_t)·(u_applied − v) each sample, v the PID's own output and u_applied the control
/// that really reached the plant (after the saturation the caller put between `output` and
/// `advance`), so the integral stops growing while the actuator saturates. T_t is the
/// tracking time constant. Precondition: tracking_time finite and > 0.
template <std::floating_point S>
struct BackCalculation {
  /// T_t [s], the tracking time constant, finite and > 0.
  S tracking_time;
  /// The check of `tracking_time`, without throwing; PID enforces it at construction.
  [[nodiscard]] ConfigStatus check() const noexcept {
    return config::positive("BackCalculation", "tracking_time", tracking_time);
  }
};

/// Deduces the scalar type from the tracking time.
template <std::floating_point S>
BackCalculation(S) -> BackCalculation<S>;

namespace detail {
template <class W>
inline constexpr bool is_back_calculation = false;
template <class S>
inline constexpr bool is_back_calculation<BackCalculation<S>> = true;
}  // namespace detail

/// The parallel PID on the measured sliding variable σ (the error e = −σ: hosm's laws drive σ
/// to 0 with u = −k·σ), sampled at the controller's period T with the equations of Åström &
/// Murray 2008, Section 10.5 (setpoint weight b = 1, reference 0):
///
///     v_k     = −k_p·σ_k + I_k + D_k
///     D_k     = T_f/(T_f + T)·D_{k−1} − k_d/(T_f + T)·(σ_k − σ_{k−1}),   T_f = k_d/(N·k_p)
///     I_{k+1} = I_k − k_i·T·σ_k  [+ T/T_t·(u_applied,k − v_k)   with BackCalculation]
///
/// the derivative of the continuous k_d·s/(1 + s·T_f) by the backward difference, stable for
/// every T. The derivative acts on the measurement σ: when σ = y − r is formed upstream (e.g.
/// a `SurfacePlant`), that is the derivative of the error, with its kick at a step of r; with
/// the reference 0 it is the derivative on measurement. At the first sample after construction
/// or reset, σ_{−1} = σ_0 (no derivative kick at start); D and I start at 0.
///
/// Anti-windup, the template parameter `AntiWindup`: `NoIntegralClamp` (none),
/// `IntegralClamp<S>{limit}` (clamping: |I| ≤ limit after each update), or
/// `BackCalculation<S>{T_t}` (back-calculation from the applied control). Back-calculation
/// needs u_applied to be this PID's own output after the saturation, i.e. the PID as the
/// whole law; inside a `LawSum` use clamping.
///
/// Preconditions: k_p > 0, k_i ≥ 0, k_d ≥ 0, N > 0, all finite. Channels are independent;
/// channel i has its own gains (each one per channel, or one for all). Allocation-free, the same cost for every σ. Models
/// ChannelwiseLaw.
template <Signal V, class AntiWindup = NoIntegralClamp>
class PID {
 public:
  /// The signal type: a scalar or a fixed-size Eigen vector, one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// The anti-windup policy.
  using anti_windup_type = AntiWindup;

  /// The gains (k_p, k_i, k_d, N), for `gains()` / `set_gains()`; the anti-windup policy is
  /// fixed at construction, like the integral clamps of the other laws.
  struct Gains {
    /// k_p > 0, the proportional gain: one per channel, or one for all.
    Gain<V> kp;
    /// k_i ≥ 0, the integral gain [1/s]: one per channel, or one for all.
    Gain<V> ki;
    /// k_d ≥ 0, the derivative gain [s]: one per channel, or one for all.
    Gain<V> kd;
    /// N > 0, the derivative filter's bandwidth factor (T_f = k_d/(N·k_p)): one per channel,
    /// or one for all.
    Gain<V> derivative_filter_n;
    /// k_p finite and > 0, k_i and k_d finite and ≥ 0, N finite and > 0; the first that is not.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::first_error(config::positive("PID", "kp", kp),
                                 config::non_negative("PID", "ki", ki),
                                 config::non_negative("PID", "kd", kd),
                                 config::positive("PID", "derivative_filter_n",
                                                  derivative_filter_n));
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The state: I, D_{k−1}, σ_{k−1} and the first-sample mask.
  struct State {
    /// I, the integral term (in units of u).
    V integral;
    /// D_{k−1}, the filtered derivative term.
    V derivative;
    /// σ_{k−1}.
    V sigma_prev;
    /// 0 before the first advanced sample, 1 after (per channel).
    V primed;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// From the Gains aggregate; the same preconditions.
  explicit PID(const Gains& g, AntiWindup anti_windup = AntiWindup{})
      : PID(g.kp, g.ki, g.kd, g.derivative_filter_n, anti_windup) {}
  /// Preconditions as in `check` (else std::invalid_argument naming the parameter).
  PID(Gain<V> kp, Gain<V> ki, Gain<V> kd, Gain<V> derivative_filter_n,
      AntiWindup anti_windup = AntiWindup{})
      : kp_(kp), ki_(ki), kd_(kd), n_(derivative_filter_n), anti_windup_(anti_windup) {
    enforce(check(kp, ki, kd, derivative_filter_n, anti_windup));
    tf_ = filter_time(kp_, kd_, n_);
  }

  /// The check the constructor enforces, without throwing (for try_make): the gains' check,
  /// then the anti-windup policy's own.
  [[nodiscard]] static ConfigStatus check(Gain<V> kp, Gain<V> ki, Gain<V> kd,
                                          Gain<V> derivative_filter_n,
                                          const AntiWindup& anti_windup = AntiWindup{}) noexcept {
    return config::first_error(Gains{kp, ki, kd, derivative_filter_n}.check(),
                               anti_windup.check());
  }

  /// v_k = −k_p·σ_k + I_k + D_k.
  [[nodiscard]] V output(const Sample<V>& s) const noexcept { return output_by_channel(*this, s); }
  /// D_k, σ_{k−1} ← σ_k and I_{k+1} (with the anti-windup correction or clamp).
  void advance(const Sample<V>& s, const V& u_applied) noexcept {
    advance_by_channel(*this, s, u_applied);
  }

  /// Channel i of `output` (ChannelwiseLaw).
  [[nodiscard]] scalar_type output_channel(const Sample<scalar_type>& s, int i) const noexcept {
    return -channel(kp_, i) * s.sigma + channel(integral_, i) + derivative(s, i);
  }
  /// Channel i of `advance`.
  void advance_channel(const Sample<scalar_type>& s, scalar_type u_applied, int i) noexcept {
    const scalar_type d = derivative(s, i);
    scalar_type integral = channel(integral_, i);
    if constexpr (detail::is_back_calculation<AntiWindup>) {
      const scalar_type v = -channel(kp_, i) * s.sigma + integral + d;
      integral = integral + (-channel(ki_, i) * s.period) * s.sigma +
                 (s.period / anti_windup_.tracking_time) * (u_applied - v);
      apply_clamp(NoIntegralClamp{}, integral);  // the subnormal flush only
    } else {
      static_cast<void>(u_applied);
      integral = integral + (-channel(ki_, i) * s.period) * s.sigma;
      apply_clamp(anti_windup_, integral);
    }
    channel(integral_, i) = integral;
    channel(derivative_, i) = flush_subnormal(d);
    channel(sigma_prev_, i) = s.sigma;
    channel(primed_, i) = scalar_type{1};
  }
  /// I = D = 0, and the next sample is a first sample (σ_{−1} = σ_0).
  void reset() noexcept {
    integral_ = zero_signal<V>();
    derivative_ = zero_signal<V>();
    sigma_prev_ = zero_signal<V>();
    primed_ = zero_signal<V>();
  }

  /// I, the integral term (in units of u).
  [[nodiscard]] const V& integral() const noexcept { return integral_; }
  /// D_{k−1}, the filtered derivative term of the last advanced sample (in units of u).
  [[nodiscard]] const V& derivative_term() const noexcept { return derivative_; }
  /// k_p (one per channel for a vector law).
  [[nodiscard]] Gain<V> kp() const noexcept { return kp_; }
  /// k_i (one per channel for a vector law).
  [[nodiscard]] Gain<V> ki() const noexcept { return ki_; }
  /// k_d (one per channel for a vector law).
  [[nodiscard]] Gain<V> kd() const noexcept { return kd_; }
  /// N, the derivative filter's bandwidth factor (one per channel for a vector law).
  [[nodiscard]] Gain<V> derivative_filter_n() const noexcept { return n_; }
  /// T_f = k_d/(N·k_p), the derivative filter's time constant [s] (per channel for a vector
  /// law).
  [[nodiscard]] Gain<V> filter_time_constant() const noexcept { return tf_; }
  /// The anti-windup policy.
  [[nodiscard]] const AntiWindup& anti_windup() const noexcept { return anti_windup_; }

  /// The gains now.
  [[nodiscard]] Gains gains() const noexcept { return {kp_, ki_, kd_, n_}; }
  /// Replaces the gains (and T_f) when `g.check()` passes and returns its status; otherwise
  /// changes nothing. I is in units of u, so it is kept as it is and a change of k_i is
  /// bumpless; D_{k−1} and σ_{k−1} are kept too.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) {
      kp_ = g.kp;
      ki_ = g.ki;
      kd_ = g.kd;
      n_ = g.derivative_filter_n;
      tf_ = filter_time(kp_, kd_, n_);
    }
    return status;
  }
  /// A snapshot of the state.
  [[nodiscard]] State state() const noexcept {
    return {integral_, derivative_, sigma_prev_, primed_};
  }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept {
    integral_ = s.integral;
    derivative_ = s.derivative;
    sigma_prev_ = s.sigma_prev;
    primed_ = s.primed;
  }

 private:
  /// D_k of channel i from D_{k−1} and σ_k − σ_{k−1} (σ_{k−1} = σ_k at a first sample: the
  /// mask primed_ is 0 there and 1 after, a select by arithmetic, the same cost either way).
  [[nodiscard]] scalar_type derivative(const Sample<scalar_type>& s, int i) const noexcept {
    const scalar_type tf = channel(tf_, i);
    const scalar_type denominator = tf + s.period;
    const scalar_type primed = channel(primed_, i);
    const scalar_type difference = primed * (s.sigma - channel(sigma_prev_, i));
    return (tf / denominator) * channel(derivative_, i) -
           (channel(kd_, i) / denominator) * difference;
  }
  /// T_f = k_d/(N·k_p), channel by channel.
  [[nodiscard]] static Gain<V> filter_time(const Gain<V>& kp, const Gain<V>& kd,
                                           const Gain<V>& n) noexcept {
    if constexpr (std::floating_point<V>) {
      return kd / (n * kp);
    } else {
      return generate_channels<V>([&](int i) noexcept { return kd[i] / (n[i] * kp[i]); });
    }
  }

  Gain<V> kp_;
  Gain<V> ki_;
  Gain<V> kd_;
  Gain<V> n_;
  AntiWindup anti_windup_;
  Gain<V> tf_{};
  V integral_ = zero_signal<V>();
  V derivative_ = zero_signal<V>();
  V sigma_prev_ = zero_signal<V>();
  V primed_ = zero_signal<V>();
};

/// Deduces the scalar type from the gains.
template <std::floating_point S>
PID(S, S, S, S) -> PID<S>;
/// Deduces the scalar type and the anti-windup policy.
template <std::floating_point S, class W>
PID(S, S, S, S, W) -> PID<S, W>;

}  // namespace hosm
