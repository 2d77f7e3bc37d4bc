#pragma once
/// @file
/// Linear sliding surfaces for a tracking error of relative degree r:
///
///     σ = e^(r−1) + c_{r−2}·e^(r−2) + … + c_1·ė + c_0·e,   e = y − y_ref,
///
/// the classical choice that turns the output's r-th order tracking problem into the
/// first-order one of the paper's eq. (1), dσ/dt = a + b·u + f (Shtessel, Edwards, Fridman,
/// Levant, "Sliding Mode Control and Observation", 2014, Sec. 1.2). On σ = 0 the error obeys
/// e^(r−1) + … + c_0·e = 0, which decays when s^(r−1) + c_{r−2}·s^(r−2) + … + c_0 is Hurwitz.
///
/// Three pieces: `LinearSurface` (the coefficients, given or placed from poles, Hurwitz-checked),
/// `SurfacePlant` (a plant whose measured output is the full derivative vector of y, with σ as
/// the measurement the controller sees) and `OutputFeedback` (a law that gets only y_k and
/// estimates ė, …, e^(r−1) with a LevantDifferentiator).
/// Equations: `docs/equations.md#linear-surface`.

#include "hosm/core/concepts.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/core/hot_path.hpp"
#include "hosm/core/hurwitz.hpp"
#include "hosm/core/parts.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/tuning.hpp"
#include "hosm/differentiators/levant_differentiator.hpp"
#include "hosm/surfaces/reference.hpp"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <tuple>
#include <utility>

namespace hosm {

namespace detail {
inline constexpr const char* surface_coefficient_names[] = {"c_0", "c_1", "c_2", "c_3",
                                                            "c_4", "c_5", "c_6"};
inline constexpr const char* surface_pole_names[] = {"pole_0", "pole_1", "pole_2", "pole_3",
                                                     "pole_4", "pole_5", "pole_6"};
}  // namespace detail

/// σ = e^(r−1) + Σ_{j<r−1} c_j·e^(j) for a tracking error of relative degree R = r (1 … 8;
/// R = 1 is σ = e). Coefficients c_0 … c_{r−2} are given, or placed from r − 1 real poles
/// (`from_poles`: s^(r−1) + … + c_0 = Π(s − p_i)). Either way the polynomial must be Hurwitz;
/// `check` names the coefficient (or pole) that breaks it.
template <std::floating_point S, int R>
  requires(R >= 1 && R <= 8)
class LinearSurface {
 public:
  /// The floating-point type of σ, the coefficients and the errors.
  using scalar_type = S;
  /// The relative degree r of the tracked output (the length of {e, …, e^(r−1)}).
  static constexpr int relative_degree = R;
  /// c_0 … c_{r−2} (or r − 1 poles, for from_poles).
  using coefficient_array = std::array<S, static_cast<std::size_t>(R - 1)>;
  /// {e, ė, …, e^(r−1)} (or the same derivatives of y, or of y_ref).
  using derivative_array = std::array<S, static_cast<std::size_t>(R)>;

  /// Precondition: `check(c)` (else std::invalid_argument naming the coefficient).
  explicit LinearSurface(const coefficient_array& c) : c_(c) { enforce(check(c)); }
  LinearSurface()
    requires(R == 1)
  = default;

  /// Every c_j finite and > 0 (necessary), and s^(r−1) + c_{r−2}·s^(r−2) + … + c_0 Hurwitz
  /// (Routh: every entry of the first column > 0; a failing row s^j names c_j).
  [[nodiscard]] static ConfigStatus check(const coefficient_array& c) noexcept {
    constexpr int n = R - 1;  // degree
    for (int j = 0; j < n; ++j) {
      const ConfigStatus s = config::positive("LinearSurface", detail::surface_coefficient_names[j],
                                              c[at(j)]);
      if (!s.ok()) return s;
    }
    if constexpr (n >= 3) {
      // s^n + a_1 s^(n−1) + … + a_n with a_k = c_{n−k}; rows 0 and 1 hold 1 and the c_j
      // checked above, so a failing row i ≥ 2 (the row of s^(n−i)) names c_{n−i}.
      std::array<double, n> a{};
      for (int k = 1; k <= n; ++k) a[at(k - 1)] = static_cast<double>(c[at(n - k)]);
      const int i = routh_failing_row(a);
      if (i != 0) {
        return {"LinearSurface", detail::surface_coefficient_names[n - i],
                static_cast<double>(c[at(n - i)]),
                "such that s^(r-1) + c_(r-2)*s^(r-2) + ... + c_0 is Hurwitz (Routh first "
                "column not positive at this power of s)"};
      }
    }
    return config::ok;
  }

  /// Every pole finite and < 0 (real poles; `check_poles` names pole_i).
  [[nodiscard]] static ConfigStatus check_poles(const coefficient_array& poles) noexcept {
    for (int j = 0; j < R - 1; ++j) {
      const auto p = static_cast<double>(poles[at(j)]);
      if (!(std::isfinite(p) && p < 0.0))
        return {"LinearSurface", detail::surface_pole_names[j], p, "finite and < 0 (Hurwitz)"};
    }
    return config::ok;
  }

  /// The coefficients of Π_i (s − p_i), c_0 first. Precondition: check_poles(poles).
  [[nodiscard]] static coefficient_array coefficients_from_poles(
      const coefficient_array& poles) noexcept {
    std::array<S, static_cast<std::size_t>(R)> poly{};  // ascending, monic at the top
    poly[0] = S{1};
    for (int i = 0; i < R - 1; ++i) {
      // poly·(s − p): degree i → i + 1
      for (int j = i + 1; j >= 0; --j) {
        const S lower = j > 0 ? poly[at(j - 1)] : S{0};
        const S here = j <= i ? poly[at(j)] : S{0};
        poly[at(j)] = lower - poles[at(i)] * here;
      }
    }
    coefficient_array c{};
    for (int j = 0; j < R - 1; ++j) c[at(j)] = poly[at(j)];
    return c;
  }

  /// The surface whose error dynamics have the poles p_i (real, < 0).
  [[nodiscard]] static LinearSurface from_poles(const coefficient_array& poles) {
    enforce(check_poles(poles));
    return LinearSurface(coefficients_from_poles(poles));
  }
  /// The same without exceptions.
  [[nodiscard]] static Result<LinearSurface> try_from_poles(const coefficient_array& poles) {
    const ConfigStatus s = check_poles(poles);
    if (!s.ok()) return s;
    return try_make<LinearSurface>(coefficients_from_poles(poles));
  }

  /// σ from {e, ė, …, e^(r−1)}.
  [[nodiscard]] S sigma(const derivative_array& e) const noexcept {
    S s = e[at(R - 1)];
    for (int j = 0; j < R - 1; ++j) s += c_[at(j)] * e[at(j)];
    return s;
  }
  /// σ from {y, ẏ, …, y^(r−1)} and the reference at t.
  template <class Ref>
    requires Reference<Ref, S, R>
  [[nodiscard]] S sigma(S t, const derivative_array& y, const Ref& ref) const noexcept {
    const derivative_array yr = ref.template derivatives<R>(t);
    derivative_array e{};
    for (int j = 0; j < R; ++j) e[at(j)] = y[at(j)] - yr[at(j)];
    return sigma(e);
  }

  /// c_j. Precondition: 0 ≤ j < r − 1.
  [[nodiscard]] S coefficient(int j) const noexcept { return c_[at(j)]; }
  /// c_0 … c_{r−2}, c_0 first.
  [[nodiscard]] const coefficient_array& coefficients() const noexcept { return c_; }

 private:
  static constexpr std::size_t at(int i) noexcept { return static_cast<std::size_t>(i); }
  coefficient_array c_{};
};

/// A plant whose output is its full derivative vector {y, ẏ, …, y^(r−1)} (an
/// Eigen::Matrix<S, r, 1>), seen through a LinearSurface and a reference: the measured output
/// of the adapted plant is σ(t) = surface(y(t) − y_ref(t)), what a SampledController of the
/// paper's form expects (full-state feedback). Models Plant.
template <Plant P, class Ref>
  requires std::same_as<typename P::output_type,
                        Eigen::Matrix<typename P::scalar_type,
                                      P::output_type::RowsAtCompileTime, 1>>
class SurfacePlant {
 public:
  /// The wrapped plant's scalar type.
  using scalar_type = typename P::scalar_type;
  /// The wrapped plant's state (integrated unchanged).
  using state_type = typename P::state_type;
  /// The wrapped plant's input u.
  using input_type = typename P::input_type;
  /// The measured output: σ, a scalar.
  using output_type = scalar_type;
  /// r, the length of the plant's output vector {y, ẏ, …, y^(r−1)}.
  static constexpr int relative_degree = P::output_type::RowsAtCompileTime;
  /// The surface σ is built with.
  using surface_type = LinearSurface<scalar_type, relative_degree>;

  /// Wraps `plant`; σ(t) = surface(y(t) − y_ref(t)) with y_ref from `reference`.
  SurfacePlant(P plant, surface_type surface, Ref reference)
      : plant_(std::move(plant)), surface_(std::move(surface)), ref_(std::move(reference)) {}

  /// The wrapped plant's initial state.
  [[nodiscard]] state_type initial_state() const { return plant_.initial_state(); }
  /// The wrapped plant's dx/dt at (t, x) under input u (the surface does not change the dynamics).
  [[nodiscard]] state_type derivative(scalar_type t, const state_type& x,
                                      const input_type& u) const {
    return plant_.derivative(t, x, u);
  }
  /// σ(t) = surface(y − y_ref).
  [[nodiscard]] scalar_type output(scalar_type t, const state_type& x) const {
    return surface_.sigma(t, to_array(plant_.output(t, x)), ref_);
  }
  /// e(t) = y − y_ref and its derivatives, from the state.
  [[nodiscard]] typename surface_type::derivative_array error(scalar_type t,
                                                              const state_type& x) const {
    auto y = to_array(plant_.output(t, x));
    const auto yr = ref_.template derivatives<relative_degree>(t);
    for (std::size_t j = 0; j < y.size(); ++j) y[j] -= yr[j];
    return y;
  }
  /// The wrapped plant.
  [[nodiscard]] const P& plant() const noexcept { return plant_; }
  /// The sliding surface.
  [[nodiscard]] const surface_type& surface() const noexcept { return surface_; }
  /// The reference y_ref.
  [[nodiscard]] const Ref& reference() const noexcept { return ref_; }

 private:
  static typename surface_type::derivative_array to_array(const typename P::output_type& y) {
    typename surface_type::derivative_array a{};
    for (int j = 0; j < relative_degree; ++j) a[static_cast<std::size_t>(j)] = y[j];
    return a;
  }
  P plant_;
  surface_type surface_;
  Ref ref_;
};

/// `with_surface(plant, surface, reference)`: see SurfacePlant.
template <Plant P, class Ref>
[[nodiscard]] auto with_surface(
    P plant,
    LinearSurface<typename P::scalar_type, P::output_type::RowsAtCompileTime> surface,
    Ref reference) {
  return SurfacePlant<P, Ref>(std::move(plant), std::move(surface), std::move(reference));
}

/// Output feedback on a LinearSurface: the sample's σ is the measured output y_k (a scalar),
/// a LevantDifferentiator of order r − 1 fed with y_k estimates ẏ, …, y^(r−1), and the law runs
/// on
///
///     σ̂_k = (y_k − y_ref) + Σ_{j=1}^{r−1} c̃_j·(z_j − y_ref^(j)),   (c̃_{r−1} = 1, c̃_j = c_j)
///
/// z_j the differentiator's estimates at t_k (from y_0 … y_{k−1}; Levant 2003, see
/// levant_differentiator.hpp), the measured y_k for the error itself. `advance` advances the
/// law with the same σ̂_k and then the differentiator with y_k. The differentiator's Lipschitz
/// constant L must bound |y^(r)| (the plant's, under control). Models ControlLaw on S.
template <ControlLaw Law, int R, class Ref, class Sampling = HomogeneousDiscrete>
  requires(R >= 2 && std::floating_point<typename Law::signal_type> &&
           Reference<Ref, typename Law::signal_type, R>)
class OutputFeedback {
 public:
  /// The law's scalar signal type (the measured y and the control u).
  using signal_type = typename Law::signal_type;
  /// Same as signal_type.
  using scalar_type = signal_type;
  /// The surface σ̂ is built with.
  using surface_type = LinearSurface<scalar_type, R>;
  /// The Levant differentiator of order r − 1 that estimates ẏ, …, y^(r−1) from y_k.
  using differentiator_type = LevantDifferentiator<scalar_type, R - 1, Sampling>;

  /// The gains: the law's and the differentiator's (the surface and the reference are fixed).
  struct Gains {
    /// The wrapped law's gains.
    typename Law::Gains law;
    /// The differentiator's gains (L and the λ_i).
    typename differentiator_type::Gains differentiator;
    /// The law's check, then the differentiator's.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::first_error(law.check(), differentiator.check());
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The state: the law's and the differentiator's.
  struct State {
    /// The wrapped law's state.
    typename Law::State law;
    /// The differentiator's estimates and monitor.
    typename differentiator_type::State differentiator;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// The law `law` on σ̂ of `surface`, with `differentiator` fed y_k and the reference `reference`.
  OutputFeedback(surface_type surface, differentiator_type differentiator, Ref reference, Law law)
      : surface_(std::move(surface)),
        diff_(std::move(differentiator)),
        ref_(std::move(reference)),
        law_(std::move(law)) {}

  /// σ̂_k from y_k (= s.sigma) and the differentiator's prior state.
  [[nodiscard]] scalar_type surface_value(const Sample<scalar_type>& s) const noexcept {
    typename surface_type::derivative_array y{};
    y[0] = s.sigma;
    for (int j = 1; j < R; ++j) y[static_cast<std::size_t>(j)] = diff_.derivative(j);
    return surface_.sigma(s.time, y, ref_);
  }

  /// The law's output for σ̂_k (surface_value) instead of y_k.
  [[nodiscard]] HOSM_HOT_PATH scalar_type output(const Sample<scalar_type>& s) {
    return law_.output(on_surface(s));
  }
  /// Advances the law with σ̂_k and u_applied, then the differentiator with y_k over the period T.
  HOSM_HOT_PATH void advance(const Sample<scalar_type>& s, const scalar_type& u_applied) {
    law_.advance(on_surface(s), u_applied);
    diff_.advance(s.sigma, s.period);
  }
  /// Resets the law and the differentiator.
  void reset() {
    law_.reset();
    diff_.reset();
  }

  /// The sliding surface.
  [[nodiscard]] const surface_type& surface() const noexcept { return surface_; }
  /// The differentiator (its estimates ẏ, …, y^(r−1)).
  [[nodiscard]] const differentiator_type& differentiator() const noexcept { return diff_; }
  /// The differentiator, to `initialize(y_0)` it before the first sample.
  [[nodiscard]] differentiator_type& differentiator() noexcept { return diff_; }
  /// The reference y_ref.
  [[nodiscard]] const Ref& reference() const noexcept { return ref_; }
  /// The wrapped law (for its telemetry).
  [[nodiscard]] const Law& law() const noexcept { return law_; }
  /// The law and the differentiator, for `get<T>()` (Composite).
  [[nodiscard]] auto parts() const noexcept { return std::tie(law_, diff_); }

  /// The law's and the differentiator's gains now.
  [[nodiscard]] Gains gains() const noexcept
    requires Tunable<Law>
  {
    return {law_.gains(), diff_.gains()};
  }
  /// Replaces both parts' gains when `g.check()` passes (both checked before either changes)
  /// and returns its status; otherwise changes nothing. Every state is kept.
  ConfigStatus set_gains(const Gains& g) noexcept
    requires Tunable<Law>
  {
    const ConfigStatus status = g.check();
    if (status.ok()) {
      (void)law_.set_gains(g.law);
      (void)diff_.set_gains(g.differentiator);
    }
    return status;
  }
  /// A snapshot of the state.
  [[nodiscard]] State state() const noexcept
    requires Restorable<Law>
  {
    return {law_.state(), diff_.state()};
  }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept
    requires Restorable<Law>
  {
    law_.set_state(s.law);
    diff_.set_state(s.differentiator);
  }
  /// The one component of type T inside (the law, a part of it, or the differentiator), see find_part.
  template <class T>
  [[nodiscard]] const T& get() const noexcept {
    return find_part<T>(*this);
  }

 private:
  [[nodiscard]] Sample<scalar_type> on_surface(const Sample<scalar_type>& s) const noexcept {
    return {s.index, s.time, surface_value(s), s.period};
  }
  surface_type surface_;
  differentiator_type diff_;
  Ref ref_;
  Law law_;
};

/// `output_feedback(surface, differentiator, reference, law)`: see OutputFeedback.
template <ControlLaw Law, int R, class Ref, class Sampling>
[[nodiscard]] OutputFeedback<Law, R, Ref, Sampling> output_feedback(
    LinearSurface<typename Law::signal_type, R> surface,
    LevantDifferentiator<typename Law::signal_type, R - 1, Sampling> differentiator,
    Ref reference, Law law) {
  return {std::move(surface), std::move(differentiator), std::move(reference), std::move(law)};
}

}  // namespace hosm
