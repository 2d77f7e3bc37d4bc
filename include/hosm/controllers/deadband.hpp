#pragma once
/// @file
/// The deadband of eq. (18): the σ that one term of a law sees is zeroed inside |σ| ≤ δ.
/// Equations: docs/equations.md#deadband (of docs/equations.md#eq-18).

#include "hosm/core/concepts.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"

#include <cmath>
#include <concepts>
#include <utility>

namespace hosm {

/// σ_db = 0 when |σ| ≤ width, else σ_db = σ, channel by channel (docs/equations.md#deadband, eq. 18
/// [choice]: a hard deadband, not a shifted one). The paper uses width = 2.5·10⁻⁶.
/// Precondition: width finite and ≥ 0 (0 is the identity).
template <std::floating_point S>
class Deadband {
 public:
  using scalar_type = S;

  explicit Deadband(S width) : width_(width) { enforce(check(width)); }
  [[nodiscard]] static ConfigStatus check(S width) noexcept {
    return config::non_negative("Deadband", "width", width);
  }

  template <Signal V>
  [[nodiscard]] V operator()(const V& sigma) const noexcept {
    const auto w = static_cast<scalar_of<V>>(width_);
    return map_channels(sigma, [w](auto x) noexcept { return std::fabs(x) <= w ? decltype(x){0} : x; });
  }

  /// The same on SIMD lanes (a channel kernel's lane value).
  template <LaneType L>
  [[nodiscard]] L operator()(const L& sigma) const noexcept {
    return deadband_lanes(sigma, static_cast<lane_scalar<L>>(width_));
  }
  [[nodiscard]] S width() const noexcept { return width_; }

 private:
  S width_;
};

template <std::floating_point S>
Deadband(S) -> Deadband<S>;

/// A control-law term that sees σ through a deadband: `Deadbanded{SmoothPI{0.01, 1.0},
/// Deadband{2.5e-6}}` is the u1 of eq. (18). Only this term sees σ_db; the other terms of
/// the sum, and the disturbance observer, still see σ. Models ControlLaw.
template <ControlLaw Term>
class Deadbanded {
 public:
  using signal_type = typename Term::signal_type;
  using scalar_type = scalar_of<signal_type>;

  Deadbanded(Term term, Deadband<scalar_type> deadband)
      : term_(std::move(term)), deadband_(deadband) {}

  [[nodiscard]] signal_type output(const Sample<signal_type>& s) {
    return term_.output(shaped(s));
  }
  void advance(const Sample<signal_type>& s, const signal_type& u_applied) {
    term_.advance(shaped(s), u_applied);
  }
  /// Channel i of `output` (ChannelwiseLaw, when the term is): the term's kernel on σ_db,i.
  template <ChannelValue L>
  [[nodiscard]] L output_channel(const Sample<L>& s, int i)
    requires LawKernel<Term, L>
  {
    return term_.output_channel(shaped(s), i);
  }
  template <ChannelValue L>
  void advance_channel(const Sample<L>& s, L u_applied, int i)
    requires LawKernel<Term, L>
  {
    term_.advance_channel(shaped(s), u_applied, i);
  }

  void reset() { term_.reset(); }

  [[nodiscard]] const Term& term() const noexcept { return term_; }
  [[nodiscard]] const Deadband<scalar_type>& deadband() const noexcept { return deadband_; }

 private:
  template <class W>
  [[nodiscard]] Sample<W> shaped(const Sample<W>& s) const noexcept {
    return {s.index, s.time, deadband_(s.sigma), s.period};
  }

  Term term_;
  Deadband<scalar_type> deadband_;
};

template <class Term, class S>
Deadbanded(Term, Deadband<S>) -> Deadbanded<Term>;

}  // namespace hosm
