#pragma once
// The conformance template: the properties that every law, observer, filter and
// differentiator of hosm must have, written once and run over a type list of all of them
// (tests/controllers/test_conformance.cpp). A component enters the list through a *case*, a
// class template on the signal V (a scalar or a fixed-size Eigen vector):
//
//   template <class V> struct SmoothPICase {
//     using type = SmoothPI<V>;                                  // the component
//     static typename type::Gains gains();                       // valid gains
//     static typename type::Gains other_gains();                 // other valid gains
//     static typename type::Gains bad_gains();                   // one parameter bad
//     static constexpr const char* bad_parameter = "alpha0";     // ... named so
//     static type make(const typename type::Gains& g);           // the component with g
//   };
//
// The properties (one function each below):
//   valid gains construct, bad gains are rejected by check(), by the constructor and by
//   set_gains() with a message naming the parameter; reset() gives back the initial
//   outputs; a vector component is its channels run as independent scalar components, bit
//   for bit; two identical runs are bit-identical; set_gains(bad) changes nothing (gains,
//   state, later outputs); set_gains(good) keeps every state (bumpless) and the new gains
//   take effect; state()/set_state() continues bit for bit, into a fresh component and into
//   one with another history; and, for a control law, a NaN/±Inf σ through a
//   SampledController never gives a non-finite u, and its own state round trip (mid-fault)
//   continues bit for bit.
//
// Per-channel gains (the cases whose gains are one per channel, or one for all): each such
// case also has
//     static typename type::Gains channel_gains(int i);   // distinct gains per channel
//     static typename type::Gains bad_channel_2_gains();  // bad_parameter bad on channel 2 only
// written with per_channel<V>(value, i) and bad_on_channel_2<V>(good, bad) below: for a
// vector V, channel j's gains are the scalar case's channel_gains(j); for a scalar V,
// channel_gains(i) are the gains of the scalar component that stands for channel i.
//
// The component is driven open loop by deterministic signals that cross zero on every
// channel: a law gets σ_k and is advanced with its own output, an observer gets σ_k and an
// applied u_k, a filter (or differentiator) gets the input x_k = σ_k.

#include <hosm/controllers/sampled_controller.hpp>
#include <hosm/core/concepts.hpp>
#include <hosm/core/config_error.hpp>
#include <hosm/core/gain.hpp>
#include <hosm/core/sample.hpp>
#include <hosm/core/signal.hpp>
#include <hosm/core/tuning.hpp>

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_exception.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace hosm::test::conformance {

/// Case<V> → Case<W>: the same component on another signal (a channel of V, say).
template <class C, class W>
struct rebind;
template <template <class> class Case, class V, class W>
struct rebind<Case<V>, W> {
  using type = Case<W>;
};
template <class C, class W>
using rebind_t = typename rebind<C, W>::type;

/// The signal type of a case's component.
template <class C>
using signal_of = typename C::type::signal_type;

/// The sample period of every run.
template <class S>
inline constexpr S period = S(1e-3);

/// Samples in a run, and the sample where it is interrupted (gains changed, state taken).
inline constexpr int samples = 240;
inline constexpr int checkpoint = 120;

/// Channel i of the test signal at sample k: decaying, crossing zero, channel-dependent.
/// `history` selects another sequence (for "a component with another history").
template <class S>
S channel_signal(int k, int i, int history = 0) {
  const double t = 1e-3 * k;
  const double a = 0.6 + 0.25 * i + 0.5 * history;
  const double w = 9.0 * (1 + i) + 4.0 * history;
  return static_cast<S>(a * std::exp(-0.8 * t) * std::sin(w * t + 0.4 * i + 0.3) +
                        0.05 * std::cos(53.0 * t + i) + 0.01 * (i - 1));
}
/// Channel i of the applied control fed to an observer at sample k.
template <class S>
S channel_input(int k, int i, int history = 0) {
  const double t = 1e-3 * k;
  return static_cast<S>((0.8 + 0.1 * history) * std::cos((5.0 + i) * t) - 0.2 * i);
}

template <class V>
V signal_at(int k, int history = 0) {
  V v = zero_signal<V>();
  for (int i = 0; i < channels_of<V>; ++i) channel(v, i) = channel_signal<scalar_of<V>>(k, i, history);
  return v;
}
template <class V>
V input_at(int k, int history = 0) {
  V v = zero_signal<V>();
  for (int i = 0; i < channels_of<V>; ++i) channel(v, i) = channel_input<scalar_of<V>>(k, i, history);
  return v;
}

/// Bitwise equality of two signals (+0 and −0 differ, NaN equals the same NaN).
template <class V>
bool bits_equal(const V& a, const V& b) {
  for (int i = 0; i < channels_of<V>; ++i) {
    const auto x = channel(a, i);
    const auto y = channel(b, i);
    if (std::memcmp(&x, &y, sizeof x) != 0) return false;
  }
  return true;
}
template <class V>
bool bits_equal(const std::vector<V>& a, const std::vector<V>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (!bits_equal(a[k], b[k])) return false;
  return true;
}

/// One sample of a component, whatever its role; returns its output of that sample.
template <class Comp, class V = typename Comp::signal_type>
V step(Comp& c, int k, const V& x, const V& u) {
  using S = scalar_of<V>;
  const S T = period<S>;
  if constexpr (ControlLaw<Comp>) {
    const Sample<V> s{k, static_cast<S>(k) * T, x, T};
    const V y = c.output(s);
    c.advance(s, y);
    (void)u;
    return y;
  } else if constexpr (DisturbanceObserver<Comp>) {
    const V y = c.estimate(x);
    c.advance(x, u, T);
    return y;
  } else {
    static_assert(Filter<Comp>, "a conformance case is a law, an observer or a filter");
    const V y = c.output();
    c.advance(x, T);
    (void)u;
    return y;
  }
}

/// Samples [from, to) of the test signal of `history`; the outputs.
template <class Comp>
auto run(Comp& c, int from, int to, int history = 0) {
  using V = typename Comp::signal_type;
  std::vector<V> out;
  for (int k = from; k < to; ++k) out.push_back(step(c, k, signal_at<V>(k, history), input_at<V>(k, history)));
  return out;
}

/// The factor of channel i's gains in the per-channel property: 1, 1.5, 2, …
template <class S>
S channel_factor(int i) {
  return static_cast<S>(1.0 + 0.5 * i);
}

/// A gain of a case's channel_gains(i): for a scalar V, value·factor(i) (the scalar component
/// standing for channel i); for a vector V, value·factor(j) on channel j (i unused).
template <class V>
Gain<V> per_channel(scalar_of<V> value, int i) {
  using S = scalar_of<V>;
  if constexpr (std::floating_point<V>) {
    return value * channel_factor<S>(i);
  } else {
    (void)i;
    V v = zero_signal<V>();
    for (int j = 0; j < channels_of<V>; ++j) v[j] = value * channel_factor<S>(j);
    return v;
  }
}

/// A per-channel gain that is `good` on every channel but channel 2, `bad` there.
template <class V>
Gain<V> bad_on_channel_2(scalar_of<V> good, scalar_of<V> bad) {
  static_assert(!std::floating_point<V> && channels_of<V> >= 3, "for vectors of 3 channels or more");
  V v = constant_signal<V>(good);
  v[2] = bad;
  return v;
}

/// The component reaches the checks' API: Gains with check(), gains(), set_gains(), State,
/// state(), set_state() (the concepts of core/tuning.hpp).
template <class Case>
void check_api() {
  using C = typename Case::type;
  STATIC_REQUIRE(Tunable<C>);
  STATIC_REQUIRE(Restorable<C>);
  STATIC_REQUIRE(std::is_aggregate_v<typename C::Gains>);
  STATIC_REQUIRE(std::is_copy_constructible_v<typename C::State>);
  STATIC_REQUIRE(std::is_copy_assignable_v<typename C::State>);
}

/// Valid gains construct and read back; bad gains fail check(), the constructor and
/// set_gains(), each naming the parameter.
template <class Case>
void check_gains_validation() {
  using C = typename Case::type;
  const auto good = Case::gains();
  REQUIRE(good.check().ok());
  REQUIRE(Case::other_gains().check().ok());
  C c = Case::make(good);
  CHECK(c.gains() == good);

  const auto bad = Case::bad_gains();
  const ConfigStatus status = bad.check();
  REQUIRE_FALSE(status.ok());
  REQUIRE(status.parameter != nullptr);
  CHECK(std::string(status.parameter) == Case::bad_parameter);
  const std::string named = std::string("'") + Case::bad_parameter + "'";
  CHECK_THAT(status.message(), Catch::Matchers::ContainsSubstring(named));
  CHECK_THROWS_MATCHES(Case::make(bad), std::invalid_argument,
                       Catch::Matchers::MessageMatches(Catch::Matchers::ContainsSubstring(named)));
  const ConfigStatus rejected = c.set_gains(bad);
  REQUIRE_FALSE(rejected.ok());
  CHECK(std::string(rejected.parameter) == Case::bad_parameter);
}

/// reset() after a run gives the outputs of the first run again, bit for bit.
template <class Case>
void check_reset() {
  auto c = Case::make(Case::gains());
  const auto first = run(c, 0, samples);
  c.reset();
  const auto again = run(c, 0, samples);
  CHECK(bits_equal(first, again));
}

/// Two identical components on the same input give bit-identical outputs and states.
template <class Case>
void check_determinism() {
  auto a = Case::make(Case::gains());
  auto b = Case::make(Case::gains());
  CHECK(bits_equal(run(a, 0, samples), run(b, 0, samples)));
  CHECK(a.state() == b.state());
}

/// Channel i of a vector run's outputs equals, bit for bit, the scalar component
/// `make_scalar(i)` run on channel i's own input (signal and applied control).
template <class V, class Outputs, class MakeScalar>
void check_channels_equal_scalar_runs(const Outputs& outputs, MakeScalar make_scalar) {
  using S = scalar_of<V>;
  for (int i = 0; i < channels_of<V>; ++i) {
    auto one = make_scalar(i);
    bool same = true;
    for (int k = 0; k < samples; ++k) {
      const S y = step(one, k, channel_signal<S>(k, i), channel_input<S>(k, i));
      const S v = channel(outputs[static_cast<std::size_t>(k)], i);
      same = same && std::memcmp(&y, &v, sizeof y) == 0;
    }
    INFO("channel " << i);
    CHECK(same);
  }
}

/// A vector component equals its channels run as independent scalar components, bit for bit
/// (every channel with its own input).
template <class Case>
void check_channels_independent() {
  using V = signal_of<Case>;
  using S = scalar_of<V>;
  static_assert(!std::floating_point<V>, "for vector signals");
  using ScalarCase = rebind_t<Case, S>;
  auto vec = Case::make(Case::gains());
  check_channels_equal_scalar_runs<V>(run(vec, 0, samples),
                                      [](int) { return ScalarCase::make(ScalarCase::gains()); });
}

/// Per-channel gains: a vector component whose channel i has the gains g_i gives, channel by
/// channel, the bits of the scalar component with g_i (g_i = the scalar case's
/// channel_gains(i), distinct for every channel).
template <class Case>
void check_per_channel_gains() {
  using V = signal_of<Case>;
  using S = scalar_of<V>;
  static_assert(!std::floating_point<V>, "for vector signals");
  using ScalarCase = rebind_t<Case, S>;
  REQUIRE(Case::channel_gains(0).check().ok());
  REQUIRE_FALSE(ScalarCase::channel_gains(0) == ScalarCase::channel_gains(2));
  auto vec = Case::make(Case::channel_gains(0));
  CHECK(vec.gains() == Case::channel_gains(0));
  for (int i = 0; i < channels_of<V>; ++i) REQUIRE(ScalarCase::channel_gains(i).check().ok());
  check_channels_equal_scalar_runs<V>(run(vec, 0, samples), [](int i) {
    return ScalarCase::make(ScalarCase::channel_gains(i));
  });
}

/// A bad gain on channel 2 only: check(), the constructor and set_gains() reject it naming the
/// parameter and channel 2, and set_gains changes nothing (gains, state, later outputs).
template <class Case>
void check_bad_gain_on_channel_2() {
  const auto bad = Case::bad_channel_2_gains();
  const ConfigStatus status = bad.check();
  REQUIRE_FALSE(status.ok());
  CHECK(std::string(status.parameter) == Case::bad_parameter);
  CHECK(status.channel == 2);
  const std::string named = std::string("'") + Case::bad_parameter + "' (channel 2)";
  CHECK_THAT(status.message(), Catch::Matchers::ContainsSubstring(named));
  CHECK_THROWS_MATCHES(Case::make(bad), std::invalid_argument,
                       Catch::Matchers::MessageMatches(Catch::Matchers::ContainsSubstring(named)));

  auto c = Case::make(Case::gains());
  auto twin = Case::make(Case::gains());
  (void)run(c, 0, checkpoint);
  (void)run(twin, 0, checkpoint);
  const auto gains_before = c.gains();
  const auto state_before = c.state();
  const ConfigStatus rejected = c.set_gains(bad);
  CHECK_FALSE(rejected.ok());
  CHECK(rejected.channel == 2);
  CHECK(c.gains() == gains_before);
  CHECK(c.state() == state_before);
  CHECK(bits_equal(run(c, checkpoint, samples), run(twin, checkpoint, samples)));
}

/// set_gains(bad) changes nothing: gains, state and every later output are those of a twin
/// that was never asked.
template <class Case>
void check_bad_gains_change_nothing() {
  auto c = Case::make(Case::gains());
  auto twin = Case::make(Case::gains());
  (void)run(c, 0, checkpoint);
  (void)run(twin, 0, checkpoint);
  const auto gains_before = c.gains();
  const auto state_before = c.state();
  const ConfigStatus status = c.set_gains(Case::bad_gains());
  CHECK_FALSE(status.ok());
  CHECK(c.gains() == gains_before);
  CHECK(c.state() == state_before);
  CHECK(bits_equal(run(c, checkpoint, samples), run(twin, checkpoint, samples)));
}

/// set_gains(good) keeps every state (bumpless) and the new gains take effect: the run goes
/// on exactly as a component built with the new gains and given the old state, and differs
/// from the run with the old gains.
template <class Case>
void check_good_gains_keep_state() {
  auto c = Case::make(Case::gains());
  auto unchanged = Case::make(Case::gains());
  (void)run(c, 0, checkpoint);
  (void)run(unchanged, 0, checkpoint);
  const auto state_before = c.state();
  const ConfigStatus status = c.set_gains(Case::other_gains());
  REQUIRE(status.ok());
  CHECK(c.gains() == Case::other_gains());
  CHECK(c.state() == state_before);
  auto rebuilt = Case::make(Case::other_gains());
  rebuilt.set_state(state_before);
  const auto after = run(c, checkpoint, samples);
  CHECK(bits_equal(after, run(rebuilt, checkpoint, samples)));
  CHECK_FALSE(bits_equal(after, run(unchanged, checkpoint, samples)));
}

/// state() at the checkpoint, put into a fresh component and into one with another history,
/// continues bit for bit as the run that was never interrupted.
template <class Case>
void check_state_round_trip() {
  auto c = Case::make(Case::gains());
  (void)run(c, 0, checkpoint);
  const auto snapshot = c.state();
  const auto uninterrupted = run(c, checkpoint, samples);
  const auto end_state = c.state();

  auto fresh = Case::make(Case::gains());
  fresh.set_state(snapshot);
  CHECK(fresh.state() == snapshot);
  CHECK(bits_equal(run(fresh, checkpoint, samples), uninterrupted));
  CHECK(fresh.state() == end_state);

  auto other = Case::make(Case::gains());
  (void)run(other, 0, samples, /*history=*/1);
  other.set_state(snapshot);
  CHECK(bits_equal(run(other, checkpoint, samples), uninterrupted));
  CHECK(other.state() == end_state);
}

/// Through a SampledController: NaN, ±Inf and huge σ on channel 0 never give a non-finite u;
/// gains forward to the law; the controller's state (taken mid-fault) continues bit for bit.
template <class Case>
void check_sampled_controller() {
  using Law = typename Case::type;
  using V = typename Law::signal_type;
  using S = scalar_of<V>;
  static_assert(ControlLaw<Law>);
  const auto sigma_at = [](int k) {
    V x = signal_at<V>(k);
    if (k >= 40 && k < 60) channel(x, 0) = std::numeric_limits<S>::quiet_NaN();
    if (k == 70) channel(x, 0) = std::numeric_limits<S>::infinity();
    if (k == 71) channel(x, 0) = -std::numeric_limits<S>::infinity();
    if (k == 80) channel(x, 0) = std::numeric_limits<S>::max();
    return x;
  };
  // Every sample also checks compute's promise: the state is unchanged by it, and computing
  // twice gives the same result.
  bool compute_changes_nothing = true;
  const auto run_controller = [&](auto& ctrl, int from, int to, bool& finite) {
    std::vector<V> out;
    for (int k = from; k < to; ++k) {
      const V x = sigma_at(k);
      const auto before = ctrl.state();
      const auto first = ctrl.compute(x);
      const auto result = ctrl.compute(x);
      compute_changes_nothing = compute_changes_nothing && ctrl.state() == before &&
                                bits_equal(first.u, result.u) &&
                                first.status == result.status;
      const V u = result.u;
      for (int i = 0; i < channels_of<V>; ++i) finite = finite && std::isfinite(channel(u, i));
      ctrl.commit(result, u);
      out.push_back(u);
    }
    return out;
  };
  auto ctrl = sampled(Case::make(Case::gains()), period<S>);
  CHECK(ctrl.gains() == Case::gains());
  CHECK_FALSE(ctrl.set_gains(Case::bad_gains()).ok());
  CHECK(ctrl.gains() == Case::gains());

  bool finite = true;
  (void)run_controller(ctrl, 0, 50, finite);  // stops inside the NaN burst
  CHECK(ctrl.fault_count() > 0);
  const auto snapshot = ctrl.state();
  const auto uninterrupted = run_controller(ctrl, 50, samples, finite);
  CHECK(finite);

  auto restored = sampled(Case::make(Case::gains()), period<S>);
  restored.set_state(snapshot);
  CHECK(restored.sample_index() == 50);
  bool restored_finite = true;
  CHECK(bits_equal(run_controller(restored, 50, samples, restored_finite), uninterrupted));
  CHECK(restored.state() == ctrl.state());
  CHECK(compute_changes_nothing);

  REQUIRE(ctrl.set_gains(Case::other_gains()).ok());
  CHECK(ctrl.law().gains() == Case::other_gains());
}

}  // namespace hosm::test::conformance
