#pragma once
/// @file
/// The deadband of eq. (18): the σ that one term of a law sees is zeroed inside |σ| ≤ δ.
/// Equations: `docs/equations.md#deadband` (of `docs/equations.md#eq-18`).

#include "hosm/core/concepts.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/core/gain.hpp"
#include "hosm/core/hot_path.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"
#include "hosm/core/tuning.hpp"

#include <cmath>
#include <concepts>
#include <utility>

namespace hosm {

/// σ_db = 0 when |σ| ≤ width, else σ_db = σ, channel by channel (`docs/equations.md#deadband`, eq. 18
/// [choice]: a hard deadband, not a shifted one). The paper uses width = 2.5·10⁻⁶.
/// Precondition: width finite and ≥ 0 (0 is the identity). `W` is a scalar S (one width for
/// every channel of any signal of S) or `ChannelGains<V>` (one width per channel of V).
template <GainType W>
class Deadband {
 public:
  /// The type of the width: a scalar, or one per channel.
  using width_type = W;

  /// Precondition: width finite and ≥ 0 (else std::invalid_argument).
  explicit Deadband(W width) : width_(width) { enforce(check(width)); }
  /// The check of `width` that the constructor enforces, without throwing (for try_make).
  [[nodiscard]] static ConfigStatus check(const W& width) noexcept {
    return config::non_negative("Deadband", "width", width);
  }

  /// σ_db: 0 on the channels with |σ| ≤ width, σ on the others.
  template <Signal V>
  [[nodiscard]] V operator()(const V& sigma) const noexcept {
    if constexpr (std::floating_point<W>) {
      const auto w = static_cast<scalar_of<V>>(width_);
      return map_channels(sigma,
                          [w](auto x) noexcept { return std::fabs(x) <= w ? decltype(x){0} : x; });
    } else {
      static_assert(std::same_as<V, typename W::signal_type>,
                    "per-channel widths are for the signal they were given for");
      return generate_channels<V>([this, &sigma](int i) noexcept {
        const scalar_of<V> x = channel(sigma, i);
        return std::fabs(x) <= width_[i] ? scalar_of<V>{0} : x;
      });
    }
  }

  /// Channel i of σ_db from that channel's σ_i: 0 when |σ_i| ≤ the width of channel i.
  template <std::floating_point S>
  [[nodiscard]] S channel_value(S x, int i) const noexcept {
    S w;
    if constexpr (std::floating_point<W>) {
      (void)i;
      w = static_cast<S>(width_);
    } else {
      w = width_[i];
    }
    return std::fabs(x) <= w ? S{0} : x;
  }

  /// δ, the half-width, in the units of σ (one per channel for per-channel widths).
  [[nodiscard]] W width() const noexcept { return width_; }

 private:
  W width_;
};

/// Deduces the scalar type from the width.
template <std::floating_point S>
Deadband(S) -> Deadband<S>;

/// A control-law term that sees σ through a deadband: `Deadbanded{SmoothPI{0.01, 1.0},
/// Deadband{2.5e-6}}` is the u1 of eq. (18). Only this term sees σ_db; the other terms of
/// the sum, and the disturbance observer, still see σ. Models ControlLaw.
template <ControlLaw Term>
class Deadbanded {
 public:
  /// The term's signal type.
  using signal_type = typename Term::signal_type;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<signal_type>;

  /// The deadband's type: its width one per channel, or one for all, for a vector term.
  using deadband_type = Deadband<Gain<signal_type>>;

  /// The gains: the term's and the deadband's half-width δ.
  struct Gains {
    /// The term's gains.
    typename Term::Gains term;
    /// δ, the deadband's half-width, finite and ≥ 0 (Deadband's `width`): one per channel, or
    /// one for all.
    Gain<signal_type> width;
    /// The term's check, then δ's; the error names the first bad parameter.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::first_error(term.check(), deadband_type::check(width));
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The state: the term's (the deadband has none).
  struct State {
    /// The term's state.
    typename Term::State term;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// `term` sees σ through `deadband`.
  Deadbanded(Term term, deadband_type deadband) : term_(std::move(term)), deadband_(deadband) {}
  /// A vector term behind one width for every channel.
  template <std::floating_point S>
    requires(!std::floating_point<signal_type> && std::same_as<S, scalar_type>)
  Deadbanded(Term term, Deadband<S> deadband)
      : term_(std::move(term)), deadband_(Gain<signal_type>(deadband.width())) {}

  /// The term's output for σ_db.
  [[nodiscard]] HOSM_HOT_PATH signal_type output(const Sample<signal_type>& s) {
    return term_.output(shaped(s));
  }
  /// Advances the term with σ_db (and the total applied control).
  HOSM_HOT_PATH void advance(const Sample<signal_type>& s, const signal_type& u_applied) {
    term_.advance(shaped(s), u_applied);
  }
  /// Channel i of `output` (ChannelwiseLaw, when the term is): the term's kernel on σ_db,i.
  [[nodiscard]] scalar_type output_channel(const Sample<scalar_type>& s, int i)
    requires LawKernel<Term, scalar_type>
  {
    return term_.output_channel(shaped_channel(s, i), i);
  }
  /// Channel i of `advance` (ChannelwiseLaw): the term's kernel on σ_db,i.
  void advance_channel(const Sample<scalar_type>& s, scalar_type u_applied, int i)
    requires LawKernel<Term, scalar_type>
  {
    term_.advance_channel(shaped_channel(s, i), u_applied, i);
  }

  /// Resets the term.
  void reset() { term_.reset(); }

  /// The wrapped term.
  [[nodiscard]] const Term& term() const noexcept { return term_; }
  /// The deadband.
  [[nodiscard]] const deadband_type& deadband() const noexcept { return deadband_; }

  /// The term's gains and δ now.
  [[nodiscard]] Gains gains() const noexcept
    requires Tunable<Term>
  {
    return {term_.gains(), deadband_.width()};
  }
  /// Replaces the term's gains and δ when `g.check()` passes (both checked before either
  /// changes) and returns its status; otherwise changes nothing. The term's state is kept.
  ConfigStatus set_gains(const Gains& g) noexcept
    requires Tunable<Term>
  {
    const ConfigStatus status = g.check();
    if (status.ok()) {
      (void)term_.set_gains(g.term);
      deadband_ = deadband_type(g.width);
    }
    return status;
  }
  /// A snapshot of the term's state.
  [[nodiscard]] State state() const noexcept
    requires Restorable<Term>
  {
    return {term_.state()};
  }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept
    requires Restorable<Term>
  {
    term_.set_state(s.term);
  }

 private:
  template <class W>
  [[nodiscard]] Sample<W> shaped(const Sample<W>& s) const noexcept {
    return {s.index, s.time, deadband_(s.sigma), s.period};
  }

  [[nodiscard]] Sample<scalar_type> shaped_channel(const Sample<scalar_type>& s,
                                                  int i) const noexcept {
    return {s.index, s.time, deadband_.channel_value(s.sigma, i), s.period};
  }

  Term term_;
  deadband_type deadband_;
};

/// Deduces the term type.
template <class Term, class W>
Deadbanded(Term, Deadband<W>) -> Deadbanded<Term>;

}  // namespace hosm
