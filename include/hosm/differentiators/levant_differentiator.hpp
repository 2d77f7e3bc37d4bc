#pragma once
/// @file
/// Levant's arbitrary-order robust exact differentiator (Levant 2003), sampled either with the
/// Taylor terms of Livne & Levant (2014), the "homogeneous discrete differentiator", or by plain
/// explicit Euler. Used by the twisting-type laws to estimate dσ/dt.
///
/// Form implemented: the non-recursive form (Levant 2003; Levant 2018)
///
///     ż_i = −λ_{n−i}·L^{(i+1)/(n+1)}·⌊z_0 − f⌉^{(n−i)/(n+1)} + z_{i+1},   i = 0 … n−1,
///     ż_n = −λ_0·L·sign(z_0 − f),
///
/// with ⌊x⌉^p = |x|^p·sign(x), L ≥ sup|f^{(n+1)}| (the Lipschitz constant of f^{(n)}), and z_i the
/// estimate of f^{(i)}. After a finite transient, without noise and in continuous time, z_i =
/// f^{(i)} exactly. Sampled with period T (Livne & Levant 2014, "Proper discretization of
/// homogeneity-based differentiators", Automatica 50(8)):
///
///     z_i(t_{k+1}) = z_i + T·(−λ_{n−i}·L^{(i+1)/(n+1)}·⌊z_0 − f_k⌉^{(n−i)/(n+1)} + z_{i+1})
///                    + Σ_{j=2}^{n−i} (T^j / j!)·z_{i+j}                          (Taylor terms)
///     z_n(t_{k+1}) = z_n − T·λ_0·L·sign(z_0 − f_k),
///
/// all right-hand sides at t_k. The Taylor terms make the discrete differentiator homogeneous, so
/// its accuracy is |z_i − f^{(i)}| ≤ μ_i·L·T^{n−i+1} without noise and ≤ μ_i·L^{i/(n+1)}·
/// ε^{(n−i+1)/(n+1)} with noise |η| ≤ ε (Levant 2003; Livne & Levant 2014). Plain
/// Euler (`ExplicitEuler`) drops the Taylor sum; it is the same for n = 1 and loses the
/// T^{n−i+1} asymptotics for n ≥ 2 (tests/differentiators/test_levant_differentiator.cpp
/// measures both).
///
/// Gains: the sequence {λ_i} for the non-recursive form of Levant 2018 ("Sliding-mode-based
/// differentiation and filtering", IEEE Trans. Automatic Control, 2018), used also by Levant & Livne 2019/2020 and the
/// Robust Exact Differentiator Toolbox (Andritsch et al. 2021):
///
/// | n | λ_0 … λ_n |
/// |---|-----------|
/// | 1 | 1.1, 1.5 |
/// | 2 | 1.1, 2.12, 2 |
/// | 3 | 1.1, 3.06, 4.16, 3 |
/// | 4 | 1.1, 4.57, 9.30, 10.03, 5 |
/// | 5 | 1.1, 6.75, 20.26, 32.24, 23.72, 7 |
/// | 6 | 1.1, 9.91, 43.65, 101.96, 110.08, 47.69, 10 |
/// | 7 | 1.1, 14.13, 88.78, 295.74, 455.40, 281.37, 84.14, 12 |
///
/// (The λ_n column is the recursive-form sequence 1.1, 1.5, 2, 3, 5, 7, 10, 12 of Levant 2018;
/// Levant 2003 gave 1.1, 1.5, 2, 3, 5, 8 for the recursive form, n ≤ 5.)
/// Equations: `docs/equations.md#levant-differentiator`, `docs/equations.md#levant-gains`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/convergence.hpp"
#include "hosm/core/explicit_euler.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/signal.hpp"

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>

namespace hosm {

/// Sampling policy: Livne & Levant (2014) homogeneous discrete differentiator, explicit Euler
/// plus the Taylor terms Σ_{j≥2} T^j/j!·z_{i+j}. The default.
struct HomogeneousDiscrete {
  /// Add the Taylor terms.
  static constexpr bool taylor_terms = true;
  /// The policy's name in CSV files and tables.
  static constexpr const char* name = "homogeneous_discrete";
};

/// The standard gains λ_0 … λ_N of the non-recursive differentiator of order N (Levant 2018;
/// table in the file comment). N = 1 … 7.
template <int N>
  requires(N >= 1 && N <= 7)
[[nodiscard]] constexpr std::array<double, N + 1> levant_lambdas() noexcept {
  if constexpr (N == 1) {
    return {1.1, 1.5};
  } else if constexpr (N == 2) {
    return {1.1, 2.12, 2.0};
  } else if constexpr (N == 3) {
    return {1.1, 3.06, 4.16, 3.0};
  } else if constexpr (N == 4) {
    return {1.1, 4.57, 9.30, 10.03, 5.0};
  } else if constexpr (N == 5) {
    return {1.1, 6.75, 20.26, 32.24, 23.72, 7.0};
  } else if constexpr (N == 6) {
    return {1.1, 9.91, 43.65, 101.96, 110.08, 47.69, 10.0};
  } else {
    return {1.1, 14.13, 88.78, 295.74, 455.40, 281.37, 84.14, 12.0};
  }
}

/// A sampled estimator of the derivatives of a signal, as the twisting-type laws use it:
/// `d.derivative(1)` is the estimate of the first derivative at the current sample (from the prior
/// state), `d.advance(f_k, T)` takes the measurement f_k and moves to the next sample.
template <class D>
concept DerivativeEstimator =
    requires(D& d, const D& cd, const typename D::signal_type& v,
             scalar_of<typename D::signal_type> T) {
      typename D::signal_type;
      requires Signal<typename D::signal_type>;
      { cd.derivative(1) } -> std::convertible_to<typename D::signal_type>;
      { d.advance(v, T) } -> std::same_as<void>;
      { d.reset() } -> std::same_as<void>;
    };

/// Levant's robust exact differentiator of order N (estimates f, f′, …, f^{(N)}), channel by
/// channel, sampled by `Sampling` (HomogeneousDiscrete or ExplicitEuler); see the file
/// comment for the equations and sources.
///
/// Protocol (like a Filter): `derivative(i)` / `derivatives()` / `output()` (= z_0) read the prior
/// state, which already estimates f^{(i)}(t_k) at the current sample t_k from the measurements
/// up to f_{k−1} (the update is a one-step prediction); `advance(f_k, T)` takes f_k and moves to
/// t_{k+1}. States start at 0 (`initialize(f0)` puts z_0 = f0 instead). Allocation-free; the gains
/// k_i = λ_{N−i}·L^{(i+1)/(N+1)} are computed once at construction.
///
/// Preconditions: L (the Lipschitz constant of f^{(N)}) finite and > 0; every λ_i > 0; T > 0
/// at each advance. Channel i has its own L and λ_i (each one per channel, or one for all), so
/// its own k_i. Models Filter and DerivativeEstimator.
template <Signal V, int N, class Sampling = HomogeneousDiscrete>
  requires(N >= 1 && N <= 7)
class LevantDifferentiator {
 public:
  /// The signal type: a scalar or a fixed-size Eigen vector, one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// The sampling policy.
  using sampling_type = Sampling;
  /// N, the highest derivative estimated.
  static constexpr int order = N;
  /// λ_0 … λ_N, each one per channel, or one for all.
  using lambda_array = std::array<Gain<V>, N + 1>;
  /// z_0 … z_N.
  using state_array = std::array<V, N + 1>;

  /// The gains L and λ_0 … λ_N, for `gains()` / `set_gains()`.
  struct Gains {
    /// L, the bound on |f^{(N+1)}|, finite and > 0: one per channel, or one for all.
    Gain<V> lipschitz;
    /// λ_0 … λ_N, each finite and > 0: each one per channel, or one for all.
    lambda_array lambdas;
    /// L and every λ_i finite and > 0; the error names the first that is not.
    [[nodiscard]] ConfigStatus check() const noexcept {
      ConfigStatus s = LevantDifferentiator::check(lipschitz);
      for (int i = 0; s.ok() && i <= N; ++i)
        s = config::positive("LevantDifferentiator", "lambda", lambdas[idx(i)]);
      return s;
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The state: z_0 … z_N and the convergence monitor's counters.
  struct State {
    /// z_0 … z_N.
    state_array estimates;
    /// The convergence monitor's measure and counts.
    typename ConvergenceMonitor<V>::State monitor;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// The standard gains of `levant_lambdas<N>()`.
  explicit LevantDifferentiator(Gain<V> lipschitz)
      : LevantDifferentiator(lipschitz, standard_lambdas()) {}

  /// From the Gains aggregate (L and λ_0 … λ_N); the same preconditions.
  explicit LevantDifferentiator(const Gains& g)
      : LevantDifferentiator(g.lipschitz, g.lambdas) {}
  /// Custom gains λ_0 … λ_N (λ_0 multiplies L·sign, λ_N the highest power of |z_0 − f|).
  LevantDifferentiator(Gain<V> lipschitz, const lambda_array& lambdas)
      : lipschitz_(lipschitz), lambdas_(lambdas) {
    enforce(check(lipschitz, lambdas));
    update_correction_gains();
    reset();
  }

  /// The check of L (finite, > 0) the one-argument constructor enforces, without throwing.
  [[nodiscard]] static ConfigStatus check(Gain<V> lipschitz) noexcept {
    return config::positive("LevantDifferentiator", "lipschitz", lipschitz);
  }
  /// The check of L and of every λ_i (finite, > 0), without throwing.
  [[nodiscard]] static ConfigStatus check(Gain<V> lipschitz,
                                          const lambda_array& lambdas) noexcept {
    return Gains{lipschitz, lambdas}.check();
  }

  /// z_0, the estimate of f at the current sample (Filter protocol).
  [[nodiscard]] V output() const noexcept { return z_[0]; }
  /// z_i, the estimate of f^{(i)} at the current sample. Precondition: 0 ≤ i ≤ N.
  [[nodiscard]] const V& derivative(int i) const noexcept { return z_[idx(i)]; }
  /// z_0 … z_N.
  [[nodiscard]] const state_array& derivatives() const noexcept { return z_; }

  /// Take the measurement f_k and move every estimate to t_{k+1} = t_k + T.
  void advance(const V& f, scalar_type T) noexcept {
    const V e = V(z_[0] - f);
    // T^j / j!, j = 0 … N
    std::array<scalar_type, N + 1> taylor{};
    taylor[0] = scalar_type{1};
    for (int j = 1; j <= N; ++j)
      taylor[idx(j)] = taylor[idx(j - 1)] * T / static_cast<scalar_type>(j);

    state_array next;
    for (int i = 0; i < N; ++i) {
      const V correction = times(V(-gains_[idx(i)]), sig(e, exponents_[idx(i)]));
      V zi = V(z_[idx(i)] + T * V(correction + z_[idx(i + 1)]));
      if constexpr (Sampling::taylor_terms) {
        for (int j = 2; j <= N - i; ++j) zi = V(zi + taylor[idx(j)] * z_[idx(i + j)]);
      }
      next[idx(i)] = zi;
    }
    next[idx(N)] = V(z_[idx(N)] - times(V(T * gains_[idx(N)]), sign(e)));
    z_ = next;
    for_each_channel<V>([&](int i) { monitor_.record(std::abs(channel(e, i)), i); });
  }

  /// Every estimate back to 0.
  void reset() noexcept {
    z_.fill(zero_signal<V>());
    monitor_.reset();
  }
  /// z_0 = f0 and the derivative estimates 0: starts without the large initial error.
  void initialize(const V& f0) noexcept {
    reset();
    z_[0] = f0;
  }
  /// Puts every estimate (e.g. the exact derivatives, for tests).
  void set_derivatives(const state_array& z) noexcept { z_ = z; }

  /// L, the bound on |f^{(N+1)}| (one per channel for a vector differentiator).
  [[nodiscard]] Gain<V> lipschitz() const noexcept { return lipschitz_; }
  /// λ_i (one per channel for a vector differentiator). Precondition: 0 ≤ i ≤ N.
  [[nodiscard]] Gain<V> lambda(int i) const noexcept { return lambdas_[idx(i)]; }
  /// k_i = λ_{N−i}·L^{(i+1)/(N+1)}, the gain of the correction of ż_i, channel by channel.
  /// Precondition: 0 ≤ i ≤ N.
  [[nodiscard]] V gain(int i) const noexcept { return gains_[idx(i)]; }

  /// The gains now (L and λ_0 … λ_N).
  [[nodiscard]] Gains gains() const noexcept { return {lipschitz_, lambdas_}; }
  /// Replaces L and the λ_i (and the k_i computed from them) when `g.check()` passes and
  /// returns its status; otherwise changes nothing. The estimates z_i are kept.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) {
      lipschitz_ = g.lipschitz;
      lambdas_ = g.lambdas;
      update_correction_gains();
    }
    return status;
  }
  /// A snapshot of the state.
  [[nodiscard]] State state() const noexcept { return {z_, monitor_.state()}; }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept {
    z_ = s.estimates;
    monitor_.set_state(s.monitor);
  }

  /// Convergence monitor (core/convergence.hpp): the measure is the innovation |z0_k − f_k|
  /// at each advance (z0 is the one-step prediction of f); converged when it stayed within
  /// `rule.tolerance` for `rule.hold_samples` samples (hosm::design::differentiator gives the
  /// tolerance μ0·L·T^{N+1}). Without a rule, converged() is false. Read it in
  /// `telemetry().convergence`.
  void set_convergence_rule(const ConvergenceRule<scalar_type>& rule) noexcept {
    monitor_.set_rule(rule);
  }

  /// What the differentiator holds now, as plain values.
  struct Telemetry {
    state_array estimates;  ///< z_0 … z_N
    /// The convergence monitor's measure and verdict (see set_convergence_rule).
    ConvergenceTelemetry<scalar_type> convergence;
  };
  /// The telemetry now.
  [[nodiscard]] Telemetry telemetry() const noexcept { return {z_, monitor_.telemetry()}; }

  /// The table gains of `levant_lambdas<N>()` in scalar_type (the same on every channel).
  [[nodiscard]] static lambda_array standard_lambdas() noexcept {
    const auto table = levant_lambdas<N>();
    lambda_array out{};
    for (int i = 0; i <= N; ++i) out[idx(i)] = static_cast<scalar_type>(table[idx(i)]);
    return out;
  }

 private:
  static constexpr std::size_t idx(int i) noexcept { return static_cast<std::size_t>(i); }

  /// a·b channel by channel.
  [[nodiscard]] static V times(const V& a, const V& b) noexcept {
    if constexpr (std::floating_point<V>) {
      return a * b;
    } else {
      return V(a.cwiseProduct(b));
    }
  }

  /// k_i = λ_{N−i}·L^{(i+1)/(N+1)} (per channel) and the exponents (N−i)/(N+1), from L and
  /// the λ_i.
  void update_correction_gains() noexcept {
    for (int i = 0; i <= N; ++i) {
      const scalar_type power = static_cast<scalar_type>(i + 1) / static_cast<scalar_type>(N + 1);
      const Gain<V>& lambda = lambdas_[idx(N - i)];
      gains_[idx(i)] = generate_channels<V>([&](int c) noexcept {
        return channel(lambda, c) * std::pow(channel(lipschitz_, c), power);
      });
      exponents_[idx(i)] = static_cast<scalar_type>(N - i) / static_cast<scalar_type>(N + 1);
    }
  }

  Gain<V> lipschitz_;
  lambda_array lambdas_;
  // k_0 … k_N, channel c of k_i in channel c of gains_[i].
  std::array<V, N + 1> gains_{};
  std::array<scalar_type, N + 1> exponents_{};
  state_array z_{};
  ConvergenceMonitor<V> monitor_{};
};

}  // namespace hosm
