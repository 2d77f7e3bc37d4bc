// The conformance template (tests/support/conformance.hpp) run over every law, observer,
// filter and differentiator of hosm, in float and double, on a scalar and on a 3-channel
// Eigen vector. Each component enters through a case (valid gains, other valid gains, bad
// gains and the parameter they name, and how to build it from its Gains).
//
// Four type lists, chosen at compile time, instead of skipping at run time:
//  - LAWS: the control laws (ControlLaw), scalar and vector: every property, including the
//    SampledController one (NaN σ never gives a non-finite u; the controller's state round trip);
//  - ESTIMATORS: observer, filters, differentiator, scalar and vector: every property except
//    the SampledController one, which does not apply (they are not ControlLaws, a
//    SampledController runs laws; they reach one inside DisturbanceCompensation, a LAWS case;
//    static_assert below);
//  - SCALAR_LAWS: OutputFeedback, whose law runs on a scalar measured output y only
//    (`requires std::floating_point<signal_type>`): every property on float and double, and no
//    vector-channel property (it has no vector form).
//  - STATE_FEEDBACK_LAWS: DiscreteLQR, whose signal is the plant's full state (an N-vector,
//    here N = 3), and HierarchicalSMC on the overhead crane's 4-state (the list's vector only
//    gives it its scalar): every property on the vector signals, and no channel property (their
//    channels are coupled).
#include "support/conformance.hpp"

#include <hosm/hosm.hpp>
#include <hosm/surfaces/linear_surface.hpp>
#include <hosm/surfaces/reference.hpp>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <Eigen/Core>

#include <cmath>
#include <tuple>

namespace {
using namespace hosm;

template <class V>
using S_ = scalar_of<V>;
using hosm::test::conformance::bad_on_channel_2;
using hosm::test::conformance::per_channel;

// ---- laws --------------------------------------------------------------------------------

template <class V>
struct LinearCase {
  using S = S_<V>;
  using type = Linear<V>;
  static typename type::Gains gains() { return {S(10)}; }
  static typename type::Gains other_gains() { return {S(4)}; }
  static typename type::Gains bad_gains() { return {S(-1)}; }
  static constexpr const char* bad_parameter = "k";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(10), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {bad_on_channel_2<V>(S(10), S(-1))}; }
  static type make(const typename type::Gains& g) { return type(g); }
};

template <class V>
struct ContinuousFirstOrderCase {
  using S = S_<V>;
  using type = ContinuousFirstOrder<V>;
  static typename type::Gains gains() { return {S(2)}; }
  static typename type::Gains other_gains() { return {S(3)}; }
  static typename type::Gains bad_gains() { return {S(0)}; }
  static constexpr const char* bad_parameter = "rho";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(2), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {bad_on_channel_2<V>(S(2), S(0))}; }
  static type make(const typename type::Gains& g) { return type(g); }
};

template <class V>
struct BoundaryLayerCase {
  using S = S_<V>;
  using type = BoundaryLayer<V, SigmoidLayer>;
  static typename type::Gains gains() { return {S(2), S(0.1)}; }
  static typename type::Gains other_gains() { return {S(3), S(0.05)}; }
  static typename type::Gains bad_gains() { return {S(2), std::numeric_limits<S>::quiet_NaN()}; }
  static constexpr const char* bad_parameter = "epsilon";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(2), i), per_channel<V>(S(0.1), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {S(2), bad_on_channel_2<V>(S(0.1), std::numeric_limits<S>::quiet_NaN())}; }
  static type make(const typename type::Gains& g) { return type(g); }
};

/// The known disturbance of IdealFiniteTime, channel by channel: f = 0.1·σ + 0.3·sin t.
struct KnownDisturbance {
  template <class V, class S>
  V operator()(const V& sigma, S t) const noexcept {
    return V(S(0.1) * sigma + constant_signal<V>(S(0.3) * std::sin(t)));
  }
};

template <class V>
struct IdealFiniteTimeCase {
  using S = S_<V>;
  using type = IdealFiniteTime<V, KnownDisturbance>;
  static typename type::Gains gains() { return {S(2)}; }
  static typename type::Gains other_gains() { return {S(5)}; }
  static typename type::Gains bad_gains() { return {-std::numeric_limits<S>::infinity()}; }
  static constexpr const char* bad_parameter = "rho";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(2), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {bad_on_channel_2<V>(S(2), -std::numeric_limits<S>::infinity())}; }
  static type make(const typename type::Gains& g) { return type(g, KnownDisturbance{}); }
};

template <class V>
struct FirstOrderSMCCase {
  using S = S_<V>;
  using type = FirstOrderSMC<V>;
  static typename type::Gains gains() { return {S(1.5)}; }
  static typename type::Gains other_gains() { return {S(2.5)}; }
  static typename type::Gains bad_gains() { return {S(-2)}; }
  static constexpr const char* bad_parameter = "rho";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(1.5), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {bad_on_channel_2<V>(S(1.5), S(-2))}; }
  static type make(const typename type::Gains& g) { return type(g); }
};

/// FirstOrderSMC with the one-step disturbance estimate: the variant with a state.
template <class V>
struct ImplicitFirstOrderSMCCase {
  using S = S_<V>;
  using type = FirstOrderSMC<V, ImplicitEulerWithDisturbanceEstimate>;
  static typename type::Gains gains() { return {S(1.5)}; }
  static typename type::Gains other_gains() { return {S(0.5)}; }
  static typename type::Gains bad_gains() { return {std::numeric_limits<S>::quiet_NaN()}; }
  static constexpr const char* bad_parameter = "rho";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(1.5), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {bad_on_channel_2<V>(S(1.5), std::numeric_limits<S>::quiet_NaN())}; }
  static type make(const typename type::Gains& g) { return type(g); }
};

template <class V>
struct SmoothPICase {
  using S = S_<V>;
  using type = SmoothPI<V>;
  static typename type::Gains gains() { return {S(0.5), S(5)}; }
  static typename type::Gains other_gains() { return {S(0.8), S(3)}; }
  static typename type::Gains bad_gains() { return {S(0.5), S(-1)}; }
  static constexpr const char* bad_parameter = "alpha0";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(0.5), i), per_channel<V>(S(5), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {S(0.5), bad_on_channel_2<V>(S(5), S(-1))}; }
  static type make(const typename type::Gains& g) { return type(g); }
};

template <class V>
struct SuperTwistingCase {
  using S = S_<V>;
  using type = SuperTwisting<V>;
  static typename type::Gains gains() { return {S(1.05), S(1.4)}; }
  static typename type::Gains other_gains() { return {S(2), S(1)}; }
  static typename type::Gains bad_gains() { return {S(0), S(1.4)}; }
  static constexpr const char* bad_parameter = "rho1";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(1.05), i), per_channel<V>(S(1.4), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {bad_on_channel_2<V>(S(1.05), S(0)), S(1.4)}; }
  static type make(const typename type::Gains& g) { return type(g); }
};

template <class V>
struct GeneralizedSuperTwistingCase {
  using S = S_<V>;
  using type = GeneralizedSuperTwisting<V>;
  static typename type::Gains gains() { return {S(1.5), S(2), S(1), S(0.5)}; }
  static typename type::Gains other_gains() { return {S(2), S(1.5), S(1), S(0.2)}; }
  static typename type::Gains bad_gains() { return {S(1.5), S(2), S(1), S(-0.5)}; }
  static constexpr const char* bad_parameter = "mu2";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(1.5), i), per_channel<V>(S(2), i), per_channel<V>(S(1), i), per_channel<V>(S(0.5), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {S(1.5), S(2), S(1), bad_on_channel_2<V>(S(0.5), S(-0.5))}; }
  static type make(const typename type::Gains& g) { return type(g); }
};

template <class V>
struct ImplicitSuperTwistingCase {
  using S = S_<V>;
  using type = ImplicitSuperTwisting<V, NoIntegralClamp, ImplicitEulerWithDisturbanceEstimate>;
  static typename type::Gains gains() { return {S(1.05), S(1.4)}; }
  static typename type::Gains other_gains() { return {S(1.5), S(3)}; }
  static typename type::Gains bad_gains() { return {S(1.05), S(0)}; }
  static constexpr const char* bad_parameter = "rho0";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(1.05), i), per_channel<V>(S(1.4), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {S(1.05), bad_on_channel_2<V>(S(1.4), S(0))}; }
  static type make(const typename type::Gains& g) { return type(g); }
};

template <class V>
struct AdaptiveSuperTwistingCase {
  using S = S_<V>;
  using type = AdaptiveSuperTwisting<V>;
  static typename type::Gains gains() {
    return {S(20), S(2), S(1), S(1), S(0.05), S(0.1), S(2), S(50), S(1)};
  }
  static typename type::Gains other_gains() {
    return {S(10), S(2), S(0.5), S(2), S(0.02), S(0.1), S(2), S(40), S(2)};
  }
  static typename type::Gains bad_gains() {
    auto g = gains();
    g.alpha0 = S(60);  // above alpha_max
    return g;
  }
  static constexpr const char* bad_parameter = "alpha0";
  static typename type::Gains channel_gains(int i) {
    const auto c = [i](double v) { return per_channel<V>(S(v), i); };
    return {c(20), c(2), c(1), c(1), c(0.05), c(0.1), c(2), c(50), c(1)};
  }
  static typename type::Gains bad_channel_2_gains() {
    auto g = gains();
    g.alpha0 = bad_on_channel_2<V>(S(1), S(60));  // above alpha_max on channel 2
    return g;
  }
  static type make(const typename type::Gains& g) { return type(g); }
};

template <class V>
using Differentiator1 = LevantDifferentiator<V, 1>;

template <class V>
struct TwistingCase {
  using S = S_<V>;
  using type = Twisting<V>;
  static typename type::Gains gains() { return {S(3), S(1)}; }
  static typename type::Gains other_gains() { return {S(4), S(2)}; }
  static typename type::Gains bad_gains() { return {S(1), S(2)}; }  // r1 ≤ r2
  static constexpr const char* bad_parameter = "r1";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(3), i), per_channel<V>(S(1), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {bad_on_channel_2<V>(S(3), S(0.5)), S(1)}; }
  static type make(const typename type::Gains& g) {
    return type(g, Differentiator1<V>(S(20)));
  }
};

template <class V>
struct ContinuousTwistingCase {
  using S = S_<V>;
  using type = ContinuousTwisting<V>;
  static typename type::Gains gains() { return type::for_lipschitz(S(1)); }
  static typename type::Gains other_gains() { return type::for_lipschitz(S(2)); }
  static typename type::Gains bad_gains() {
    auto g = gains();
    g.k3 = g.k4;  // k3 must exceed k4
    return g;
  }
  static constexpr const char* bad_parameter = "k3";
  static typename type::Gains channel_gains(int i) {
    return type::for_lipschitz(per_channel<V>(S(1), i));  // channel i's gains from its own L
  }
  static typename type::Gains bad_channel_2_gains() {
    const auto one = ContinuousTwisting<S>::for_lipschitz(S(1));
    auto g = gains();
    g.k3 = bad_on_channel_2<V>(one.k3, one.k4);  // k3 = k4 on channel 2 only
    return g;
  }
  static type make(const typename type::Gains& g) { return type(g, Differentiator1<V>(S(20))); }
};

// Levant's arbitrary-order laws, r = 3, σ̇ and σ̈ from a second-order differentiator.
template <class V>
struct NestedHOSMCase {
  using S = S_<V>;
  using type = NestedHOSM<V, 3>;
  static typename type::Gains gains() { return {S(5), {S(1), S(2)}}; }
  static typename type::Gains other_gains() { return {S(8), {S(1.5), S(3)}}; }
  static typename type::Gains bad_gains() { return {S(5), {S(1), S(-2)}}; }
  static constexpr const char* bad_parameter = "beta2";
  static type make(const typename type::Gains& g) {
    return type(g, LevantDifferentiator<V, 2>(S(20)));
  }
};

template <class V>
struct QuasiContinuousHOSMCase {
  using S = S_<V>;
  using type = QuasiContinuousHOSM<V, 3>;
  static typename type::Gains gains() { return {S(5), {S(1), S(2)}}; }
  static typename type::Gains other_gains() { return {S(8), {S(1.5), S(3)}}; }
  static typename type::Gains bad_gains() { return {S(0), {S(1), S(2)}}; }
  static constexpr const char* bad_parameter = "alpha";
  static type make(const typename type::Gains& g) {
    return type(g, LevantDifferentiator<V, 2>(S(20)));
  }
};

template <class V>
struct IntegratedTwistingCase {
  using S = S_<V>;
  using type = Integrated<Twisting<V>>;
  static typename type::Gains gains() { return {TwistingCase<V>::gains()}; }
  static typename type::Gains other_gains() { return {TwistingCase<V>::other_gains()}; }
  static typename type::Gains bad_gains() { return {TwistingCase<V>::bad_gains()}; }
  static constexpr const char* bad_parameter = "r1";
  static typename type::Gains channel_gains(int i) { return {TwistingCase<V>::channel_gains(i)}; }
  static typename type::Gains bad_channel_2_gains() { return {TwistingCase<V>::bad_channel_2_gains()}; }
  static type make(const typename type::Gains& g) { return type(TwistingCase<V>::make(g.law)); }
};

template <class V>
struct DeadbandedCase {
  using S = S_<V>;
  using type = Deadbanded<SmoothPI<V>>;
  static typename type::Gains gains() { return {SmoothPICase<V>::gains(), S(0.02)}; }
  static typename type::Gains other_gains() { return {SmoothPICase<V>::other_gains(), S(0.05)}; }
  static typename type::Gains bad_gains() { return {SmoothPICase<V>::gains(), S(-0.1)}; }
  static constexpr const char* bad_parameter = "width";
  static typename type::Gains channel_gains(int i) { return {SmoothPICase<V>::channel_gains(i), per_channel<V>(S(0.02), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {SmoothPICase<V>::gains(), bad_on_channel_2<V>(S(0.02), S(-0.1))}; }
  static type make(const typename type::Gains& g) {
    return type(SmoothPICase<V>::make(g.term), typename type::deadband_type(g.width));
  }
};

// ---- observer, filters, differentiator -----------------------------------------------------

template <class V>
struct SuperTwistingObserverCase {
  using S = S_<V>;
  using type = SuperTwistingObserver<V>;
  static typename type::Gains gains() { return {S(3), S(4)}; }
  static typename type::Gains other_gains() { return {S(2), S(6)}; }
  static typename type::Gains bad_gains() { return {S(-3), S(4)}; }
  static constexpr const char* bad_parameter = "rho1";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(3), i), per_channel<V>(S(4), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {bad_on_channel_2<V>(S(3), S(-3)), S(4)}; }
  static type make(const typename type::Gains& g) {
    type o(g);
    o.set_convergence_rule({S(0.05), 5});  // the monitor's counters are part of the state
    return o;
  }
};

template <class V>
struct SuperTwistingFilterCase {
  using S = S_<V>;
  using type = SuperTwistingFilter<V>;
  static typename type::Gains gains() { return {S(1.5), S(2)}; }
  static typename type::Gains other_gains() { return {S(3), S(6)}; }
  static typename type::Gains bad_gains() { return {S(1.5), S(0)}; }
  static constexpr const char* bad_parameter = "lambda0";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(1.5), i), per_channel<V>(S(2), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {S(1.5), bad_on_channel_2<V>(S(2), S(0))}; }
  static type make(const typename type::Gains& g) {
    type f(g);
    f.set_convergence_rule({S(0.05), 5});
    return f;
  }
};

template <class V>
struct NonlinearManifoldFilterCase {
  using S = S_<V>;
  using type = NonlinearManifoldFilter<V>;
  static typename type::Gains gains() { return {S(0.2), S(10), S(5)}; }
  static typename type::Gains other_gains() { return {S(0.5), S(8), S(6)}; }
  static typename type::Gains bad_gains() { return {S(-0.2), S(10), S(5)}; }
  static constexpr const char* bad_parameter = "manifold_gain";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(0.2), i), per_channel<V>(S(10), i), per_channel<V>(S(5), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {bad_on_channel_2<V>(S(0.2), S(-0.2)), S(10), S(5)}; }
  static type make(const typename type::Gains& g) {
    type f(g);
    f.set_convergence_rule({S(0.05), 5});
    return f;
  }
};

template <class V>
struct FilterCascadeCase {
  using type = PaperFilterCascade<V>;
  static typename type::Gains gains() {
    return {SuperTwistingFilterCase<V>::gains(), NonlinearManifoldFilterCase<V>::gains()};
  }
  static typename type::Gains other_gains() {
    return {SuperTwistingFilterCase<V>::other_gains(), NonlinearManifoldFilterCase<V>::other_gains()};
  }
  static typename type::Gains bad_gains() {
    return {SuperTwistingFilterCase<V>::gains(), NonlinearManifoldFilterCase<V>::bad_gains()};
  }
  static constexpr const char* bad_parameter = "manifold_gain";
  static typename type::Gains channel_gains(int i) { return {SuperTwistingFilterCase<V>::channel_gains(i), NonlinearManifoldFilterCase<V>::channel_gains(i)}; }
  static typename type::Gains bad_channel_2_gains() { return {SuperTwistingFilterCase<V>::gains(), NonlinearManifoldFilterCase<V>::bad_channel_2_gains()}; }
  static type make(const typename type::Gains& g) {
    return type(SuperTwistingFilterCase<V>::make(g.first),
                NonlinearManifoldFilterCase<V>::make(g.second));
  }
};

template <class V>
struct LevantDifferentiatorCase {
  using S = S_<V>;
  using type = LevantDifferentiator<V, 2>;
  static typename type::Gains gains() { return {S(2), type::standard_lambdas()}; }
  static typename type::Gains other_gains() {
    auto g = gains();
    g.lipschitz = S(5);
    g.lambdas[1] = S(2.5);
    return g;
  }
  static typename type::Gains bad_gains() {
    auto g = gains();
    g.lambdas[2] = S(0);
    return g;
  }
  static constexpr const char* bad_parameter = "lambda";
  static typename type::Gains channel_gains(int i) {
    auto g = gains();
    g.lipschitz = per_channel<V>(S(2), i);
    g.lambdas[1] = per_channel<V>(LevantDifferentiator<S, 2>::standard_lambdas()[1], i);
    return g;
  }
  static typename type::Gains bad_channel_2_gains() {
    auto g = gains();
    g.lambdas[2] = bad_on_channel_2<V>(LevantDifferentiator<S, 2>::standard_lambdas()[2], S(0));
    return g;
  }
  static type make(const typename type::Gains& g) {
    type d(g);
    d.set_convergence_rule({S(0.01), 5});
    return d;
  }
};

// The linear observers (observers/linear_observer.hpp): the Q-filter DOB, the ESO and the HGO.
template <class V>
struct LinearDisturbanceObserverCase {
  using S = S_<V>;
  using type = LinearDisturbanceObserver<V>;
  static typename type::Gains gains() { return {S(30)}; }
  static typename type::Gains other_gains() { return {S(60)}; }
  static typename type::Gains bad_gains() { return {S(-30)}; }
  static constexpr const char* bad_parameter = "bandwidth";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(30), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {bad_on_channel_2<V>(S(30), S(-30))}; }
  static type make(const typename type::Gains& g) { return type(g); }
};

template <class V>
struct ExtendedStateObserverCase {
  using S = S_<V>;
  using type = ExtendedStateObserver<V>;
  static typename type::Gains gains() { return {S(40)}; }
  static typename type::Gains other_gains() { return {S(25)}; }
  static typename type::Gains bad_gains() { return {S(0)}; }
  static constexpr const char* bad_parameter = "bandwidth";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(40), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {bad_on_channel_2<V>(S(40), S(0))}; }
  static type make(const typename type::Gains& g) { return type(g); }
};

template <class V>
struct HighGainObserverCase {
  using S = S_<V>;
  using type = HighGainObserver<V>;
  static typename type::Gains gains() { return {{S(3), S(2)}, S(0.02)}; }
  static typename type::Gains other_gains() { return {{S(2), S(1)}, S(0.05)}; }
  static typename type::Gains bad_gains() { return {{S(3), S(2)}, S(-0.02)}; }
  static constexpr const char* bad_parameter = "epsilon";
  static typename type::Gains channel_gains(int i) { return {{per_channel<V>(S(3), i), per_channel<V>(S(2), i)}, per_channel<V>(S(0.02), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {{S(3), S(2)}, bad_on_channel_2<V>(S(0.02), S(-0.02))}; }
  static type make(const typename type::Gains& g) { return type(g); }
};

// ---- composites ------------------------------------------------------------------------

template <class V>
struct DisturbanceCompensationCase {
  using type = DisturbanceCompensation<SuperTwistingObserver<V>, PaperFilterCascade<V>>;
  static typename type::Gains gains() {
    return {SuperTwistingObserverCase<V>::gains(), FilterCascadeCase<V>::gains()};
  }
  static typename type::Gains other_gains() {
    return {SuperTwistingObserverCase<V>::other_gains(), FilterCascadeCase<V>::other_gains()};
  }
  static typename type::Gains bad_gains() {
    return {SuperTwistingObserverCase<V>::gains(), FilterCascadeCase<V>::bad_gains()};
  }
  static constexpr const char* bad_parameter = "manifold_gain";
  static typename type::Gains channel_gains(int i) { return {SuperTwistingObserverCase<V>::channel_gains(i), FilterCascadeCase<V>::channel_gains(i)}; }
  static typename type::Gains bad_channel_2_gains() { return {SuperTwistingObserverCase<V>::gains(), FilterCascadeCase<V>::bad_channel_2_gains()}; }
  static type make(const typename type::Gains& g) {
    return type(SuperTwistingObserverCase<V>::make(g.observer), FilterCascadeCase<V>::make(g.filter));
  }
};

/// The sum of eq. (14): Linear + SmoothPI + DisturbanceCompensation.
template <class V>
struct Eq14SumCase {
  using type = decltype(paper::eq14_law<V>());
  static typename type::Gains gains() {
    return {{LinearCase<V>::gains(), SmoothPICase<V>::gains(), DisturbanceCompensationCase<V>::gains()}};
  }
  static typename type::Gains other_gains() {
    return {{LinearCase<V>::other_gains(), SmoothPICase<V>::other_gains(),
             DisturbanceCompensationCase<V>::other_gains()}};
  }
  static typename type::Gains bad_gains() {  // the last term bad: every term checked first
    return {{LinearCase<V>::gains(), SmoothPICase<V>::gains(), DisturbanceCompensationCase<V>::bad_gains()}};
  }
  static constexpr const char* bad_parameter = "manifold_gain";
  static typename type::Gains channel_gains(int i) { return {{LinearCase<V>::channel_gains(i), SmoothPICase<V>::channel_gains(i), DisturbanceCompensationCase<V>::channel_gains(i)}}; }
  static typename type::Gains bad_channel_2_gains() { return {{LinearCase<V>::gains(), SmoothPICase<V>::gains(), DisturbanceCompensationCase<V>::bad_channel_2_gains()}}; }
  static type make(const typename type::Gains& g) {
    return sum(LinearCase<V>::make(std::get<0>(g.terms)), SmoothPICase<V>::make(std::get<1>(g.terms)),
               DisturbanceCompensationCase<V>::make(std::get<2>(g.terms)));
  }
};

/// The sum of eq. (18) (a Deadbanded term) with super-twisting instead of the observer: a sum
/// whose middle term is bad.
template <class V>
struct DeadbandedSumCase {
  using type = decltype(Linear<V>(S_<V>(1)) + Deadbanded{SmoothPI<V>(S_<V>(1), S_<V>(1)), Deadband<S_<V>>(S_<V>(0))} +
                        SuperTwisting<V>(S_<V>(1), S_<V>(1)));
  static typename type::Gains gains() {
    return {{LinearCase<V>::gains(), DeadbandedCase<V>::gains(), SuperTwistingCase<V>::gains()}};
  }
  static typename type::Gains other_gains() {
    return {{LinearCase<V>::other_gains(), DeadbandedCase<V>::other_gains(),
             SuperTwistingCase<V>::other_gains()}};
  }
  static typename type::Gains bad_gains() {
    return {{LinearCase<V>::gains(), DeadbandedCase<V>::bad_gains(), SuperTwistingCase<V>::gains()}};
  }
  static constexpr const char* bad_parameter = "width";
  static typename type::Gains channel_gains(int i) { return {{LinearCase<V>::channel_gains(i), DeadbandedCase<V>::channel_gains(i), SuperTwistingCase<V>::channel_gains(i)}}; }
  static typename type::Gains bad_channel_2_gains() { return {{LinearCase<V>::gains(), DeadbandedCase<V>::bad_channel_2_gains(), SuperTwistingCase<V>::gains()}}; }
  static type make(const typename type::Gains& g) {
    return sum(LinearCase<V>::make(std::get<0>(g.terms)), DeadbandedCase<V>::make(std::get<1>(g.terms)),
               SuperTwistingCase<V>::make(std::get<2>(g.terms)));
  }
};

/// with_input_gain around the eq. (14) sum; b a scalar, or diagonal (one gain per channel,
/// the same on every channel so that a channel equals the scalar case).
template <class V>
struct InputGainCase {
  using S = S_<V>;
  using type = InputGain<typename Eq14SumCase<V>::type, V>;
  static V b(S value) {
    V out = zero_signal<V>();
    for (int i = 0; i < channels_of<V>; ++i) channel(out, i) = value;
    return out;
  }
  static typename type::Gains gains() { return {Eq14SumCase<V>::gains(), b(S(2))}; }
  static typename type::Gains other_gains() { return {Eq14SumCase<V>::other_gains(), b(S(0.5))}; }
  static typename type::Gains bad_gains() {
    V zero_b = b(S(2));
    channel(zero_b, 0) = S(0);
    return {Eq14SumCase<V>::gains(), zero_b};
  }
  static constexpr const char* bad_parameter = "b";
  static typename type::Gains channel_gains(int i) {
    return {Eq14SumCase<V>::channel_gains(i), b(S(2))};
  }
  static typename type::Gains bad_channel_2_gains() {
    if constexpr (std::floating_point<V>) {
      return bad_gains();
    } else {
      V zero_b = b(S(2));
      zero_b[2] = S(0);
      return {Eq14SumCase<V>::gains(), zero_b};
    }
  }
  static type make(const typename type::Gains& g) {
    return with_input_gain(Eq14SumCase<V>::make(g.law), g.b);
  }
};

/// paper::ObserverCompensation (eq. 11 with the raw estimate).
template <class V>
struct ObserverCompensationCase {
  using type = paper::ObserverCompensation<SuperTwistingObserver<V>>;
  static typename type::Gains gains() { return {SuperTwistingObserverCase<V>::gains()}; }
  static typename type::Gains other_gains() { return {SuperTwistingObserverCase<V>::other_gains()}; }
  static typename type::Gains bad_gains() { return {SuperTwistingObserverCase<V>::bad_gains()}; }
  static constexpr const char* bad_parameter = "rho1";
  static typename type::Gains channel_gains(int i) { return {SuperTwistingObserverCase<V>::channel_gains(i)}; }
  static typename type::Gains bad_channel_2_gains() { return {SuperTwistingObserverCase<V>::bad_channel_2_gains()}; }
  static type make(const typename type::Gains& g) {
    return type(SuperTwistingObserverCase<V>::make(g.observer));
  }
};

/// The PID baseline without anti-windup.
template <class V>
struct PIDCase {
  using S = S_<V>;
  using type = PID<V>;
  static typename type::Gains gains() { return {S(4), S(2), S(0.3), S(10)}; }
  static typename type::Gains other_gains() { return {S(6), S(1), S(0.1), S(20)}; }
  static typename type::Gains bad_gains() { return {S(4), S(-2), S(0.3), S(10)}; }
  static constexpr const char* bad_parameter = "ki";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(4), i), per_channel<V>(S(2), i), per_channel<V>(S(0.3), i), per_channel<V>(S(10), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {S(4), bad_on_channel_2<V>(S(2), S(-2)), S(0.3), S(10)}; }
  static type make(const typename type::Gains& g) {
    return type(g);
  }
};

/// The PID with back-calculation: its integral reads u_applied.
template <class V>
struct PIDBackCalculationCase {
  using S = S_<V>;
  using type = PID<V, BackCalculation<S>>;
  static typename type::Gains gains() { return {S(4), S(2), S(0.3), S(10)}; }
  static typename type::Gains other_gains() { return {S(6), S(1), S(0.1), S(20)}; }
  static typename type::Gains bad_gains() { return {S(4), S(2), S(0.3), S(0)}; }
  static constexpr const char* bad_parameter = "derivative_filter_n";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(4), i), per_channel<V>(S(2), i), per_channel<V>(S(0.3), i), per_channel<V>(S(10), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {S(4), S(2), S(0.3), bad_on_channel_2<V>(S(10), S(0))}; }
  static type make(const typename type::Gains& g) {
    return type(g, BackCalculation<S>{S(0.05)});
  }
};

/// The discrete LQR on a triple integrator (x = (e, ė, ë), one input), Q = I, R = 1, at the
/// conformance period. Its signal is the full state, so it runs on the vector signals only
/// and its channels are coupled (no channel property).
template <class V>
struct DiscreteLQRCase {
  using S = S_<V>;
  static constexpr int n = channels_of<V>;
  using type = DiscreteLQR<S, n, 1>;
  static type design() {
    typename type::state_matrix a = type::state_matrix::Zero();
    for (int i = 0; i + 1 < n; ++i) a(i, i + 1) = S(1);
    typename type::input_matrix b = type::input_matrix::Zero();
    b(n - 1, 0) = S(1);
    return type(a, b, type::state_matrix::Identity(), type::input_weight::Identity(),
                hosm::test::conformance::period<S>);
  }
  static typename type::Gains gains() { return design().gains(); }
  static typename type::Gains other_gains() { return {S(2) * gains().k}; }
  static typename type::Gains bad_gains() {
    auto g = gains();
    g.k(0, 1) = std::numeric_limits<S>::infinity();
    return g;
  }
  static constexpr const char* bad_parameter = "K";
  static type make(const typename type::Gains& g) {
    type c = design();
    enforce(c.set_gains(g));
    return c;
  }
};

/// FixedTimeSMC (Polyakov 2012): stateless, channelwise.
template <class V>
struct FixedTimeSMCCase {
  using S = S_<V>;
  using type = FixedTimeSMC<V>;
  static typename type::Gains gains() { return {S(1), S(1), S(0.5), S(0.5), S(1.5)}; }
  static typename type::Gains other_gains() { return {S(2), S(0.5), S(0), S(0.7), S(2.2)}; }
  static typename type::Gains bad_gains() { return {S(1), S(1), S(0.5), S(1.5), S(1.5)}; }
  static constexpr const char* bad_parameter = "alpha";
  static typename type::Gains channel_gains(int i) { return {per_channel<V>(S(1), i), per_channel<V>(S(1), i), per_channel<V>(S(0.5), i), per_channel<V>(S(0.4), i), per_channel<V>(S(1.5), i)}; }
  static typename type::Gains bad_channel_2_gains() { return {S(1), S(1), S(0.5), bad_on_channel_2<V>(S(0.5), S(1.5)), S(1.5)}; }
  static type make(const typename type::Gains& g) { return type(g); }
};

/// HierarchicalSMC on the overhead crane: a full-state law on the crane's 4-vector whatever
/// the list's vector (only its scalar is taken), channels coupled (no channel property).
template <class V>
struct HierarchicalSMCCase {
  using S = S_<V>;
  using type = HierarchicalSMC<OverheadCrane<S>>;
  static typename type::Gains gains() { return {S(0.5), S(4), S(-1), S(2), S(0.5), S(0.05), S(1)}; }
  static typename type::Gains other_gains() { return {S(1), S(2), S(-0.5), S(1), S(1), S(0.1), S(0)}; }
  static typename type::Gains bad_gains() {
    auto g = gains();
    g.boundary_layer = S(0);
    return g;
  }
  static constexpr const char* bad_parameter = "boundary_layer";
  static type make(const typename type::Gains& g) { return type(OverheadCrane<S>{}, g); }
};

/// OutputFeedback: super-twisting on σ̂ = ė + 5e, ė from a first-order differentiator of y.
template <class S>
struct OutputFeedbackCase {
  static_assert(std::floating_point<S>, "OutputFeedback runs on a scalar measured output");
  using type = OutputFeedback<SuperTwisting<S>, 2, SineReference<S>>;
  static typename type::Gains gains() {
    return {SuperTwistingCase<S>::gains(), {S(20), Differentiator1<S>::standard_lambdas()}};
  }
  static typename type::Gains other_gains() {
    return {SuperTwistingCase<S>::other_gains(), {S(40), Differentiator1<S>::standard_lambdas()}};
  }
  static typename type::Gains bad_gains() {
    return {SuperTwistingCase<S>::gains(), {S(-20), Differentiator1<S>::standard_lambdas()}};
  }
  static constexpr const char* bad_parameter = "lipschitz";
  static type make(const typename type::Gains& g) {
    return output_feedback(LinearSurface<S, 2>({S(5)}),
                           Differentiator1<S>(g.differentiator.lipschitz, g.differentiator.lambdas),
                           SineReference<S>{}, SuperTwistingCase<S>::make(g.law));
  }
};

}  // namespace

namespace conf = hosm::test::conformance;

// The lists (see the file comment). Catch2 forms every Case<Signal> of a list's cases and
// signals. A build may narrow a list (-DHOSM_LAWS='(SmoothPICase)', to iterate on one case).
// The cases whose gains are per channel (one per channel, or one for all) are named once and
// also run the per-channel properties (check_per_channel_gains, check_bad_gain_on_channel_2) on
// the vector signals. Not among them: NestedHOSM, QuasiContinuousHOSM (one set of β, α for
// every channel: out of the per-channel scope) and the scalar-only and state-feedback lists.
#define HOSM_PER_CHANNEL_LAW_CASES                                                           \
  LinearCase, ContinuousFirstOrderCase, BoundaryLayerCase, IdealFiniteTimeCase,             \
      FirstOrderSMCCase, ImplicitFirstOrderSMCCase, SmoothPICase, SuperTwistingCase,         \
      GeneralizedSuperTwistingCase, ImplicitSuperTwistingCase, AdaptiveSuperTwistingCase,    \
      TwistingCase, ContinuousTwistingCase, IntegratedTwistingCase, DeadbandedCase,          \
      DisturbanceCompensationCase, Eq14SumCase, DeadbandedSumCase, InputGainCase,            \
      ObserverCompensationCase, PIDCase, PIDBackCalculationCase, FixedTimeSMCCase
#define HOSM_ESTIMATOR_CASES                                                                 \
  SuperTwistingObserverCase, SuperTwistingFilterCase, NonlinearManifoldFilterCase,           \
      FilterCascadeCase, LevantDifferentiatorCase, LinearDisturbanceObserverCase,            \
      ExtendedStateObserverCase, HighGainObserverCase
#ifndef HOSM_LAWS
#define HOSM_LAWS (HOSM_PER_CHANNEL_LAW_CASES, NestedHOSMCase, QuasiContinuousHOSMCase)
#endif
#ifndef HOSM_ESTIMATORS
#define HOSM_ESTIMATORS (HOSM_ESTIMATOR_CASES)
#endif
#ifndef HOSM_SCALAR_LAWS
#define HOSM_SCALAR_LAWS (OutputFeedbackCase)
#endif
#ifndef HOSM_STATE_FEEDBACK_LAWS
#define HOSM_STATE_FEEDBACK_LAWS (DiscreteLQRCase, HierarchicalSMCCase)
#endif
#ifndef HOSM_PER_CHANNEL
#define HOSM_PER_CHANNEL (HOSM_PER_CHANNEL_LAW_CASES, HOSM_ESTIMATOR_CASES)
#endif
#define HOSM_SIGNALS (float, double, Eigen::Vector3f, Eigen::Vector3d)
#define HOSM_VECTORS (Eigen::Vector3f, Eigen::Vector3d)
#define HOSM_SCALARS (float, double)

// One property over every list it applies to.
#define HOSM_CONFORMANCE(name, check)                                                          \
  TEMPLATE_PRODUCT_TEST_CASE("conformance laws: " name, "[conformance]", HOSM_LAWS,            \
                             HOSM_SIGNALS) {                                                   \
    conf::check<TestType>();                                                                   \
  }                                                                                            \
  TEMPLATE_PRODUCT_TEST_CASE("conformance estimators: " name, "[conformance]",                \
                             HOSM_ESTIMATORS, HOSM_SIGNALS) {                                  \
    conf::check<TestType>();                                                                   \
  }                                                                                            \
  TEMPLATE_PRODUCT_TEST_CASE("conformance scalar laws: " name, "[conformance]",               \
                             HOSM_SCALAR_LAWS, HOSM_SCALARS) {                                 \
    conf::check<TestType>();                                                                   \
  }                                                                                            \
  TEMPLATE_PRODUCT_TEST_CASE("conformance state-feedback laws: " name, "[conformance]",        \
                             HOSM_STATE_FEEDBACK_LAWS, HOSM_VECTORS) {                         \
    conf::check<TestType>();                                                                   \
  }

HOSM_CONFORMANCE("Gains and State API", check_api)
HOSM_CONFORMANCE("valid gains construct and bad gains are rejected naming the parameter",
                 check_gains_validation)
HOSM_CONFORMANCE("reset gives the initial outputs again", check_reset)
HOSM_CONFORMANCE("two identical runs are bit-identical", check_determinism)
HOSM_CONFORMANCE("set_gains with bad gains changes nothing", check_bad_gains_change_nothing)
HOSM_CONFORMANCE("set_gains with good gains keeps the states", check_good_gains_keep_state)
HOSM_CONFORMANCE("state and set_state continue bit for bit", check_state_round_trip)

// Vector signals only: a scalar has one channel, nothing to compare.
TEMPLATE_PRODUCT_TEST_CASE("conformance laws: vector channels equal independent scalar runs",
                           "[conformance]", HOSM_LAWS, HOSM_VECTORS) {
  conf::check_channels_independent<TestType>();
}
TEMPLATE_PRODUCT_TEST_CASE("conformance estimators: vector channels equal independent scalar runs",
                           "[conformance]", HOSM_ESTIMATORS, HOSM_VECTORS) {
  conf::check_channels_independent<TestType>();
}

// Per-channel gains, vector signals: channel i with gains g_i is the scalar component with g_i;
// a bad gain on channel 2 only is rejected naming channel 2 and changes nothing.
TEMPLATE_PRODUCT_TEST_CASE("conformance: per-channel gains give channel by channel the scalar "
                           "component with those gains",
                           "[conformance][per_channel]", HOSM_PER_CHANNEL, HOSM_VECTORS) {
  conf::check_per_channel_gains<TestType>();
}
TEMPLATE_PRODUCT_TEST_CASE("conformance: a bad gain on channel 2 only is rejected naming channel 2 "
                           "and changes nothing",
                           "[conformance][per_channel]", HOSM_PER_CHANNEL, HOSM_VECTORS) {
  conf::check_bad_gain_on_channel_2<TestType>();
}

// Control laws only: a SampledController runs a ControlLaw.
TEMPLATE_PRODUCT_TEST_CASE("conformance laws: through SampledController NaN sigma never gives a "
                           "non-finite u and its state round trip continues bit for bit",
                           "[conformance]", HOSM_LAWS, HOSM_SIGNALS) {
  conf::check_sampled_controller<TestType>();
}
TEMPLATE_PRODUCT_TEST_CASE("conformance scalar laws: through SampledController NaN sigma never "
                           "gives a non-finite u and its state round trip continues bit for bit",
                           "[conformance]", HOSM_SCALAR_LAWS, HOSM_SCALARS) {
  conf::check_sampled_controller<TestType>();
}
TEMPLATE_PRODUCT_TEST_CASE("conformance state-feedback laws: through SampledController NaN sigma "
                           "never gives a non-finite u and its state round trip continues bit for "
                           "bit",
                           "[conformance]", HOSM_STATE_FEEDBACK_LAWS, HOSM_VECTORS) {
  conf::check_sampled_controller<TestType>();
}
// The estimators are not control laws (so not run by a SampledController directly): they
// meet NaN σ inside DisturbanceCompensation, which the laws' list runs above.
TEMPLATE_PRODUCT_TEST_CASE("conformance estimators: not ControlLaws (reach a SampledController "
                           "through DisturbanceCompensation)",
                           "[conformance]", HOSM_ESTIMATORS, HOSM_SIGNALS) {
  STATIC_REQUIRE_FALSE(ControlLaw<typename TestType::type>);
}
