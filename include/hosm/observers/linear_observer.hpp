#pragma once
/// @file
/// Linear disturbance estimators that swap with the super-twisting observer of eq. (12) in
/// DisturbanceCompensation (eq. 11): a first-order Q-filter disturbance observer, the linear
/// extended-state observer with Gao's bandwidth parametrisation, and the high-gain observer.
/// All three are one linear time-invariant observer (`LinearObserver`), discretized exactly
/// for inputs held over the sample (ZOH), with three parametrizations.
/// Equations: `docs/equations.md#linear-disturbance-observer`,
/// `docs/equations.md#extended-state-observer`, `docs/equations.md#high-gain-observer`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/hurwitz.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/signal.hpp"
#include "hosm/core/zero_order_hold.hpp"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>

namespace hosm {

namespace detail {

/// A linear observer with M states per channel, in continuous time:
///   dx̂/dt = a·x̂ + b·[σ; u],   f̂ = c·x̂ + d·σ.
template <int M>
struct LinearObserverModel {
  Eigen::Matrix<double, M, M> a;
  Eigen::Matrix<double, M, 2> b;
  Eigen::Matrix<double, 1, M> c;
  double d;
};

/// The chain observer of ESO and HGO for y^(n) = f + u (n = N), M = N + 1 states
/// (ŷ, …, ŷ^(n−1), f̂), injection gains l_1…l_M on y − ŷ:
///   dx̂_i/dt = x̂_{i+1} + l_i·(y − x̂_1) (+ u for i = N),  dx̂_M/dt = l_M·(y − x̂_1),  f̂ = x̂_M.
template <int N>
[[nodiscard]] LinearObserverModel<N + 1> chain_observer_model(
    const std::array<double, N + 1>& l) noexcept {
  constexpr int M = N + 1;
  LinearObserverModel<M> m{Eigen::Matrix<double, M, M>::Zero(), Eigen::Matrix<double, M, 2>::Zero(),
                           Eigen::Matrix<double, 1, M>::Zero(), 0.0};
  for (int i = 0; i < M; ++i) {
    if (i + 1 < M) m.a(i, i + 1) = 1.0;
    m.a(i, 0) -= l[static_cast<std::size_t>(i)];
    m.b(i, 0) = l[static_cast<std::size_t>(i)];
  }
  m.b(N - 1, 1) = 1.0;
  m.c(0, N) = 1.0;
  return m;
}

/// Binomial coefficient C(n, k) as a double (exact for the small n used here).
[[nodiscard]] constexpr double binomial(int n, int k) noexcept {
  double c = 1.0;
  for (int j = 1; j <= k; ++j) c = c * double(n - k + j) / double(j);
  return c;
}

/// The one gain of a bandwidth parametrization: ω > 0; `Owner::name` names the component.
template <Signal V, class Owner>
struct BandwidthGains {
  /// The bandwidth [rad/s]: one per channel, or one for all.
  Gain<V> bandwidth;
  /// ω finite and > 0.
  [[nodiscard]] ConfigStatus check() const noexcept {
    return config::positive(Owner::name, "bandwidth", bandwidth);
  }
  /// Member-by-member comparison.
  bool operator==(const BandwidthGains&) const = default;
};

/// What ESO and HGO share: the chain observer's N + 1 states (ŷ, …, ŷ^(N−1), f̂), f̂ a state
/// (no feedthrough of σ).
template <int N>
struct ChainObserverShape {
  static_assert(N >= 1, "the plant order N is at least 1");
  /// N + 1 states.
  static constexpr int states = N + 1;
  /// f̂ = x̂_(N+1), no feedthrough of σ.
  static constexpr bool feedthrough = false;
};

}  // namespace detail

/// The parametrization of `LinearDisturbanceObserver`: the first-order Q-filter DOB
/// (Ohishi 1987; Chen, Yang, Guo & Li, IEEE TIE 63(2) 2016) for dσ/dt = f + u,
///   f̂ = ω/(s + ω)·(sσ − u),
/// realized without differentiating σ through z = f̂ − ω·σ:
///   dz/dt = −ω·z − ω²·σ − ω·u,   f̂ = z + ω·σ.
/// On the signal V, channel i with its own ω.
template <Signal V>
struct QFilterDisturbanceObserver {
  /// The component's name in configuration errors.
  static constexpr const char* name = "LinearDisturbanceObserver";
  /// One state, z.
  static constexpr int states = 1;
  /// f̂ reads σ_k directly (f̂ = z + ω·σ).
  static constexpr bool feedthrough = true;
  /// The Q-filter's bandwidth ω > 0 [rad/s] (of ω/(s + ω)).
  using Gains = detail::BandwidthGains<V, QFilterDisturbanceObserver>;
  /// a = −ω, b = [−ω², −ω], c = 1, d = ω, with channel i's ω.
  [[nodiscard]] static detail::LinearObserverModel<1> model(const Gains& g, int i) noexcept {
    const auto w = static_cast<double>(channel(g.bandwidth, i));
    detail::LinearObserverModel<1> m{};
    m.a(0, 0) = -w;
    m.b(0, 0) = -w * w;
    m.b(0, 1) = -w;
    m.c(0, 0) = 1.0;
    m.d = w;
    return m;
  }
};

/// The parametrization of `ExtendedStateObserver`: the linear ESO (Han, IEEE TIE 56(3) 2009)
/// of order N for y^(N) = f + u, with Gao's bandwidth parametrisation (Gao, ACC 2003): every
/// pole at −ω_o, l_i = C(N + 1, i)·ω_o^i, the coefficients of (s + ω_o)^(N+1). N = 1 is the
/// plant of DisturbanceCompensation: l = (2ω_o, ω_o²). On the signal V, channel i with its own
/// ω_o.
template <Signal V, int N>
struct BandwidthExtendedStateObserver : detail::ChainObserverShape<N> {
  /// The component's name in configuration errors.
  static constexpr const char* name = "ExtendedStateObserver";
  /// The observer bandwidth ω_o > 0 [rad/s]: every pole of the estimation error at −ω_o.
  using Gains = detail::BandwidthGains<V, BandwidthExtendedStateObserver>;
  /// The chain observer of channel ch with l_i = C(N + 1, i)·ω_o^i.
  [[nodiscard]] static detail::LinearObserverModel<N + 1> model(const Gains& g, int ch) noexcept {
    std::array<double, N + 1> l{};
    double power = 1.0;
    for (int i = 1; i <= N + 1; ++i) {
      power *= static_cast<double>(channel(g.bandwidth, ch));
      l[static_cast<std::size_t>(i - 1)] = detail::binomial(N + 1, i) * power;
    }
    return detail::chain_observer_model<N>(l);
  }
};

/// The parametrization of `HighGainObserver`: Khalil's high-gain observer (Khalil, Nonlinear
/// Systems, 3rd ed., Sec. 14.5; Khalil & Praly, IJRNC 24(6) 2014) extended by the state f, for
/// y^(N) = f + u: l_i = α_i/ε^i, s^(N+1) + α_1·s^N + … + α_(N+1) Hurwitz, ε > 0 small.
/// It is the ESO's chain observer with other gains: α_i = C(N + 1, i), ε = 1/ω_o gives
/// `ExtendedStateObserver` with bandwidth ω_o. On the signal V, channel i with its own α, ε.
template <Signal V, int N>
struct HighGainParametrization : detail::ChainObserverShape<N> {
  /// The component's name in configuration errors.
  static constexpr const char* name = "HighGainObserver";
  /// (α_1, …, α_(N+1)) and ε.
  struct Gains {
    /// α_1 … α_(N+1): s^(N+1) + α_1·s^N + … + α_(N+1) must be Hurwitz; each one per channel,
    /// or one for all.
    std::array<Gain<V>, N + 1> alpha;
    /// ε > 0, the high-gain parameter (error poles scale as 1/ε): one per channel, or one for
    /// all.
    Gain<V> epsilon;
    /// Every α finite and > 0, the polynomial Hurwitz (Routh) on every channel, ε finite and
    /// > 0; the error names the parameter and, for a vector, the channel.
    [[nodiscard]] ConfigStatus check() const noexcept {
      for (std::size_t i = 0; i < alpha.size(); ++i) {
        const ConfigStatus s = config::positive(name, "alpha", alpha[i]);
        if (!s.ok()) return s;
      }
      const ConfigStatus hurwitz = config::each_channel<V>([this](int ch) {
        std::array<double, N + 1> a{};
        for (std::size_t i = 0; i < a.size(); ++i) a[i] = static_cast<double>(channel(alpha[i], ch));
        return config::require(is_hurwitz(a), name, "alpha", a[N],
                               "the coefficients of a Hurwitz polynomial s^(N+1) + alpha_1 s^N + "
                               "... (value: the last alpha)");
      });
      return config::first_error(hurwitz, config::positive(name, "epsilon", epsilon));
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The chain observer of channel ch with l_i = α_i/ε^i.
  [[nodiscard]] static detail::LinearObserverModel<N + 1> model(const Gains& g, int ch) noexcept {
    std::array<double, N + 1> l{};
    double power = 1.0;
    for (std::size_t i = 0; i < l.size(); ++i) {
      power /= static_cast<double>(channel(g.epsilon, ch));
      l[i] = static_cast<double>(channel(g.alpha[i], ch)) * power;
    }
    return detail::chain_observer_model<N>(l);
  }
};

/// A linear disturbance observer for dσ/dt = f + u (eq. 1), with the observer protocol of
/// SuperTwistingObserver (eq. 12), so that it replaces that observer in DisturbanceCompensation
/// (eq. 11). `P` gives the continuous model dx̂/dt = a·x̂ + b·[σ; u], f̂ = c·x̂ + d·σ.
///
/// Discretization: exact ZOH for σ and u held over the sample,
///   x̂_{k+1} = Φ·x̂_k + Γ·[σ_k; u_k],  f̂_k = c·x̂_k + d·σ_k,
/// [[Φ, Γ], [0, I]] = exp([[a, b], [0, 0]]·T), computed in double when the gains or T change
/// (at the first advance with a new T, then cached: with the fixed period of a sampled
/// controller every update costs the same) and rounded to the scalar type. The error dynamics
/// are stable for every T (the poles of Φ are e^{λT}, |e^{λT}| < 1), unlike explicit Euler.
///
/// Observer protocol: `estimate(σ_k)` computes and caches f̂_k from the prior state;
/// `advance(σ_k, u_applied, T)` moves to sample k+1. Non-finite σ: like SuperTwistingObserver,
/// the observer does not filter it; the fault policy of SampledController holds such a sample
/// and does not advance the law (tests/observers/test_linear_observer.cpp checks the state
/// stays finite). States are flushed of subnormals after each advance.
///
/// Channels are independent: channel i has its own gains (one per channel, or one for all),
/// hence its own model, Φ and Γ, and a channel kernel (`estimate_channel`, `advance_channel`:
/// ChannelwiseObserver), so DisturbanceCompensation runs it channel by channel.
template <Signal V, class P>
class LinearObserver {
 public:
  /// The signal type: a scalar or a fixed-size Eigen vector, one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// The parametrization.
  using parametrization = P;
  /// The gains of the parametrization.
  using Gains = typename P::Gains;
  /// States per channel.
  static constexpr int states = P::states;
  /// Channels of V.
  static constexpr int channels = channels_of<V>;

  /// The state: x̂ (one signal per state, each holding that state of every channel) and the
  /// cached f̂ of the last estimate.
  struct State {
    /// x̂_1 … x̂_M.
    std::array<V, states> x;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// Gains checked by `Gains::check()` (else std::invalid_argument naming the parameter).
  explicit LinearObserver(const Gains& g) : gains_(g) {
    enforce(check(g));
    load(g);
  }
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(const Gains& g) noexcept { return g.check(); }

  /// f̂_k = c·x̂_k (+ d·σ_k for the Q-filter DOB), channel by channel; cached for
  /// `estimate()`.
  [[nodiscard]] const V& estimate(const V& sigma) noexcept {
    for_each_channel<V>([&](int i) { (void)estimate_channel(channel(sigma, i), i); });
    return f_hat_;
  }

  /// x̂_{k+1} = Φ·x̂_k + Γ·[σ_k; u_k] with the control applied at sample k, channel by channel.
  void advance(const V& sigma, const V& u_applied, scalar_type T) noexcept {
    for_each_channel<V>([&](int i) {
      advance_channel(channel(sigma, i), channel(u_applied, i), T, i);
    });
  }

  /// Channel i of `estimate` (ChannelwiseObserver): f̂_i = c_i·x̂_i (+ d_i·σ_i), cached.
  scalar_type estimate_channel(scalar_type sigma, int i) noexcept {
    const auto& c = c_[idx(i)];
    scalar_type f{0};
    for (int j = 0; j < states; ++j) f = f + c[idx(j)] * channel(x_[idx(j)], i);
    if constexpr (P::feedthrough) f = f + d_[idx(i)] * sigma;
    (void)sigma;
    channel(f_hat_, i) = f;
    return f;
  }
  /// Channel i of `advance`: x̂_i ← Φ_i·x̂_i + Γ_i·[σ_i; u_i] (Φ, Γ of every channel computed
  /// first when T changed).
  void advance_channel(scalar_type sigma, scalar_type u_applied, scalar_type T, int i) noexcept {
    if (!(T == period_)) discretize(T);
    const auto& phi = phi_[idx(i)];
    const auto& gamma = gamma_[idx(i)];
    std::array<scalar_type, states> next;
    for (int r = 0; r < states; ++r) {
      scalar_type v = gamma[idx(r)][0] * sigma + gamma[idx(r)][1] * u_applied;
      for (int j = 0; j < states; ++j) v = v + phi[idx(r)][idx(j)] * channel(x_[idx(j)], i);
      next[idx(r)] = flush_subnormal(v);
    }
    for (int r = 0; r < states; ++r) channel(x_[idx(r)], i) = next[idx(r)];
  }

  /// x̂ = 0 and the cached f̂ = 0.
  void reset() noexcept {
    x_.fill(zero_signal<V>());
    f_hat_ = zero_signal<V>();
  }

  /// f̂ of the last `estimate`.
  [[nodiscard]] const V& estimate() const noexcept { return f_hat_; }
  /// x̂_{i+1} (i = 0 … states − 1): for ESO and HGO x̂_1 = σ̂ and the last is f̂ before the
  /// next estimate; for the DOB the one state is z = f̂ − ω·σ.
  [[nodiscard]] const V& observer_state(int i) const noexcept { return x_[idx(i)]; }

  /// Plain telemetry: f̂ of the last estimate and x̂.
  struct Telemetry {
    V estimate;                   ///< f̂
    std::array<V, states> state;  ///< x̂
  };
  /// The telemetry of the last estimate.
  [[nodiscard]] Telemetry telemetry() const noexcept { return {f_hat_, x_}; }

  /// The gains now.
  [[nodiscard]] Gains gains() const noexcept { return gains_; }
  /// Replaces the gains when `g.check()` passes and returns its status; otherwise changes
  /// nothing. x̂ is kept.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) {
      gains_ = g;
      load(g);
    }
    return status;
  }
  /// A snapshot of the state.
  [[nodiscard]] State state() const noexcept { return {x_}; }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept {
    x_ = s.x;
  }

 private:
  static constexpr std::size_t idx(int i) noexcept { return static_cast<std::size_t>(i); }

  void load(const Gains& g) noexcept {
    for (int ch = 0; ch < channels; ++ch) {
      auto& model = model_[idx(ch)];
      model = P::model(g, ch);
      for (int j = 0; j < states; ++j)
        c_[idx(ch)][idx(j)] = static_cast<scalar_type>(model.c(0, j));
      d_[idx(ch)] = static_cast<scalar_type>(model.d);
    }
    period_ = scalar_type(0);  // Φ, Γ recomputed at the next advance
  }
  void discretize(scalar_type T) noexcept {
    for (int ch = 0; ch < channels; ++ch) {
      const auto& model = model_[idx(ch)];
      const DiscreteLinearSystem<states, 2> e =
          zero_order_hold(model.a, model.b, static_cast<double>(T));
      auto& phi = phi_[idx(ch)];
      auto& gamma = gamma_[idx(ch)];
      for (int i = 0; i < states; ++i) {
        for (int j = 0; j < states; ++j) phi[idx(i)][idx(j)] = static_cast<scalar_type>(e.a(i, j));
        gamma[idx(i)][0] = static_cast<scalar_type>(e.b(i, 0));
        gamma[idx(i)][1] = static_cast<scalar_type>(e.b(i, 1));
      }
    }
    period_ = T;
  }

  // One model, c, d, Φ and Γ per channel (from that channel's gains).
  Gains gains_;
  std::array<detail::LinearObserverModel<states>, static_cast<std::size_t>(channels)> model_{};
  std::array<std::array<scalar_type, states>, static_cast<std::size_t>(channels)> c_{};
  std::array<scalar_type, static_cast<std::size_t>(channels)> d_{};
  scalar_type period_{};
  std::array<std::array<std::array<scalar_type, states>, states>, static_cast<std::size_t>(channels)> phi_{};
  std::array<std::array<std::array<scalar_type, 2>, states>, static_cast<std::size_t>(channels)> gamma_{};
  std::array<V, states> x_ = zeros();
  V f_hat_ = zero_signal<V>();

  static std::array<V, states> zeros() noexcept {
    std::array<V, states> z;
    z.fill(zero_signal<V>());
    return z;
  }
};

/// First-order Q-filter disturbance observer (Ohishi 1987; Chen et al., IEEE TIE 2016) for
/// dσ/dt = f + u: f̂ = ω/(s + ω)·(sσ − u), as dz/dt = −ω·z − ω²·σ − ω·u, f̂ = z + ω·σ; exact ZOH
/// at the controller's period. Gain: the bandwidth ω.
/// Equations: `docs/equations.md#linear-disturbance-observer`.
template <Signal V>
using LinearDisturbanceObserver = LinearObserver<V, QFilterDisturbanceObserver<V>>;

/// Linear extended-state observer (Han 2009) of order N for y^(N) = f + u, gains from
/// (s + ω_o)^(N+1) (Gao 2003); N = 1 (the default) observes σ, f̂ in dσ/dt = f + u:
///   dσ̂/dt = f̂ + u + 2ω_o·(σ − σ̂),  df̂/dt = ω_o²·(σ − σ̂).
/// Exact ZOH at the controller's period. Gain: the bandwidth ω_o.
/// Equations: `docs/equations.md#extended-state-observer`.
template <Signal V, int N = 1>
using ExtendedStateObserver = LinearObserver<V, BandwidthExtendedStateObserver<V, N>>;

/// High-gain observer (Khalil, Sec. 14.5; Khalil & Praly 2014) of order N extended by f:
/// dx̂_i/dt = x̂_{i+1} + (α_i/ε^i)·(y − x̂_1) (+ u on x̂_N), f̂ = x̂_(N+1). The same observer as
/// ExtendedStateObserver (one body, `LinearObserver`) in the (α, ε) parametrization.
/// Equations: `docs/equations.md#high-gain-observer`.
template <Signal V, int N = 1>
using HighGainObserver = LinearObserver<V, HighGainParametrization<V, N>>;

}  // namespace hosm
