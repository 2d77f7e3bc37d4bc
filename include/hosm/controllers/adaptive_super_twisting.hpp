#pragma once
/// @file
/// The adaptive-gain super-twisting law of Shtessel, Taleb & Plestan (2012), with gain bounds.
/// Equations: `docs/equations.md#adaptive-super-twisting`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"

#include <cmath>
#include <concepts>

namespace hosm {

/// The parameters of AdaptiveSuperTwisting (names as in Shtessel, Taleb & Plestan 2012).
/// On the signal V: each parameter one per channel, or one for all (channel i adapts with
/// its own).
template <Signal V>
struct AdaptiveSuperTwistingParameters {
  /// ω1 > 0, with γ1 the adaptation rate ω1·√(γ1/2) [1/s]: one per channel, or one for all.
  Gain<V> omega1;
  /// γ1 > 0: one per channel, or one for all.
  Gain<V> gamma1;
  /// ε > 0 in β = 2εα + λ + 4ε²: one per channel, or one for all.
  Gain<V> epsilon;
  /// λ > 0 in β = 2εα + λ + 4ε²: one per channel, or one for all.
  Gain<V> lambda;
  /// μ > 0: the band |σ| ≤ μ in which α decreases [units of σ]: one per channel, or one for
  /// all.
  Gain<V> mu;
  /// α_m > 0: below it α grows at the rate η: one per channel, or one for all.
  Gain<V> alpha_min;
  /// η > 0 [1/s]: one per channel, or one for all.
  Gain<V> eta;
  /// upper gain bound α ≤ α_max (not in the paper; saturation of the adaptation): one per
  /// channel, or one for all.
  Gain<V> alpha_max;
  /// initial α, in [α_m, α_max]: one per channel, or one for all.
  Gain<V> alpha0;

  /// Every parameter finite and > 0, α_m ≤ α_max, α_m ≤ α0 ≤ α_max (channel by channel); the
  /// error names the first parameter that is not (and its channel, for a vector).
  [[nodiscard]] ConfigStatus check() const noexcept {
    constexpr const char* c = "AdaptiveSuperTwisting";
    return config::first_error(
        config::positive(c, "omega1", omega1), config::positive(c, "gamma1", gamma1),
        config::positive(c, "epsilon", epsilon), config::positive(c, "lambda", lambda),
        config::positive(c, "mu", mu), config::positive(c, "alpha_min", alpha_min),
        config::positive(c, "eta", eta), config::positive(c, "alpha_max", alpha_max),
        config::each_channel<V>([this](int i) {
          return config::require(channel(alpha_max, i) >= channel(alpha_min, i), c, "alpha_max",
                                 static_cast<double>(channel(alpha_max, i)), ">= alpha_min");
        }),
        config::each_channel<V>([this](int i) {
          const auto a0 = channel(alpha0, i);
          return config::require(a0 >= channel(alpha_min, i) && a0 <= channel(alpha_max, i), c,
                                 "alpha0", static_cast<double>(a0), "in [alpha_min, alpha_max]");
        }));
  }
  /// Member-by-member comparison.
  bool operator==(const AdaptiveSuperTwistingParameters&) const = default;
};

/// Adaptive-gain super-twisting (Y. Shtessel, M. Taleb, F. Plestan, "A novel adaptive-gain
/// supertwisting sliding mode controller: methodology and application", Automatica 48(5),
/// 2012):
///     u = −α·⌊σ⌉^½ + v,   dv/dt = −(β/2)·sign(σ),   β = 2εα + λ + 4ε²,
///     dα/dt = ω1·√(γ1/2)·sign(|σ| − μ)   if α > α_m,
///     dα/dt = η                           if α ≤ α_m,
/// for dσ/dt = a + b·u with a, b unknown and bounded derivatives: the gains grow until the
/// (real) second-order sliding mode is reached and shrink inside |σ| ≤ μ, so they settle near
/// the smallest values that hold |σ| ≈ μ instead of a worst-case design. Here, in addition,
/// α is kept in [α_m, α_max] (gain bounds; a saturated adaptation, an addition of this library).
/// μ must exceed the accuracy the sampled super-twisting can reach (O(T²)) or α keeps growing
/// to α_max.
///
/// Discrete form (forward Euler at T): u_k = −α_k·⌊σ_k⌉^½ + v_k,
/// v_{k+1} = v_k − T·(β_k/2)·sign σ_k, α_{k+1} = clamp(α_k + T·α̇_k, α_m, α_max), α̇_k as above.
/// Channel i adapts with its own parameters (each one per channel, or one for all).
/// Preconditions: every parameter finite and > 0, α_m ≤ α0 ≤ α_max. Models ControlLaw.
template <Signal V>
class AdaptiveSuperTwisting {
 public:
  /// The signal type: a scalar or a fixed-size Eigen vector, one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// The parameters.
  using parameters_type = AdaptiveSuperTwistingParameters<V>;
  /// The gains, for `gains()` / `set_gains()`: the parameters (α0 is used by `reset()` only).
  using Gains = parameters_type;
  /// The state: the adapted gain α and the integral term v, per channel.
  struct State {
    /// α per channel.
    V alpha;
    /// v, the integral term.
    V integral;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// Preconditions: every parameter finite and > 0, α_m ≤ α0 ≤ α_max (else std::invalid_argument).
  explicit AdaptiveSuperTwisting(const parameters_type& p) : p_(p) {
    enforce(check(p));
    reset();
  }
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(const parameters_type& p) noexcept {
    return p.check();
  }

  /// u_k = −α_k·sig(σ_k)^½ + v_k.
  [[nodiscard]] V output(const Sample<V>& s) const noexcept {
    V u = zero_signal<V>();
    for (int i = 0; i < channels_of<V>; ++i)
      channel(u, i) = -channel(alpha_, i) * sig_half(channel(s.sigma, i)) + channel(v_, i);
    return u;
  }

  /// v_{k+1} = v_k − T·(β_k/2)·sign σ_k; α_{k+1} = clamp(α_k + T·α̇_k, α_m, α_max).
  void advance(const Sample<V>& s, const V&) noexcept {
    const scalar_type T = s.period;
    for (int i = 0; i < channels_of<V>; ++i) {
      const scalar_type rate =
          channel(p_.omega1, i) * std::sqrt(channel(p_.gamma1, i) / scalar_type{2});
      const scalar_type alpha_min = channel(p_.alpha_min, i);
      const scalar_type sigma = channel(s.sigma, i);
      scalar_type& alpha = channel(alpha_, i);
      channel(v_, i) -= T * (beta_of(alpha, i) / scalar_type{2}) * sign(sigma);
      const scalar_type alpha_dot =
          alpha > alpha_min ? rate * sign(std::fabs(sigma) - channel(p_.mu, i)) : channel(p_.eta, i);
      alpha = std::fmax(alpha_min, std::fmin(channel(p_.alpha_max, i), alpha + T * alpha_dot));
    }
  }

  /// α = α0 on every channel, v = 0.
  void reset() noexcept {
    alpha_ = generate_channels<V>([this](int i) noexcept { return channel(p_.alpha0, i); });
    v_ = zero_signal<V>();
  }

  /// α per channel, the adapted proportional gain.
  [[nodiscard]] const V& alpha() const noexcept { return alpha_; }
  /// β = 2εα + λ + 4ε² per channel.
  [[nodiscard]] V beta() const noexcept {
    return generate_channels<V>(
        [this](int i) noexcept { return beta_of(channel(alpha_, i), i); });
  }
  /// v, the integral term.
  [[nodiscard]] const V& integral() const noexcept { return v_; }
  /// The parameters.
  [[nodiscard]] const parameters_type& parameters() const noexcept { return p_; }

  /// The gains now (the parameters).
  [[nodiscard]] Gains gains() const noexcept { return p_; }
  /// Replaces the parameters when `g.check()` passes and returns its status; otherwise
  /// changes nothing. α and v are kept (α is brought into the new [α_m, α_max] by the next
  /// advance; α0 takes effect at the next `reset()`).
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) p_ = g;
    return status;
  }
  /// A snapshot of the state.
  [[nodiscard]] State state() const noexcept { return {alpha_, v_}; }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept {
    alpha_ = s.alpha;
    v_ = s.integral;
  }

 private:
  [[nodiscard]] scalar_type beta_of(scalar_type alpha, int i) const noexcept {
    const scalar_type epsilon = channel(p_.epsilon, i);
    return scalar_type{2} * epsilon * alpha + channel(p_.lambda, i) +
           scalar_type{4} * epsilon * epsilon;
  }

  parameters_type p_;
  V alpha_ = zero_signal<V>();
  V v_ = zero_signal<V>();
};

}  // namespace hosm
