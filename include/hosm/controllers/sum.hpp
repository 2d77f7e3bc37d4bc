#pragma once
/// @file
/// Composition of control laws: the terms of eqs. (11), (14), (18), (19) added at compile time.
/// Equations: `docs/equations.md#eq-11`, `docs/equations.md#eq-14`, `docs/equations.md#eq-18`,
/// `docs/equations.md#eq-19`.

#include "hosm/core/hot_path.hpp"
#include "hosm/core/concepts.hpp"
#include "hosm/core/parts.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"
#include "hosm/core/tuning.hpp"

#include <concepts>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

namespace hosm {

/// u = Σ_i term_i.output(sample), the terms evaluated and added left to right; `advance`
/// hands every term the same sample and the same applied total control, in order. All terms
/// must share one signal type. A `LawSum` is itself a ControlLaw, so sums nest; `a + b + c`
/// flattens into one `LawSum<A, B, C>`. The tuple is resolved at compile time: no virtual
/// call, no allocation, no indirection.
///
/// Protocol (why a sum works for an observer term): the observer inside
/// `DisturbanceCompensation` must see the control that was really applied, which is the
/// total of all terms (after any saturation), not its own share. `advance(sample, u_applied)`
/// gives every term that total.
template <ControlLaw First, ControlLaw... Rest>
  requires(std::same_as<typename First::signal_type, typename Rest::signal_type> && ...)
class LawSum {
 public:
  /// The signal type shared by every term.
  using signal_type = typename First::signal_type;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<signal_type>;
  /// The number of terms.
  static constexpr std::size_t size = 1 + sizeof...(Rest);

  /// The gains of every term, in order: `std::get<I>(g.terms)` is term I's.
  struct Gains {
    /// The terms' gains.
    std::tuple<typename First::Gains, typename Rest::Gains...> terms;
    /// Every term's check, in order; the first failure.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return std::apply([](const auto&... g) { return config::first_error(g.check()...); },
                        terms);
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The states of every term, in order: `std::get<I>(st.terms)` is term I's.
  struct State {
    /// The terms' states.
    std::tuple<typename First::State, typename Rest::State...> terms;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// The terms, added left to right.
  explicit LawSum(First first, Rest... rest) : terms_(std::move(first), std::move(rest)...) {}
  /// The terms, from a tuple (how `+` flattens nested sums).
  explicit LawSum(std::tuple<First, Rest...> terms) : terms_(std::move(terms)) {}

  /// True when every term has a channel kernel (ChannelwiseLaw): for a vector signal the
  /// sum then runs channel by channel, every term's kernel for channel 0, then channel 1, …
  /// (one pass over the channels rather than one per term; the same arithmetic, so the same
  /// result bit for bit, since the channels are independent).
  static constexpr bool channelwise = (ChannelwiseLaw<First> && ... && ChannelwiseLaw<Rest>);

  /// u_k = Σ_i term_i.output(s), left to right.
  [[nodiscard]] HOSM_HOT_PATH signal_type output(const Sample<signal_type>& s) {
    if constexpr (channelwise && !std::floating_point<signal_type>) {
      return fused_output(s);
    } else {
      return output_terms(s, std::index_sequence_for<Rest...>{});
    }
  }

  /// Advances every term, in order, with the same sample and the same total applied control.
  HOSM_HOT_PATH void advance(const Sample<signal_type>& s, const signal_type& u_applied) {
    if constexpr (channelwise && !std::floating_point<signal_type>) {
      for_each_channel<signal_type>(
          [&](int i) { advance_channel(channel_sample(s, i), channel(u_applied, i), i); });
    } else {
      advance_terms(s, u_applied, std::index_sequence_for<First, Rest...>{});
    }
  }

  /// Channel i of `output` (a ChannelwiseLaw when every term is): the terms' kernels added
  /// left to right.
  [[nodiscard]] scalar_type output_channel(const Sample<scalar_type>& s, int i)
    requires channelwise
  {
    return output_channel_terms(s, i, std::index_sequence_for<Rest...>{});
  }
  /// Channel i of `advance`: every term's kernel, in order, with the same applied u_i.
  void advance_channel(const Sample<scalar_type>& s, scalar_type u_applied, int i)
    requires channelwise
  {
    advance_channel_terms(s, u_applied, i, std::index_sequence_for<First, Rest...>{});
  }

  /// Resets every term.
  void reset() {
    std::apply([](auto&... term) { (term.reset(), ...); }, terms_);
  }

  /// Term I, read-only (for its states).
  template <std::size_t I>
  [[nodiscard]] const auto& term() const noexcept {
    return std::get<I>(terms_);
  }
  /// Every term, read-only.
  [[nodiscard]] const std::tuple<First, Rest...>& terms() const noexcept { return terms_; }

  /// Every term's gains now.
  [[nodiscard]] Gains gains() const noexcept
    requires(Tunable<First> && ... && Tunable<Rest>)
  {
    return {std::apply([](const auto&... t) { return std::make_tuple(t.gains()...); }, terms_)};
  }
  /// Replaces every term's gains when `g.check()` passes (every term checked before any
  /// changes) and returns its status; otherwise changes nothing. Every state is kept.
  ConfigStatus set_gains(const Gains& g) noexcept
    requires(Tunable<First> && ... && Tunable<Rest>)
  {
    const ConfigStatus status = g.check();
    if (status.ok()) set_each(g.terms, std::index_sequence_for<First, Rest...>{});
    return status;
  }
  /// A snapshot of every term's state.
  [[nodiscard]] State state() const noexcept
    requires(Restorable<First> && ... && Restorable<Rest>)
  {
    return {std::apply([](const auto&... t) { return std::make_tuple(t.state()...); }, terms_)};
  }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept
    requires(Restorable<First> && ... && Restorable<Rest>)
  {
    restore_each(s.terms, std::index_sequence_for<First, Rest...>{});
  }

  /// The one component of type T anywhere inside the sum (a term, or a part of a term such
  /// as the observer of DisturbanceCompensation): `law.get<SuperTwistingObserver<double>>()`.
  /// A compile error when T occurs nowhere or more than once (use `term<I>()` then).
  template <class T>
  [[nodiscard]] const T& get() const noexcept {
    return find_part<T>(*this);
  }
  /// The terms, for `get<T>()` (Composite).
  [[nodiscard]] auto parts() const noexcept {
    return std::apply([](const auto&... t) { return std::tie(t...); }, terms_);
  }

 private:
  // The per-sample passes over the terms, left to right: index sequences rather than
  // std::apply, whose forwarding functions GCC -O2 keeps out of line once they hold an
  // inlined law (core/hot_path.hpp).
  template <std::size_t... I>
  [[nodiscard]] HOSM_HOT_PATH signal_type output_terms(const Sample<signal_type>& s,
                                                       std::index_sequence<I...>) {
    signal_type u = std::get<0>(terms_).output(s);
    ((u += std::get<I + 1>(terms_).output(s)), ...);
    return u;
  }
  template <std::size_t... I>
  HOSM_HOT_PATH void advance_terms(const Sample<signal_type>& s, const signal_type& u_applied,
                                   std::index_sequence<I...>) {
    (std::get<I>(terms_).advance(s, u_applied), ...);
  }
  template <std::size_t... I>
  [[nodiscard]] scalar_type output_channel_terms(const Sample<scalar_type>& s, int i,
                                                               std::index_sequence<I...>) {
    scalar_type u = std::get<0>(terms_).output_channel(s, i);
    ((u += std::get<I + 1>(terms_).output_channel(s, i)), ...);
    return u;
  }
  template <std::size_t... I>
  void advance_channel_terms(const Sample<scalar_type>& s, scalar_type u_applied,
                                           int i, std::index_sequence<I...>) {
    (std::get<I>(terms_).advance_channel(s, u_applied, i), ...);
  }

  /// The fused pass over the channels (one named result: built in place).
  [[nodiscard]] signal_type fused_output(const Sample<signal_type>& s) {
    signal_type u;
    for_each_channel<signal_type>(
        [&](int i) { channel(u, i) = output_channel(channel_sample(s, i), i); });
    return u;
  }

  template <class G, std::size_t... I>
  void set_each(const G& g, std::index_sequence<I...>) noexcept {
    ((void)std::get<I>(terms_).set_gains(std::get<I>(g)), ...);
  }
  template <class St, std::size_t... I>
  void restore_each(const St& s, std::index_sequence<I...>) noexcept {
    (std::get<I>(terms_).set_state(std::get<I>(s)), ...);
  }

  std::tuple<First, Rest...> terms_;
};

namespace detail {
template <class T>
struct is_law_sum : std::false_type {};
template <class... Ts>
struct is_law_sum<LawSum<Ts...>> : std::true_type {};

template <class L>
auto as_tuple(L&& law) {
  if constexpr (is_law_sum<std::remove_cvref_t<L>>::value) {
    return law.terms();
  } else {
    return std::tuple<std::remove_cvref_t<L>>(std::forward<L>(law));
  }
}

template <class... Ts>
auto sum_from_tuple(std::tuple<Ts...> t) {
  return LawSum<Ts...>(std::move(t));
}
}  // namespace detail

/// `sum(a, b, c)`: the law a + b + c, nested sums flattened.
template <ControlLaw... Laws>
[[nodiscard]] auto sum(Laws... laws) {
  return detail::sum_from_tuple(std::tuple_cat(detail::as_tuple(std::move(laws))...));
}

/// `a + b`: the same as `sum(a, b)`, for laws with one signal type.
template <ControlLaw A, ControlLaw B>
  requires std::same_as<typename A::signal_type, typename B::signal_type>
[[nodiscard]] auto operator+(A a, B b) {
  return sum(std::move(a), std::move(b));
}

}  // namespace hosm
