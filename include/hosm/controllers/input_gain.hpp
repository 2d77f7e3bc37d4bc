#pragma once
/// @file
/// Input gain: a law written for dσ/dt = f + v (the paper's plant, eq. 1 with b = 1) driving a
/// plant dσ/dt = a + b·u + f whose nominal input gain b (and, optionally, drift a) is known.
/// Equations: `docs/equations.md#input-gain`.

#include "hosm/controllers/sampled_controller.hpp"
#include "hosm/core/concepts.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/core/hot_path.hpp"
#include "hosm/core/parts.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"
#include "hosm/core/tuning.hpp"

#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <limits>
#include <tuple>
#include <type_traits>
#include <utility>

namespace hosm {

/// No known drift: â = 0.
struct NoDrift {
  /// â_k = 0 at every sample.
  template <Signal V>
  [[nodiscard]] constexpr V operator()(const Sample<V>&) const noexcept {
    return zero_signal<V>();
  }
};

namespace detail {
template <class B, class V>
struct input_gain_kind {
  static constexpr bool scalar = std::same_as<B, scalar_of<V>>;
  static constexpr bool diagonal = std::same_as<B, V> && !std::floating_point<V>;
  static constexpr bool matrix =
      !std::floating_point<V> &&
      std::same_as<B, Eigen::Matrix<scalar_of<V>, channels_of<V>, channels_of<V>>>;
};
}  // namespace detail

/// The forms of a nominal input gain b for a signal V: a scalar (the same gain on every
/// channel), a vector V (a diagonal b, one gain per channel), or an m×m matrix (m = the
/// channels of V; channels coupled through the input).
template <class B, class V>
concept InputGainFor = Signal<V> && (detail::input_gain_kind<B, V>::scalar ||
                                     detail::input_gain_kind<B, V>::diagonal ||
                                     detail::input_gain_kind<B, V>::matrix);

/// Input gain and drift feed-forward around a law, for the plant
///
///     dσ/dt = a(t, …) + b·u + f,
///
/// b the known nominal input gain (scalar, diagonal or m×m, invertible), â(t, …) an optional
/// known part of the drift a, f the unknown perturbation. The law is written for the paper's
/// plant dσ/dt = f + v (eq. 1); its virtual control v becomes
///
///     u = b⁻¹·(v − â),
///
/// so that dσ/dt = (a − â) + f + v, and the law (its observer, eq. 12/15, in particular) is
/// advanced with the applied control mapped back into virtual units,
///
///     v_applied = b·u_applied + â,
///
/// so that the observer estimates only the unknown part f + (a − â). `drift(sample)` returns
/// â at the sample (t_k = sample.time, σ_k = sample.sigma); it must be a pure function of its
/// argument (it is evaluated in `output` and again in `advance`). Models ControlLaw, with the
/// control u in the plant's input units.
template <ControlLaw Law, class Gain, class Drift = NoDrift>
  requires InputGainFor<Gain, typename Law::signal_type>
class InputGain {
 public:
  /// The law's signal (σ, and u in input units).
  using signal_type = typename Law::signal_type;
  /// The floating-point type of signal_type's channels.
  using scalar_type = scalar_of<signal_type>;
  /// The wrapped law, written for dσ/dt = f + v.
  using law_type = Law;
  /// The form of b: scalar, vector (diagonal) or m×m matrix.
  using gain_type = Gain;
  /// The known-drift functor â(sample).
  using drift_type = Drift;

  /// The gains: the law's and the nominal input gain b.
  struct Gains {
    /// The wrapped law's gains.
    typename Law::Gains law;
    /// b, finite and invertible.
    Gain b;
    /// The law's check, then b's (see `check`); the first failure.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::first_error(law.check(), InputGain::check_gain(b));
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The state: the law's. (The virtual control v_k that `output` caches for telemetry is
  /// recomputed at every output: not state.)
  struct State {
    /// The wrapped law's state.
    typename Law::State law;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// Precondition: b invertible (else std::invalid_argument naming b; see `check`).
  InputGain(Law law, Gain b, Drift drift = Drift{})
      : law_(std::move(law)), b_(std::move(b)), drift_(std::move(drift)) {
    enforce(check(law_, b_));
    b_inv_ = inverse(b_);
  }

  /// b finite and invertible: a nonzero scalar, every diagonal entry nonzero, or a matrix with
  /// a nonzero determinant whose inverse is finite (the value reported is the bad entry, or
  /// the determinant).
  [[nodiscard]] static ConfigStatus check(const Law&, const Gain& b,
                                          const Drift& = Drift{}) noexcept {
    return check_gain(b);
  }

  /// The law's and b's gains now.
  [[nodiscard]] Gains gains() const noexcept
    requires Tunable<Law>
  {
    return {law_.gains(), b_};
  }
  /// Replaces the law's gains and b (and b⁻¹) when `g.check()` passes (both checked before
  /// either changes) and returns its status; otherwise changes nothing. The law's state is kept.
  ConfigStatus set_gains(const Gains& g) noexcept
    requires Tunable<Law>
  {
    const ConfigStatus status = g.check();
    if (status.ok()) {
      (void)law_.set_gains(g.law);
      b_ = g.b;
      b_inv_ = inverse(b_);
    }
    return status;
  }
  /// A snapshot of the state.
  [[nodiscard]] State state() const noexcept
    requires Restorable<Law>
  {
    return {law_.state()};
  }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept
    requires Restorable<Law>
  {
    law_.set_state(s.law);
  }

  /// b finite and invertible (the check of `check` and of `Gains::check`).
  [[nodiscard]] static ConfigStatus check_gain(const Gain& b) noexcept {
    using kind = detail::input_gain_kind<Gain, signal_type>;
    if constexpr (kind::scalar) {
      const auto v = static_cast<double>(b);
      return config::require(std::isfinite(v) && v != 0.0, "InputGain", "b", v,
                             "finite and nonzero");
    } else if constexpr (kind::diagonal) {
      for (int i = 0; i < channels_of<signal_type>; ++i) {
        const auto v = static_cast<double>(b[i]);
        if (!(std::isfinite(v) && v != 0.0))
          return {"InputGain", "b", v, "finite and nonzero on every channel (diagonal b)", i};
      }
      return config::ok;
    } else {
      if (!(b.cwiseAbs().template maxCoeff<Eigen::PropagateNaN>() <=
            std::numeric_limits<scalar_type>::max()))
        return {"InputGain", "b", static_cast<double>(b.sum()), "finite in every entry"};
      const auto lu = lu_of(b);
      const auto det = static_cast<double>(lu.determinant());
      const bool invertible = lu.isInvertible() && all_finite_matrix(Gain(lu.inverse()));
      return config::require(invertible, "InputGain", "b", det,
                             "an invertible matrix (value: its determinant)");
    }
  }

  /// u_k = b⁻¹·(v_k − â_k), v_k the law's output.
  [[nodiscard]] HOSM_HOT_PATH signal_type output(const Sample<signal_type>& s) {
    virtual_ = law_.output(s);
    return apply(b_inv_, signal_type(virtual_ - drift_(s)));
  }

  /// The law advances with v_applied = b·u_applied + â_k.
  HOSM_HOT_PATH void advance(const Sample<signal_type>& s, const signal_type& u_applied) {
    law_.advance(s, signal_type(apply(b_, u_applied) + drift_(s)));
  }

  /// Resets the wrapped law and the stored virtual control.
  void reset() {
    law_.reset();
    virtual_ = zero_signal<signal_type>();
  }

  /// The law's virtual control v_k of the last output.
  [[nodiscard]] const signal_type& virtual_control() const noexcept { return virtual_; }
  /// The applied control u in virtual units, b·u (what the law's observer is given, without â).
  [[nodiscard]] signal_type to_virtual(const signal_type& u) const noexcept {
    return apply(b_, u);
  }
  /// A virtual-unit value (an estimate f̂, say) in input units, b⁻¹·v: the input that
  /// would cancel it.
  [[nodiscard]] signal_type to_input(const signal_type& v) const noexcept {
    return apply(b_inv_, v);
  }
  /// The nominal input gain b.
  [[nodiscard]] const Gain& gain() const noexcept { return b_; }
  /// b⁻¹, computed once at construction.
  [[nodiscard]] const Gain& inverse_gain() const noexcept { return b_inv_; }
  /// The known-drift functor â.
  [[nodiscard]] const Drift& drift() const noexcept { return drift_; }
  /// The wrapped law (for its telemetry).
  [[nodiscard]] const Law& law() const noexcept { return law_; }

  /// Telemetry: the last virtual control.
  struct Telemetry {
    /// The law's virtual control v_k of the last output.
    signal_type virtual_control;
  };
  /// The snapshot at the last output.
  [[nodiscard]] Telemetry telemetry() const noexcept { return {virtual_}; }

  /// The wrapped law, for `get<T>()` (Composite).
  [[nodiscard]] auto parts() const noexcept { return std::tie(law_); }
  /// The one component of type T inside (the law, or a part of it), see find_part.
  template <class T>
  [[nodiscard]] const T& get() const noexcept {
    return find_part<T>(*this);
  }

 private:
  template <class M>
  static bool all_finite_matrix(const M& m) noexcept {
    return m.cwiseAbs().template maxCoeff<Eigen::PropagateNaN>() <=
           std::numeric_limits<scalar_type>::max();
  }

  static Gain inverse(const Gain& b) {
    using kind = detail::input_gain_kind<Gain, signal_type>;
    if constexpr (kind::scalar) {
      return scalar_type{1} / b;
    } else if constexpr (kind::diagonal) {
      return Gain(b.cwiseInverse());
    } else {
      return Gain(lu_of(b).inverse());
    }
  }

  /// b's full-pivot LU, with Eigen's default rank threshold (min(rows, cols)·ε) set explicitly:
  /// left unset, GCC 12 at -O3 (aarch64) reports Eigen's m_prescribedThreshold as
  /// maybe-uninitialized, an error under -Werror.
  static Eigen::FullPivLU<Gain> lu_of(const Gain& b) {
    Eigen::FullPivLU<Gain> lu(b.rows(), b.cols());
    lu.setThreshold(static_cast<scalar_type>(std::min(b.rows(), b.cols())) *
                    std::numeric_limits<scalar_type>::epsilon());
    lu.compute(b);
    return lu;
  }

  /// g·x for a scalar, diagonal (channel-wise product) or full gain g.
  static signal_type apply(const Gain& g, const signal_type& x) noexcept {
    using kind = detail::input_gain_kind<Gain, signal_type>;
    if constexpr (kind::diagonal) {
      return signal_type(g.cwiseProduct(x));
    } else {  // a scalar gain, or a full matrix: the product g·x
      return signal_type(g * x);
    }
  }

  Law law_;
  Gain b_;
  Drift drift_;
  Gain b_inv_{};
  signal_type virtual_ = zero_signal<signal_type>();
};

/// `with_input_gain(law, b)`, `with_input_gain(law, b, drift)`: the law for dσ/dt = a + b·u + f
/// (see InputGain).
template <ControlLaw Law, class Gain, class Drift = NoDrift>
  requires InputGainFor<Gain, typename Law::signal_type>
[[nodiscard]] InputGain<Law, Gain, Drift> with_input_gain(Law law, Gain b, Drift drift = Drift{}) {
  return InputGain<Law, Gain, Drift>(std::move(law), std::move(b), std::move(drift));
}

/// `with_input_gain(controller, b[, drift])`: the same controller (period, plausible range,
/// fault policy, and the law's current states) with its law behind the input gain b.
template <ControlLaw Law, class Policy, class Gain, class Drift = NoDrift>
  requires InputGainFor<Gain, typename Law::signal_type>
[[nodiscard]] SampledController<InputGain<Law, Gain, Drift>, Policy> with_input_gain(
    const SampledController<Law, Policy>& controller, Gain b, Drift drift = Drift{}) {
  return controller.rebind(with_input_gain(controller.law(), std::move(b), std::move(drift)));
}

}  // namespace hosm
