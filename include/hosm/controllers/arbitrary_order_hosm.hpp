#pragma once
/// @file
/// The common machinery of Levant's arbitrary-order sliding-mode laws (`NestedHOSM`,
/// `QuasiContinuousHOSM`): u = −α·Φ(σ, σ̇, …, σ^{(r−1)}) for a sliding variable of relative
/// degree r, with σ measured and σ̇ … σ^{(r−1)} either from a robust exact differentiator of
/// order r − 1 (output feedback, the default) or from the full state (`control`).
/// Equations: `docs/equations.md#arbitrary-order-hosm`.

#include "hosm/core/config_error.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/no_state.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"
#include "hosm/core/tuning.hpp"
#include "hosm/differentiators/levant_differentiator.hpp"

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <utility>

namespace hosm {

/// The highest relative degree r the arbitrary-order laws support (Levant's published
/// forms and gains go up to r = 4 or 5).
inline constexpr int max_hosm_order = 5;

/// The derivative estimator of a relative-degree-one law, which needs no derivative:
/// `derivative(i)` is 0, `advance` does nothing. Models DerivativeEstimator and Restorable.
template <Signal V>
struct NoDerivatives {
  /// The signal type.
  using signal_type = V;
  /// Nothing to store.
  using State = NoState;
  /// 0 (no derivative is estimated).
  [[nodiscard]] V derivative(int) const noexcept { return zero_signal<V>(); }
  /// Nothing to do.
  void advance(const V&, scalar_of<V>) noexcept {}
  /// Nothing to do.
  void reset() noexcept {}
  /// The empty state.
  [[nodiscard]] State state() const noexcept { return {}; }
  /// Nothing to put back.
  void set_state(const State&) noexcept {}
};

namespace detail {
template <Signal V, int R>
struct hosm_differentiator {
  using type = LevantDifferentiator<V, R - 1>;
};
template <Signal V>
struct hosm_differentiator<V, 1> {
  using type = NoDerivatives<V>;
};

/// x^n for a compile-time n ≥ 0, by repeated squaring (same cost for every x).
template <int N, std::floating_point S>
[[nodiscard]] constexpr S int_pow(S x) noexcept {
  if constexpr (N == 0) {
    return S{1};
  } else if constexpr (N % 2 == 0) {
    const S h = int_pow<N / 2>(x);
    return h * h;
  } else {
    return x * int_pow<N - 1>(x);
  }
}

/// lcm(1, …, r): the power q of the nested law's N_{i,r} in Levant (2003)'s examples.
[[nodiscard]] constexpr int lcm_up_to(int r) noexcept {
  int l = 1;
  for (int k = 2; k <= r; ++k) {
    int a = l;
    int b = k;
    while (b != 0) {
      const int t = a % b;
      a = b;
      b = t;
    }
    l = l / a * k;
  }
  return l;
}

/// The names of β_1 … β_4 in configuration errors.
inline constexpr const char* hosm_beta_names[max_hosm_order - 1] = {"beta1", "beta2", "beta3",
                                                                    "beta4"};
}  // namespace detail

/// The default source of σ̇ … σ^{(r−1)}: Levant's differentiator of order r − 1
/// (`NoDerivatives` for r = 1).
template <Signal V, int R>
using hosm_differentiator_t = typename detail::hosm_differentiator<V, R>::type;

/// u = −α·Φ(σ, σ̇, …, σ^{(r−1)}), the shared body of `NestedHOSM` and `QuasiContinuousHOSM`
/// (`Form` is Φ: `NestedForm` or `QuasiContinuousForm`). Channel by channel.
///
/// Sampled at T with a hold: at sample k the law uses the measured σ_k and the differentiator's
/// prior estimates of σ^{(i)}(t_k), i = 1 … r − 1 (as `Twisting` does), then `advance` feeds σ_k
/// to the differentiator. `control(derivatives)` is the full-state law: the same u from
/// measured σ, σ̇, …, σ^{(r−1)}. No internal dt: the only period is the sample's T.
/// Allocation-free, noexcept, no branch on the data (every 0/0 is resolved by a select).
/// Preconditions: α > 0, every β_i > 0 (Gains::check). Models ControlLaw, Tunable, Restorable.
template <class Form, Signal V, int R, DerivativeEstimator Diff = hosm_differentiator_t<V, R>>
  requires(R >= 1 && R <= max_hosm_order && std::same_as<typename Diff::signal_type, V>)
class ArbitraryOrderHOSM {
 public:
  /// The signal type: a scalar or a fixed-size Eigen vector, one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// The source of σ̇ … σ^{(r−1)} (a DerivativeEstimator).
  using differentiator_type = Diff;
  /// Φ: `NestedForm` or `QuasiContinuousForm`.
  using form_type = Form;
  /// r, the relative degree of σ (the sliding order).
  static constexpr int order = R;
  /// σ, σ̇, …, σ^{(r−1)}.
  using derivative_array = std::array<V, R>;
  /// β_1 … β_{r−1}.
  using beta_array = std::array<scalar_type, R - 1>;

  /// The gains α and β_1 … β_{r−1}, for `gains()` / `set_gains()` (the differentiator keeps
  /// its own). One α and one set of β for every channel (not per-channel gains, core/gain.hpp).
  struct Gains {
    /// α > 0, the magnitude of u (α > C/K_m for |h| ≤ C, g ≥ K_m, with β fixed).
    scalar_type alpha;
    /// β_1 … β_{r−1}, each > 0.
    beta_array beta;
    /// α and every β_i finite and > 0; the error names the first that is not ("alpha",
    /// "beta1" … "beta4").
    [[nodiscard]] ConfigStatus check() const noexcept {
      ConfigStatus s = config::positive(Form::name, "alpha", alpha);
      for (std::size_t i = 0; s.ok() && i + 1 < std::size_t{R}; ++i)
        s = config::positive(Form::name, detail::hosm_beta_names[i], beta[i]);
      return s;
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The state: the differentiator's (`Diff::State`; state() and set_state() need one).
  struct State {
    /// The differentiator's estimates.
    typename Diff::State differentiator;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// Gains (else std::invalid_argument naming the parameter) and the differentiator of σ.
  ArbitraryOrderHOSM(const Gains& gains, Diff differentiator)
      : g_(gains), diff_(std::move(differentiator)) {
    enforce(g_.check());
  }
  /// Gains; the differentiator default-constructed (r = 1: `NoDerivatives`).
  explicit ArbitraryOrderHOSM(const Gains& gains)
    requires std::default_initializable<Diff>
      : ArbitraryOrderHOSM(gains, Diff{}) {}
  /// The gain check the constructor enforces, without throwing.
  [[nodiscard]] static ConfigStatus check(const Gains& g) noexcept { return g.check(); }
  /// The constructor's argument list check, for `try_make<…>(gains, diff)`.
  [[nodiscard]] static ConfigStatus check(const Gains& g, const Diff&) noexcept {
    return g.check();
  }

  /// The full-state law: u = −α·Φ(σ, σ̇, …, σ^{(r−1)}) from measured derivatives.
  [[nodiscard]] V control(const derivative_array& d) const noexcept {
    return generate_channels<V>([&](int c) {
      std::array<scalar_type, R> x{};
      for (std::size_t j = 0; j < std::size_t{R}; ++j) x[j] = channel(d[j], c);
      return -g_.alpha * Form::template shape<R>(x, g_.beta);
    });
  }
  /// u_k = control(σ_k, ŝ_1, …, ŝ_{r−1}), ŝ_i the differentiator's prior estimates at t_k.
  [[nodiscard]] V output(const Sample<V>& s) const noexcept { return control(derivatives(s)); }
  /// Feeds σ_k to the differentiator (moves it to sample k+1).
  void advance(const Sample<V>& s, const V&) noexcept { diff_.advance(s.sigma, s.period); }
  /// Resets the differentiator.
  void reset() noexcept { diff_.reset(); }

  /// (σ_k, ŝ_1, …, ŝ_{r−1}): what `output(s)` feeds the law.
  [[nodiscard]] derivative_array derivatives(const Sample<V>& s) const noexcept {
    derivative_array d{};
    d[0] = s.sigma;
    for (int i = 1; i < R; ++i) d[static_cast<std::size_t>(i)] = V(diff_.derivative(i));
    return d;
  }
  /// The differentiator.
  [[nodiscard]] const Diff& differentiator() const noexcept { return diff_; }
  /// α.
  [[nodiscard]] scalar_type alpha() const noexcept { return g_.alpha; }
  /// β_1 … β_{r−1}.
  [[nodiscard]] const beta_array& beta() const noexcept { return g_.beta; }

  /// The gains now.
  [[nodiscard]] Gains gains() const noexcept { return g_; }
  /// Replaces α and β when `g.check()` passes and returns its status; otherwise changes
  /// nothing. The differentiator's state is kept.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) g_ = g;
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
  Gains g_;
  Diff diff_;
};

/// β_1 … β_{r−1} of Levant's controllers for r = 1 … 4 (β_1 the innermost), the same numbers
/// for the nested (Levant 2003) and the quasi-continuous (Levant 2005) form: r = 2: 1;
/// r = 3: 1, 2; r = 4: 0.5, 1, 3. Source: Shtessel, Edwards, Fridman & Levant, *Sliding Mode
/// Control and Observation*, 2014, §6.6.1 (the nested controllers "for r ≤ 4", pp. 225–226)
/// and §6.6.2 (the quasi-continuous ones, pp. 227–228: "the sets of parameters β_i are the same
/// for both ... with r ≤ 4"), which reproduce Levant's lists; read in a text extraction of the
/// book (`docs/equations.md#nested-hosm` says which). The book lists no controller of order 5
/// and no other source reachable here prints one, so r = 5 has no default: its gains are given
/// explicitly (`docs/equations.md#nested-hosm`, `docs/equations.md#quasi-continuous-hosm`).
template <int R>
  requires(R >= 1 && R <= 4)
[[nodiscard]] constexpr std::array<double, R - 1> levant_hosm_betas() noexcept {
  if constexpr (R == 1) {
    return {};
  } else if constexpr (R == 2) {
    return {1.0};
  } else if constexpr (R == 3) {
    return {1.0, 2.0};
  } else {
    return {0.5, 1.0, 3.0};
  }
}

/// The gains {α, `levant_hosm_betas<r>()`} of a `NestedHOSM` or `QuasiContinuousHOSM` of order
/// r ≤ 4 (r = 5 has no default).
template <class Law>
  requires(Law::order <= 4)
[[nodiscard]] typename Law::Gains levant_gains(typename Law::scalar_type alpha) noexcept {
  typename Law::Gains g{alpha, {}};
  constexpr auto betas = levant_hosm_betas<Law::order>();
  for (std::size_t i = 0; i < betas.size(); ++i)
    g.beta[i] = static_cast<typename Law::scalar_type>(betas[i]);
  return g;
}

}  // namespace hosm
