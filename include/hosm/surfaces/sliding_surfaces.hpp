#pragma once
/// @file
/// Nonlinear and integral sliding surfaces for a tracking error e = y − y_ref of relative
/// degree 2 (the error e and its rate ė measured), next to `LinearSurface`:
///
/// | surface                      | σ                                   | source |
/// |------------------------------|-------------------------------------|--------|
/// | `TerminalSurface`            | ė + β·sig(e)^(q/p)                  | Zak 1988; Man, Paplinski & Wu 1994 |
/// | `NonsingularTerminalSurface` | e + (1/β)·sig(ė)^(p/q)              | Feng, Yu & Man 2002 |
/// | `FastTerminalSurface`        | ė + α·e + β·sig(e)^(q/p)            | Yu & Man 2002 |
/// | `IntegralSlidingSurface`     | ė + c·e + k_i·∫e dt                 | Slotine & Li 1991, §7.1.1 |
/// | `PIDSurface`                 | k_p·e + k_i·∫e dt + k_d·ė           | Eker 2006 |
/// | `GlobalSlidingSurface`       | ė + c·e − (ė_0 + c·e_0)·exp(−β·(t − t_0)) | time-varying surface, no reaching phase (class comment) |
/// | `PredefinedTimeSurface`      | ė + (1/(p·T_c))·exp(\|e\|^p)·sig(e)^(1−p) | Sánchez-Torres et al. 2018 (class comment) |
///
/// Every surface is a class template on the signal V (float, double or a fixed-size Eigen
/// column vector, one independent channel per row) with `sigma(e, ė)`, `advance(e, T)` and
/// `reset()`; the two integral surfaces hold ∫e, advanced once per controller sample with the
/// sample's held period T (the left rectangle rule z_{k+1} = z_k + T·e_k, so σ_k reads
/// z_k = T·Σ_{j<k} e_j; no internal time step). `SurfaceFeedback` puts any of them in front of
/// a sliding law: its signal is the stacked error (e, ė), its output (u, 0), the law runs on σ.
/// Equations: `docs/equations.md#terminal-surface` and the sections after it.

#include "hosm/core/concepts.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/core/hot_path.hpp"
#include "hosm/core/integral_clamp.hpp"
#include "hosm/core/math.hpp"
#include "hosm/core/parts.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"
#include "hosm/core/tuning.hpp"

#include <Eigen/Core>

#include <cmath>
#include <concepts>
#include <tuple>
#include <utility>

namespace hosm {

namespace detail {
/// ok when q and p are odd positive integers with q < p (the exponent q/p of a terminal
/// surface lies in (0, 1)); otherwise the error names q or p.
[[nodiscard]] constexpr ConfigStatus terminal_exponent(const char* component, int q,
                                                       int p) noexcept {
  return config::first_error(
      config::require(q >= 1 && q % 2 == 1, component, "q", q, "an odd integer >= 1"),
      config::require(p % 2 == 1 && p > q, component, "p", p, "an odd integer > q"));
}

/// What the three terminal surfaces share: gains G (with `check()` and the fractional
/// `exponent()`), the exponent kept as S, no state.
template <Signal V, class G>
class FractionalSurface {
 public:
  /// The signal: one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// The gains.
  using Gains = G;
  /// Stateless: the state is empty.
  struct State {
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// Stateless: nothing to advance.
  void advance(const V&, scalar_type) noexcept {}
  /// Stateless: nothing to reset.
  void reset() noexcept {}
  /// The gains now.
  [[nodiscard]] Gains gains() const noexcept { return g_; }
  /// Replaces the gains when `g.check()` passes and returns its status; otherwise changes nothing.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) {
      g_ = g;
      exponent_ = g.exponent();
    }
    return status;
  }
  /// Stateless: the snapshot is empty.
  [[nodiscard]] State state() const noexcept { return {}; }
  /// Stateless: nothing to put back.
  void set_state(const State&) noexcept {}

 protected:
  /// Precondition: `g.check()` (else std::invalid_argument naming the parameter).
  explicit FractionalSurface(const Gains& g) { enforce(set_gains(g)); }
  Gains g_{};
  scalar_type exponent_{};
};

/// The integral state of an integral surface: z_{k+1} = z_k + T·e_k (left rectangle rule),
/// flushed of subnormals as every integrating state of hosm (`apply_clamp`, core/integral_clamp.hpp).
template <Signal V>
struct ErrorIntegral {
  /// z_k = T·Σ_{j<k} e_j.
  V integral = zero_signal<V>();
  /// z_{k+1} = z_k + T·e_k.
  void advance(const V& e, scalar_of<V> T) noexcept {
    integral = V(integral + T * e);
    apply_clamp(NoIntegralClamp{}, integral);
  }
  /// Member-by-member comparison.
  bool operator==(const ErrorIntegral&) const = default;
};

/// What the two integral surfaces share: gains G (with `check()`) and the integral z of e.
template <Signal V, class G>
class IntegratingSurface {
 public:
  /// The signal: one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// The gains.
  using Gains = G;
  /// The integral z_k.
  using State = ErrorIntegral<V>;

  /// z_{k+1} = z_k + T·e_k, T the sample's held period.
  void advance(const V& e, scalar_type T) noexcept { z_.advance(e, T); }
  /// z = 0.
  void reset() noexcept { z_ = {}; }
  /// z_k.
  [[nodiscard]] const V& integral() const noexcept { return z_.integral; }
  /// The gains now.
  [[nodiscard]] Gains gains() const noexcept { return g_; }
  /// Replaces the gains when `g.check()` passes and returns its status; otherwise changes
  /// nothing. The integral is kept.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) g_ = g;
    return status;
  }
  /// A snapshot of z.
  [[nodiscard]] State state() const noexcept { return z_; }
  /// Puts a snapshot back.
  void set_state(const State& s) noexcept { z_ = s; }

 protected:
  /// Precondition: `g.check()` (else std::invalid_argument naming the parameter).
  explicit IntegratingSurface(const Gains& g) : g_(g) { enforce(g_.check()); }
  Gains g_;
  State z_{};
};
}  // namespace detail

/// The gains of `TerminalSurface`: β, q, p.
template <std::floating_point S>
struct TerminalSurfaceGains {
  /// β > 0.
  S beta;
  /// Numerator q of the exponent q/p (odd, ≥ 1).
  int q;
  /// Denominator p of the exponent q/p (odd, > q).
  int p;
  /// β finite and > 0, q and p odd with 1 ≤ q < p.
  [[nodiscard]] ConfigStatus check() const noexcept {
    return config::first_error(config::positive("TerminalSurface", "beta", beta),
                               detail::terminal_exponent("TerminalSurface", q, p));
  }
  /// q/p.
  [[nodiscard]] S exponent() const noexcept { return static_cast<S>(q) / static_cast<S>(p); }
  /// Member-by-member comparison.
  bool operator==(const TerminalSurfaceGains&) const = default;
};

/// The terminal sliding surface σ = ė + β·sig(e)^(q/p), β > 0, p > q odd positive integers
/// (Zak, "Terminal attractors for addressable memory in neural networks", Phys. Lett. A 133,
/// 1988; Man, Paplinski & Wu, "A robust MIMO terminal sliding mode control scheme for rigid
/// robotic manipulators", IEEE TAC 39(12), 1994). On σ = 0, ė = −β·sig(e)^(q/p) reaches e = 0
/// in the finite time |e(0)|^(1−q/p) / (β·(1 − q/p)). Singular: dσ/dt = ë + β·(q/p)·|e|^(q/p−1)·ė
/// is unbounded as e → 0 with ė ≠ 0, so a law that enforces σ = 0 needs unbounded control
/// there (why the nonsingular surface exists). Stateless. Models ErrorSurface.
template <Signal V>
class TerminalSurface : public detail::FractionalSurface<V, TerminalSurfaceGains<scalar_of<V>>> {
  using Base = detail::FractionalSurface<V, TerminalSurfaceGains<scalar_of<V>>>;

 public:
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// β, q, p.
  using Gains = TerminalSurfaceGains<scalar_type>;

  /// Precondition: `Gains{beta, q, p}.check()` (else std::invalid_argument naming the parameter).
  TerminalSurface(scalar_type beta, int q, int p) : Base(Gains{beta, q, p}) {}
  /// Precondition: `g.check()`.
  explicit TerminalSurface(const Gains& g) : Base(g) {}
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(scalar_type beta, int q, int p) noexcept {
    return Gains{beta, q, p}.check();
  }

  /// σ = ė + β·sig(e)^(q/p), channel by channel.
  [[nodiscard]] V sigma(const V& e, const V& edot) const noexcept {
    return V(edot + this->g_.beta * sig(e, this->exponent_));
  }
};

/// The gains of `NonsingularTerminalSurface`: β, p, q.
template <std::floating_point S>
struct NonsingularTerminalSurfaceGains {
  /// β > 0.
  S beta;
  /// Numerator p of the exponent p/q (odd).
  int p;
  /// Denominator q of the exponent p/q (odd, ≥ 1).
  int q;
  /// β finite and > 0; q, p odd with q < p < 2·q.
  [[nodiscard]] ConfigStatus check() const noexcept {
    return config::first_error(
        config::positive("NonsingularTerminalSurface", "beta", beta),
        detail::terminal_exponent("NonsingularTerminalSurface", q, p),
        config::require(p < 2 * q, "NonsingularTerminalSurface", "p", p, "< 2*q (1 < p/q < 2)"));
  }
  /// p/q.
  [[nodiscard]] S exponent() const noexcept { return static_cast<S>(p) / static_cast<S>(q); }
  /// Member-by-member comparison.
  bool operator==(const NonsingularTerminalSurfaceGains&) const = default;
};

/// The nonsingular terminal sliding surface σ = e + (1/β)·sig(ė)^(p/q), β > 0, p > q odd
/// positive integers with 1 < p/q < 2 (Feng, Yu & Man, "Non-singular terminal sliding mode
/// control of rigid manipulators", Automatica 38, 2002, 2159–2167). On σ = 0 it is the terminal
/// surface ė = −β^(q/p)·sig(e)^(q/p) (the same finite-time convergence), but
/// dσ/dt = ė + (p/(q·β))·|ė|^(p/q−1)·ë has no negative power: the control enters with the
/// bounded factor |ė|^(p/q−1) and no singularity at e = 0. Feng et al.'s own law adds
/// −β·(q/p)·sig(ė)^(2−p/q) (the equivalent control of ÿ = u); a law on σ alone still reaches
/// the surface because ė = 0 with σ ≠ 0 is not an attractor. Stateless. Models ErrorSurface.
template <Signal V>
class NonsingularTerminalSurface
    : public detail::FractionalSurface<V, NonsingularTerminalSurfaceGains<scalar_of<V>>> {
  using Base = detail::FractionalSurface<V, NonsingularTerminalSurfaceGains<scalar_of<V>>>;

 public:
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// β, p, q.
  using Gains = NonsingularTerminalSurfaceGains<scalar_type>;

  /// Precondition: `Gains{beta, p, q}.check()` (else std::invalid_argument naming the parameter).
  NonsingularTerminalSurface(scalar_type beta, int p, int q) : Base(Gains{beta, p, q}) {}
  /// Precondition: `g.check()`.
  explicit NonsingularTerminalSurface(const Gains& g) : Base(g) {}
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(scalar_type beta, int p, int q) noexcept {
    return Gains{beta, p, q}.check();
  }

  /// σ = e + (1/β)·sig(ė)^(p/q), channel by channel.
  [[nodiscard]] V sigma(const V& e, const V& edot) const noexcept {
    return V(e + sig(edot, this->exponent_) / this->g_.beta);
  }
};

/// The gains of `FastTerminalSurface`: α, β, q, p.
template <std::floating_point S>
struct FastTerminalSurfaceGains {
  /// α > 0 (the linear term).
  S alpha;
  /// β > 0 (the fractional term).
  S beta;
  /// Numerator q of the exponent q/p (odd, ≥ 1).
  int q;
  /// Denominator p of the exponent q/p (odd, > q).
  int p;
  /// α, β finite and > 0, q and p odd with 1 ≤ q < p.
  [[nodiscard]] ConfigStatus check() const noexcept {
    return config::first_error(config::positive("FastTerminalSurface", "alpha", alpha),
                               config::positive("FastTerminalSurface", "beta", beta),
                               detail::terminal_exponent("FastTerminalSurface", q, p));
  }
  /// q/p.
  [[nodiscard]] S exponent() const noexcept { return static_cast<S>(q) / static_cast<S>(p); }
  /// Member-by-member comparison.
  bool operator==(const FastTerminalSurfaceGains&) const = default;
};

/// The fast terminal sliding surface σ = ė + α·e + β·sig(e)^(q/p), α, β > 0, p > q odd
/// positive integers (Yu & Man, "Fast terminal sliding-mode control design for nonlinear
/// dynamical systems", IEEE TCAS-I 49(2), 2002, 261–264). Far from e = 0 the linear term
/// dominates (exponential approach), near it the fractional one (finite time): on σ = 0,
/// e reaches 0 in (p/(α·(p − q)))·ln((α·|e(0)|^((p−q)/p) + β)/β). The same singularity as the
/// terminal surface: dσ/dt contains β·(q/p)·|e|^(q/p−1)·ė. Stateless. Models ErrorSurface.
template <Signal V>
class FastTerminalSurface
    : public detail::FractionalSurface<V, FastTerminalSurfaceGains<scalar_of<V>>> {
  using Base = detail::FractionalSurface<V, FastTerminalSurfaceGains<scalar_of<V>>>;

 public:
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// α, β, q, p.
  using Gains = FastTerminalSurfaceGains<scalar_type>;

  /// Precondition: `Gains{alpha, beta, q, p}.check()` (else std::invalid_argument naming the
  /// parameter).
  FastTerminalSurface(scalar_type alpha, scalar_type beta, int q, int p)
      : Base(Gains{alpha, beta, q, p}) {}
  /// Precondition: `g.check()`.
  explicit FastTerminalSurface(const Gains& g) : Base(g) {}
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(scalar_type alpha, scalar_type beta, int q,
                                          int p) noexcept {
    return Gains{alpha, beta, q, p}.check();
  }

  /// σ = ė + α·e + β·sig(e)^(q/p), channel by channel.
  [[nodiscard]] V sigma(const V& e, const V& edot) const noexcept {
    return V(edot + this->g_.alpha * e + this->g_.beta * sig(e, this->exponent_));
  }
};

/// The gains of `IntegralSlidingSurface`: c, k_i.
template <std::floating_point S>
struct IntegralSlidingSurfaceGains {
  /// c > 0 (the proportional coefficient).
  S c;
  /// k_i > 0 (the integral coefficient).
  S ki;
  /// c and k_i finite and > 0 (s² + c·s + k_i Hurwitz).
  [[nodiscard]] ConfigStatus check() const noexcept {
    return config::first_error(config::positive("IntegralSlidingSurface", "c", c),
                               config::positive("IntegralSlidingSurface", "ki", ki));
  }
  /// Member-by-member comparison.
  bool operator==(const IntegralSlidingSurfaceGains&) const = default;
};

/// The integral sliding surface σ_k = ė_k + c·e_k + k_i·z_k, z_{k+1} = z_k + T·e_k (z_0 = 0):
/// Slotine & Li's σ = (d/dt + λ)^n ∫e dt for a plant of order n = 2 (*Applied Nonlinear
/// Control*, 1991, §7.1.1), c = 2λ and k_i = λ², with free c, k_i > 0. On σ = 0 the integral
/// w = ∫e obeys ẅ + c·ẇ + k_i·w = 0 (Hurwitz for c, k_i > 0), so e → 0 with no steady-state
/// error under a constant disturbance. z really integrates: it advances once per controller
/// sample with the held period T (left rectangle rule), never with an internal step.
/// `set_state` can start z where σ(0) = 0 (no reaching phase, Slotine & Li's remark). Flushes
/// subnormal z. Models ErrorSurface.
template <Signal V>
class IntegralSlidingSurface
    : public detail::IntegratingSurface<V, IntegralSlidingSurfaceGains<scalar_of<V>>> {
  using Base = detail::IntegratingSurface<V, IntegralSlidingSurfaceGains<scalar_of<V>>>;

 public:
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// c, k_i.
  using Gains = IntegralSlidingSurfaceGains<scalar_type>;

  /// Precondition: c, k_i finite and > 0 (else std::invalid_argument naming the parameter).
  IntegralSlidingSurface(scalar_type c, scalar_type ki) : Base(Gains{c, ki}) {}
  /// Precondition: `g.check()`.
  explicit IntegralSlidingSurface(const Gains& g) : Base(g) {}
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(scalar_type c, scalar_type ki) noexcept {
    return Gains{c, ki}.check();
  }

  /// σ_k = ė_k + c·e_k + k_i·z_k (z_k from e_0 … e_{k−1}).
  [[nodiscard]] V sigma(const V& e, const V& edot) const noexcept {
    return V(edot + this->g_.c * e + this->g_.ki * this->z_.integral);
  }
};

/// The gains of `PIDSurface`: k_p, k_i, k_d.
template <std::floating_point S>
struct PIDSurfaceGains {
  /// k_p > 0.
  S kp;
  /// k_i > 0.
  S ki;
  /// k_d > 0.
  S kd;
  /// k_p, k_i, k_d finite and > 0.
  [[nodiscard]] ConfigStatus check() const noexcept {
    return config::first_error(config::positive("PIDSurface", "kp", kp),
                               config::positive("PIDSurface", "ki", ki),
                               config::positive("PIDSurface", "kd", kd));
  }
  /// Member-by-member comparison.
  bool operator==(const PIDSurfaceGains&) const = default;
};

/// The PID sliding surface σ_k = k_p·e_k + k_i·z_k + k_d·ė_k, z_{k+1} = z_k + T·e_k (z_0 = 0)
/// (Eker, "Sliding mode control with PID sliding surface and experimental application to an
/// electromechanical plant", ISA Transactions 45(1), 2006, 109–118; Stepanenko, Cao & Su,
/// Int. J. Robust Nonlinear Control 8, 1998). On σ = 0, w = ∫e obeys
/// k_d·ẅ + k_p·ẇ + k_i·w = 0, Hurwitz for k_p, k_i, k_d > 0; k_d > 0 keeps the relative degree
/// of σ to u at 1. The integral as in IntegralSlidingSurface (k_d = 1 there, c = k_p).
/// Models ErrorSurface.
template <Signal V>
class PIDSurface : public detail::IntegratingSurface<V, PIDSurfaceGains<scalar_of<V>>> {
  using Base = detail::IntegratingSurface<V, PIDSurfaceGains<scalar_of<V>>>;

 public:
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// k_p, k_i, k_d.
  using Gains = PIDSurfaceGains<scalar_type>;

  /// Precondition: k_p, k_i, k_d finite and > 0 (else std::invalid_argument naming the parameter).
  PIDSurface(scalar_type kp, scalar_type ki, scalar_type kd) : Base(Gains{kp, ki, kd}) {}
  /// Precondition: `g.check()`.
  explicit PIDSurface(const Gains& g) : Base(g) {}
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(scalar_type kp, scalar_type ki, scalar_type kd) noexcept {
    return Gains{kp, ki, kd}.check();
  }

  /// σ_k = k_p·e_k + k_i·z_k + k_d·ė_k (z_k from e_0 … e_{k−1}).
  [[nodiscard]] V sigma(const V& e, const V& edot) const noexcept {
    return V(this->g_.kp * e + this->g_.ki * this->z_.integral + this->g_.kd * edot);
  }
};

/// A surface of this header: σ from (e, ė), advanced with e_k and T once per sample.
template <class Sf>
concept ErrorSurface = requires(Sf& sf, const Sf& csf, const typename Sf::signal_type& e,
                                scalar_of<typename Sf::signal_type> T) {
  { csf.sigma(e, e) } -> std::same_as<typename Sf::signal_type>;
  { sf.advance(e, T) } -> std::same_as<void>;
  { sf.reset() } -> std::same_as<void>;
};

/// A time-varying surface of this header (`GlobalSlidingSurface`): σ from (e, ė) and the
/// sample's time t_k, advanced with e_k, ė_k and t_k once per sample.
template <class Sf>
concept TimeVaryingErrorSurface =
    requires(Sf& sf, const Sf& csf, const typename Sf::signal_type& e,
             scalar_of<typename Sf::signal_type> t) {
      { csf.sigma(e, e, t) } -> std::same_as<typename Sf::signal_type>;
      { sf.advance(e, e, t) } -> std::same_as<void>;
      { sf.reset() } -> std::same_as<void>;
    };

/// A sliding law on a surface of this header, for a plant whose measured output is the
/// stacked tracking error x = (e, ė) (2·m rows for m channels: e first, then ė; for the
/// `DoubleIntegrator` regulated to 0, its full state (y, ẏ)). At sample k the law sees
/// σ_k = surface.sigma(e_k, ė_k) (a time-varying surface: sigma(e_k, ė_k, t_k), t_k the sample's
/// time) with the same k, t_k and T; `advance` advances the law with σ_k and the first m rows of
/// the applied control, then the surface with e_k and T (a time-varying one with e_k, ė_k, t_k). The output
/// is (u_k, 0): put `StateFeedbackInput<S, 2·m, m>` (controllers/discrete_lqr.hpp) between it and
/// the plant, as for any full-state law. Models ControlLaw (not channelwise: each row of the
/// law's channel needs two rows of x).
template <class Sf, ControlLaw Law>
  requires(ErrorSurface<Sf> || TimeVaryingErrorSurface<Sf>) &&
          std::same_as<typename Sf::signal_type, typename Law::signal_type>
class SurfaceFeedback {
 public:
  /// The law's and the surface's signal (m channels).
  using channel_signal_type = typename Law::signal_type;
  /// The scalar type.
  using scalar_type = scalar_of<channel_signal_type>;
  /// m, the number of channels.
  static constexpr int channels = channels_of<channel_signal_type>;
  /// x = (e, ė) (what it reads) and (u, 0) (what it outputs).
  using signal_type = Eigen::Matrix<scalar_type, 2 * channels, 1>;

  /// The gains: the law's and the surface's.
  struct Gains {
    /// The wrapped law's gains.
    gains_of_t<Law> law;
    /// The surface's gains.
    typename Sf::Gains surface;
    /// The law's check, then the surface's.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::first_error(law.check(), surface.check());
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The state: the law's and the surface's (its integral, if any).
  struct State {
    /// The wrapped law's state.
    typename Law::State law;
    /// The surface's state.
    typename Sf::State surface;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// The law `law` on σ of `surface`.
  SurfaceFeedback(Sf surface, Law law) : surface_(std::move(surface)), law_(std::move(law)) {}

  /// e_k: the first m rows of x_k.
  [[nodiscard]] static channel_signal_type error(const signal_type& x) noexcept {
    return rows(x, 0);
  }
  /// ė_k: the last m rows of x_k.
  [[nodiscard]] static channel_signal_type error_rate(const signal_type& x) noexcept {
    return rows(x, channels);
  }
  /// σ_k from x_k = (e_k, ė_k) and the surface's prior state.
  [[nodiscard]] channel_signal_type surface_value(const Sample<signal_type>& s) const noexcept {
    if constexpr (TimeVaryingErrorSurface<Sf>) {
      return surface_.sigma(error(s.sigma), error_rate(s.sigma), s.time);
    } else {
      return surface_.sigma(error(s.sigma), error_rate(s.sigma));
    }
  }

  /// (u_k, 0), u_k the law's output for σ_k.
  [[nodiscard]] HOSM_HOT_PATH signal_type output(const Sample<signal_type>& s) {
    const channel_signal_type u = law_.output(on_surface(s));
    signal_type out = signal_type::Zero();
    for (int i = 0; i < channels; ++i) out[i] = channel(u, i);
    return out;
  }
  /// Advances the law with σ_k and the applied u (the first m rows), then the surface with e_k, T.
  HOSM_HOT_PATH void advance(const Sample<signal_type>& s, const signal_type& u_applied) {
    law_.advance(on_surface(s), rows(u_applied, 0));
    if constexpr (TimeVaryingErrorSurface<Sf>) {
      surface_.advance(error(s.sigma), error_rate(s.sigma), s.time);
    } else {
      surface_.advance(error(s.sigma), s.period);
    }
  }
  /// Resets the law and the surface.
  void reset() {
    law_.reset();
    surface_.reset();
  }

  /// The surface.
  [[nodiscard]] const Sf& surface() const noexcept { return surface_; }
  /// The surface, to set its state (e.g. an integral with σ(0) = 0).
  [[nodiscard]] Sf& surface() noexcept { return surface_; }
  /// The wrapped law.
  [[nodiscard]] const Law& law() const noexcept { return law_; }
  /// The law and the surface, for `get<T>()` (Composite).
  [[nodiscard]] auto parts() const noexcept { return std::tie(law_, surface_); }
  /// The one component of type T inside, see find_part.
  template <class T>
  [[nodiscard]] const T& get() const noexcept {
    return find_part<T>(*this);
  }

  /// The law's and the surface's gains now.
  [[nodiscard]] Gains gains() const noexcept
    requires Tunable<Law>
  {
    return {law_.gains(), surface_.gains()};
  }
  /// Replaces both parts' gains when `g.check()` passes (both checked before either changes)
  /// and returns its status; otherwise changes nothing. Every state is kept.
  ConfigStatus set_gains(const Gains& g) noexcept
    requires Tunable<Law>
  {
    const ConfigStatus status = g.check();
    if (status.ok()) {
      (void)law_.set_gains(g.law);
      (void)surface_.set_gains(g.surface);
    }
    return status;
  }
  /// A snapshot of the state.
  [[nodiscard]] State state() const noexcept
    requires Restorable<Law>
  {
    return {law_.state(), surface_.state()};
  }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept
    requires Restorable<Law>
  {
    law_.set_state(s.law);
    surface_.set_state(s.surface);
  }

 private:
  [[nodiscard]] static channel_signal_type rows(const signal_type& x, int first) noexcept {
    return generate_channels<channel_signal_type>([&](int i) { return x[first + i]; });
  }
  [[nodiscard]] Sample<channel_signal_type> on_surface(const Sample<signal_type>& s) const noexcept {
    return {s.index, s.time, surface_value(s), s.period};
  }
  Sf surface_;
  Law law_;
};

/// `surface_feedback(surface, law)`: see SurfaceFeedback.
template <class Sf, ControlLaw Law>
  requires(ErrorSurface<Sf> || TimeVaryingErrorSurface<Sf>)
[[nodiscard]] SurfaceFeedback<Sf, Law> surface_feedback(Sf surface, Law law) {
  return {std::move(surface), std::move(law)};
}

/// The gains of `GlobalSlidingSurface`: c, β.
template <std::floating_point S>
struct GlobalSlidingSurfaceGains {
  /// c > 0, the slope of the nominal surface ė + c·e.
  S c;
  /// β > 0 [1/s], the decay rate of the initial offset.
  S beta;
  /// c, β finite and > 0.
  [[nodiscard]] ConfigStatus check() const noexcept {
    return config::first_error(config::positive("GlobalSlidingSurface", "c", c),
                               config::positive("GlobalSlidingSurface", "beta", beta));
  }
  /// Member-by-member comparison.
  bool operator==(const GlobalSlidingSurfaceGains&) const = default;
};

/// The state of `GlobalSlidingSurface`: the nominal value s_0 = ė_0 + c·e_0 and the time t_0 of
/// the first sample, captured by its first `advance`.
template <Signal V>
struct GlobalSurfaceStart {
  /// s_0 (per channel).
  V s0 = zero_signal<V>();
  /// t_0 [s].
  scalar_of<V> t0{0};
  /// True once s_0 and t_0 are captured.
  bool started = false;
  /// Member-by-member comparison.
  bool operator==(const GlobalSurfaceStart&) const = default;
};

/// The global sliding surface σ(t) = s(t) − s(t_0)·exp(−β·(t − t_0)), s = ė + c·e, c, β > 0: a
/// time-varying surface through the initial state, so σ(t_0) = 0 and there is no reaching
/// phase; the offset decays and σ → s. The form is that of OpenSMC 2.0.0's `GlobalSurface`
/// (`opensmc/surfaces/global_surface.py`), which cites Bartoszewicz, "Discrete-time
/// quasi-sliding-mode control strategies", IEEE TIE 45(4), 1998, and Zhihong & Yu, "Global
/// sliding mode control", Int. J. Control 72(12), 1999; neither paper, nor Choi & Park's
/// original time-varying surface through the initial state (1994), was available to check the
/// equation against (`docs/equations.md#global-sliding-surface`). Sampled: σ_k = s(e_k, ė_k) − s_0·exp(−β·(t_k − t_0)) with t_k
/// the sample's own time (`Sample::time`, k·T), never a sum of periods. s_0 and t_0 are taken by
/// the first `advance` (before it, sigma uses s_0 = s(e, ė) and t_0 = t, so σ_0 = 0 exactly).
/// On σ = 0, e obeys ė + c·e = s_0·exp(−β·(t − t_0)), so e → 0. σ̇ = ë + c·ė + β·s_0·exp(−β·(t − t_0))
/// is bounded: a law for the nominal surface works on it. Models TimeVaryingErrorSurface.
template <Signal V>
class GlobalSlidingSurface {
 public:
  /// The signal: one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// c, β.
  using Gains = GlobalSlidingSurfaceGains<scalar_type>;
  /// s_0, t_0 and whether they are captured.
  using State = GlobalSurfaceStart<V>;

  /// Precondition: c, β finite and > 0 (else std::invalid_argument naming the parameter).
  GlobalSlidingSurface(scalar_type c, scalar_type beta) : GlobalSlidingSurface(Gains{c, beta}) {}
  /// Precondition: `g.check()`.
  explicit GlobalSlidingSurface(const Gains& g) : g_(g) { enforce(g_.check()); }
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(scalar_type c, scalar_type beta) noexcept {
    return Gains{c, beta}.check();
  }

  /// The nominal surface s = ė + c·e.
  [[nodiscard]] V nominal(const V& e, const V& edot) const noexcept {
    return V(edot + g_.c * e);
  }
  /// σ_k = s(e_k, ė_k) − s_0·exp(−β·(t_k − t_0)) (s_0 = s(e_k, ė_k), t_0 = t_k before the first
  /// advance: σ = 0 exactly).
  [[nodiscard]] V sigma(const V& e, const V& edot, scalar_type t) const noexcept {
    const V s = nominal(e, edot);
    if (!x_.started) return V(s - s);
    return V(s - std::exp(-g_.beta * (t - x_.t0)) * x_.s0);
  }
  /// The offset s_0·exp(−β·(t − t_0)) at time t (zero before the first advance).
  [[nodiscard]] V offset(scalar_type t) const noexcept {
    return x_.started ? V(std::exp(-g_.beta * (t - x_.t0)) * x_.s0) : zero_signal<V>();
  }
  /// At the first sample: s_0 = s(e_0, ė_0), t_0 = t. Afterwards nothing (the offset is a
  /// closed-form function of t_k).
  void advance(const V& e, const V& edot, scalar_type t) noexcept {
    if (x_.started) return;
    x_.s0 = nominal(e, edot);
    x_.t0 = t;
    x_.started = true;
  }
  /// Forgets s_0 and t_0: the next sample starts the surface again.
  void reset() noexcept { x_ = {}; }
  /// The gains now.
  [[nodiscard]] Gains gains() const noexcept { return g_; }
  /// Replaces the gains when `g.check()` passes and returns its status; otherwise changes
  /// nothing. s_0 and t_0 are kept.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) g_ = g;
    return status;
  }
  /// A snapshot of s_0, t_0.
  [[nodiscard]] State state() const noexcept { return x_; }
  /// Puts a snapshot back.
  void set_state(const State& s) noexcept { x_ = s; }

 private:
  Gains g_;
  State x_{};
};

/// The gains of `PredefinedTimeSurface`: T_c, p.
template <std::floating_point S>
struct PredefinedTimeSurfaceGains {
  /// T_c > 0 [s], the predefined time: on σ = 0, e reaches 0 before T_c from every e(0).
  S tc;
  /// p ∈ (0, 1], the exponent.
  S p;
  /// T_c finite and > 0, p in (0, 1].
  [[nodiscard]] ConfigStatus check() const noexcept {
    return config::first_error(config::positive("PredefinedTimeSurface", "tc", tc),
                               config::require(p > S{0} && p <= S{1}, "PredefinedTimeSurface",
                                               "p", static_cast<double>(p), "in (0, 1]"));
  }
  /// Member-by-member comparison.
  bool operator==(const PredefinedTimeSurfaceGains&) const = default;
};

/// The predefined-time sliding surface σ = ė + Φ(e), Φ(e) = (1/(p·T_c))·exp(|e|^p)·sig(e)^(1−p),
/// T_c > 0, 0 < p ≤ 1: on σ = 0 the error obeys the predefined-time stable system
/// ė = −(1/(p·T_c))·exp(|e|^p)·sig(e)^(1−p) of Sánchez-Torres, Gómez-Gutiérrez, López &
/// Loukianov, "A class of predefined-time stable dynamical systems", IMA J. Math. Control Inf.
/// 35 (2018) (the form as that paper is cited; its text was not reachable here, see
/// `docs/equations.md#predefined-time-surface`), whose settling time is derived in closed form:
/// with w = |e|^p, dw/dt = −exp(w)/T_c, so exp(−w) grows at the rate 1/T_c and e reaches 0 at
/// T(e_0) = T_c·(1 − exp(−|e_0|^p)) < T_c for every e_0 (`settling_time(e0)`).
/// An algebraic function of (e, ė), so its sampled form is its value at the samples; no state.
/// Like the terminal surface it is singular at e = 0: Φ'(e) = (1/T_c)·exp(|e|^p)·(1 +
/// ((1 − p)/p)·|e|^(−p)) is unbounded for p < 1 (for p = 1, Φ jumps by 2/T_c at e = 0).
/// Φ overflows to ±inf once exp(|e|^p) does (|e|^p beyond about 709 in double, 88 in float),
/// as the gain of every predefined-time system grows without bound with |e|. OpenSMC 2.0.0's
/// "predefined-time" surface is a different one, ė + c(t)·e with a time-varying
/// c(t) = (π/(2T_c))/cos(πt/(2T_c)) (a prescribed-time gain, not an algebraic function of the
/// state), not adopted.
/// Models ErrorSurface.
template <Signal V>
class PredefinedTimeSurface {
 public:
  /// The signal: one channel per row.
  using signal_type = V;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<V>;
  /// T_c, p.
  using Gains = PredefinedTimeSurfaceGains<scalar_type>;
  /// Stateless: the state is empty.
  struct State {
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// Precondition: T_c finite and > 0, p in (0, 1] (else std::invalid_argument naming the
  /// parameter).
  PredefinedTimeSurface(scalar_type tc, scalar_type p) : PredefinedTimeSurface(Gains{tc, p}) {}
  /// Precondition: `g.check()`.
  explicit PredefinedTimeSurface(const Gains& g) : g_(g) { enforce(g_.check()); }
  /// The check the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(scalar_type tc, scalar_type p) noexcept {
    return Gains{tc, p}.check();
  }

  /// Φ(e) = (1/(p·T_c))·exp(|e|^p)·sig(e)^(1−p), channel by channel (subnormal e flushed).
  [[nodiscard]] V reaching(const V& e) const noexcept {
    return map_channels(e, [this](scalar_type x) noexcept {
      const scalar_type a = std::fabs(flush_subnormal(x));
      return std::exp(std::pow(a, g_.p)) * sig(x, scalar_type{1} - g_.p) / (g_.p * g_.tc);
    });
  }
  /// σ = ė + Φ(e), channel by channel.
  [[nodiscard]] V sigma(const V& e, const V& edot) const noexcept {
    return V(edot + reaching(e));
  }
  /// The settling time of ė = −Φ(e) from e_0 (the motion on σ = 0): T_c·(1 − exp(−|e_0|^p)),
  /// channel by channel; < T_c for every finite e_0 (it rounds to T_c once exp(−|e_0|^p) is
  /// below half an ulp of 1, |e_0|^p > 37 in double, 17 in float).
  [[nodiscard]] V settling_time(const V& e0) const noexcept {
    return map_channels(e0, [this](scalar_type x) noexcept {
      return g_.tc * -std::expm1(-std::pow(std::fabs(x), g_.p));
    });
  }
  /// Stateless: nothing to advance.
  void advance(const V&, scalar_type) noexcept {}
  /// Stateless: nothing to reset.
  void reset() noexcept {}
  /// The gains now.
  [[nodiscard]] Gains gains() const noexcept { return g_; }
  /// Replaces the gains when `g.check()` passes and returns its status; otherwise changes
  /// nothing.
  ConfigStatus set_gains(const Gains& g) noexcept {
    const ConfigStatus status = g.check();
    if (status.ok()) g_ = g;
    return status;
  }
  /// Stateless: the snapshot is empty.
  [[nodiscard]] State state() const noexcept { return {}; }
  /// Stateless: nothing to put back.
  void set_state(const State&) noexcept {}

 private:
  Gains g_;
};

}  // namespace hosm
