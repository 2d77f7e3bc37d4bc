#pragma once
/// @file
/// Scalar literal gains inside a vector law: `Linear{10.0} + SmoothPI<Eigen::Vector3d>{0.05, 5.0}`
/// is the law `Linear<Eigen::Vector3d>{10.0} + SmoothPI<Eigen::Vector3d>{0.05, 5.0}`, the
/// scalar term widened to the vector's channels with the same gains on every channel
/// (the paper's m decoupled channels, Section II).
/// Equations: `docs/equations.md#eq-1` (every law acts on each channel independently).

#include "hosm/controllers/linear.hpp"
#include "hosm/controllers/smooth_pi.hpp"
#include "hosm/controllers/sum.hpp"
#include "hosm/controllers/super_twisting.hpp"
#include "hosm/core/concepts.hpp"
#include "hosm/core/signal.hpp"

#include <concepts>
#include <utility>

namespace hosm {

/// `Widening<W, Law>::apply(law)` builds the W-signal law with law's gains, for a scalar law
/// (in its initial state: widening happens when a law is composed). Specialised for the
/// stateless term Linear and the integral terms SmoothPI and SuperTwisting (without a clamp).
template <Signal W, class Law>
struct Widening;

/// Linear{k} widened: the same rate k on every channel of W.
template <Signal W, std::floating_point S>
  requires std::same_as<scalar_of<W>, S>
struct Widening<W, Linear<S>> {
  /// Linear<W> with law's gain k.
  [[nodiscard]] static Linear<W> apply(const Linear<S>& law) { return Linear<W>(law.gain()); }
};
/// SmoothPI{α1, α0} widened: the same gains on every channel of W, integrals at 0.
template <Signal W, std::floating_point S>
  requires std::same_as<scalar_of<W>, S>
struct Widening<W, SmoothPI<S>> {
  /// SmoothPI<W> with law's α1, α0.
  [[nodiscard]] static SmoothPI<W> apply(const SmoothPI<S>& law) {
    return SmoothPI<W>(law.alpha1(), law.alpha0());
  }
};
/// SuperTwisting{ρ1, ρ0} widened: the same gains on every channel of W, integrals at 0.
template <Signal W, std::floating_point S>
  requires std::same_as<scalar_of<W>, S>
struct Widening<W, SuperTwisting<S>> {
  /// SuperTwisting<W> with law's ρ1, ρ0.
  [[nodiscard]] static SuperTwisting<W> apply(const SuperTwisting<S>& law) {
    return SuperTwisting<W>(law.rho1(), law.rho0());
  }
};

/// Law (a scalar law) can be widened to the signal W.
template <class Law, class W>
concept WidenableTo = Signal<W> && requires(const Law& law) { Widening<W, Law>::apply(law); };

/// `widen<W>(law)`: the law on W with the same gains on every channel.
template <Signal W, class Law>
  requires WidenableTo<Law, W>
[[nodiscard]] auto widen(const Law& law) {
  return Widening<W, Law>::apply(law);
}

/// `scalar_term + vector_law`: the scalar term widened to the vector law's signal.
template <ControlLaw A, ControlLaw B>
  requires(std::floating_point<typename A::signal_type> &&
           !std::floating_point<typename B::signal_type> &&
           WidenableTo<A, typename B::signal_type>)
[[nodiscard]] auto operator+(A a, B b) {
  return sum(widen<typename B::signal_type>(a), std::move(b));
}
/// `vector_law + scalar_term`: the same, on the right.
template <ControlLaw A, ControlLaw B>
  requires(!std::floating_point<typename A::signal_type> &&
           std::floating_point<typename B::signal_type> &&
           WidenableTo<B, typename A::signal_type>)
[[nodiscard]] auto operator+(A a, B b) {
  return sum(std::move(a), widen<typename A::signal_type>(b));
}

}  // namespace hosm
