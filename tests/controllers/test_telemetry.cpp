// Reaching components by type (`law.get<T>()`, core/parts.hpp), the plain telemetry()
// structs, and make_loop<Integ>(plant, controller, actuator, substeps).
#include <hosm/hosm.hpp>

#include "../support/update.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <Eigen/Core>

#include <cmath>

namespace {
template <class S>
bool same_bits(S a, S b) {
  // Values and sign bits (NaN == NaN here): a bit-for-bit copy of a telemetry field.
  return (a == b && std::signbit(a) == std::signbit(b)) || (std::isnan(a) && std::isnan(b));
}
}  // namespace

TEMPLATE_TEST_CASE("law.get<T>() reaches the one component of type T, as term<I>() does",
                   "[telemetry]", float, double, Eigen::Vector3d) {
  using V = TestType;
  using S = hosm::scalar_of<V>;
  auto c = hosm::paper::eq14<V>(S(1e-3));
  for (int k = 0; k < 20; ++k) {
    const V sigma = hosm::constant_signal<V>(S(0.3) - S(0.01) * S(k));
    (void)hosm::test::update(c, sigma);
  }
  const auto& law = c.law();
  using Observer = hosm::SuperTwistingObserver<V>;
  using Filter = hosm::PaperFilterCascade<V>;
  using Comp = hosm::paper::PaperCompensation<V>;
  CHECK(&law.template get<Observer>() == &law.template term<2>().observer());
  CHECK(&law.template get<Filter>() == &law.template term<2>().filter());
  CHECK(&law.template get<Comp>() == &law.template term<2>());
  CHECK(&law.template get<hosm::SmoothPI<V>>() == &law.template term<1>());
  CHECK(&law.template get<hosm::Linear<V>>() == &law.template term<0>());
  STATIC_REQUIRE(hosm::count_parts<Observer, hosm::paper::Eq14Law<V>> == 1);
  STATIC_REQUIRE(hosm::count_parts<hosm::SuperTwisting<V>, hosm::paper::Eq14Law<V>> == 0);

  // Telemetry structs: plain copies of the same values.
  const auto ot = law.template get<Observer>().telemetry();
  const auto& o = law.template get<Observer>();
  CHECK(ot.estimate == o.estimate());
  CHECK(ot.sigma_hat == o.sigma_hat());
  CHECK(ot.error == o.error());
  CHECK(ot.integral == o.integral());
  // The filter cascade's: each stage's values, and its convergence monitor the worse of the
  // two stages' (the paper's eq. 14 has no rule set, so neither has converged).
  const auto& f = law.template get<Filter>();
  const auto ft = f.telemetry();
  CHECK(ft.first.z3 == f.first().state().z3);
  CHECK(ft.first.integral == f.first().state().integral);
  CHECK(ft.second.z1 == f.second().state().z1);
  CHECK(ft.second.manifold == f.second().state().manifold);
  CHECK_FALSE(ft.convergence.converged());
  CHECK(ft.convergence.measure ==
        hosm::worse_of(ft.first.convergence, ft.second.convergence).measure);
  CHECK_FALSE(ot.convergence.converged());
  const auto ct = law.template get<Comp>().telemetry();
  CHECK(ct.estimate == law.template term<2>().estimate());
  CHECK(ct.smooth_estimate == law.template term<2>().smooth_estimate());
  const auto st = c.telemetry();
  CHECK(st.sample_index == 20);
  CHECK(st.status == hosm::SampleStatus::ok);
  CHECK(st.fault_count == 0);
  CHECK(st.held_output == c.held_output());
}

TEST_CASE("get<T>() through with_input_gain, and an ambiguous T counted twice", "[telemetry]") {
  auto c = hosm::with_input_gain(hosm::paper::eq14<double>(1e-3), 2.0);
  const auto& law = c.law();
  CHECK(&law.get<hosm::SuperTwistingObserver<double>>() ==
        &law.law().term<2>().observer());
  (void)c.compute(0.25).u;
  CHECK(law.telemetry().virtual_control == law.virtual_control());
  // Two Linear terms: get<Linear<double>>() would not compile (static_assert in find_part).
  const auto twice = hosm::Linear<double>{1.0} + hosm::Linear<double>{2.0};
  STATIC_REQUIRE(hosm::count_parts<hosm::Linear<double>, decltype(twice)> == 2);
  CHECK(twice.term<1>().gain() == 2.0);
}

TEMPLATE_TEST_CASE("make_loop<RK4>(plant, controller, actuator, substeps) is the loop with "
                   "every template argument spelled out",
                   "[telemetry][sim]", float, double) {
  using S = TestType;
  const S T = S(1e-3);
  using Plant = hosm::SlidingVariablePlant<S>;
  auto easy = hosm::make_loop<hosm::RK4>(Plant{S(1)}, hosm::paper::eq18<S>(T),
                                         hosm::SecondOrderLag<S>{}, 10);
  hosm::SampledDataLoop<Plant, decltype(hosm::paper::eq18<S>(T)), hosm::SecondOrderLag<S>,
                        hosm::RK4>
      spelled(Plant{S(1)}, hosm::paper::eq18<S>(T), hosm::SecondOrderLag<S>{}, 10);
  STATIC_REQUIRE(std::same_as<decltype(easy), decltype(spelled)>);
  easy.run(S(0.5));
  spelled.run(S(0.5));
  CHECK(same_bits(easy.plant_state(), spelled.plant_state()));
  auto ideal = hosm::make_loop(Plant{S(1)}, hosm::paper::eq19<S>(T), 10);
  STATIC_REQUIRE(std::same_as<typename decltype(ideal)::integrator_type, hosm::ExplicitEuler>);
  ideal.run(S(0.1));
  CHECK(ideal.sample_index() == 100);
}

TEMPLATE_TEST_CASE("A vector law accepts scalar literal gains: Linear{10.0} + SmoothPI<Vector3>",
                   "[telemetry][widen]", float, double) {
  using S = TestType;
  using V = Eigen::Matrix<S, 3, 1>;
  auto easy = hosm::Linear{S(10)} + hosm::SmoothPI<V>{S(0.05), S(5)} + hosm::SuperTwisting{S(1.05), S(1.4)};
  auto spelled = hosm::Linear<V>{S(10)} + hosm::SmoothPI<V>{S(0.05), S(5)} +
                 hosm::SuperTwisting<V>{S(1.05), S(1.4)};
  STATIC_REQUIRE(std::same_as<decltype(easy), decltype(spelled)>);
  auto a = hosm::sampled(easy, S(1e-3));
  auto b = hosm::sampled(spelled, S(1e-3));
  // σ read at run time: with a constant channel, GCC at -O3 folded cbrt(−0.2) (correctly
  // rounded, MPFR) into one of the two inlined updates and called libm's cbrtf (1 ulp off) in
  // the other, so on aarch64 the float integrals drifted 1 ulp apart by sample 32 although
  // both controllers are one type running one code.
  volatile S run_time_constant = S(-0.2);
  for (int k = 0; k < 50; ++k) {
    const V sigma(S(0.5) - S(0.01) * S(k), S(run_time_constant), S(0.01) * S(k));
    const auto ua_result = a.compute(sigma);
    const V ua = ua_result.u;
    const auto ub_result = b.compute(sigma);
    const V ub = ub_result.u;
    CHECK(ua == ub);
    a.commit(ua_result, ua);
    b.commit(ub_result, ub);
  }
  CHECK(a.law().template term<0>().gain() == S(10));
}
