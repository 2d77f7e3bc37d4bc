// Tests of include/hosm/sim/sampled_data_loop.hpp: the zero-order-hold loop of the paper's
// Section VII (controller once per sample, u held over N sub-steps of the plant).

#include <hosm/actuators/lag_cascade.hpp>
#include <hosm/controllers/sampled_controller.hpp>
#include <hosm/core/concepts.hpp>
#include <hosm/paper/laws.hpp>
#include <hosm/plants/linear_plant.hpp>
#include <hosm/plants/sliding_variable_plant.hpp>
#include <hosm/core/explicit_euler.hpp>
#include <hosm/sim/rk4.hpp>
#include <hosm/sim/sampled_data_loop.hpp>

#include "../support/approx.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_exception.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::MessageMatches;
using hosm::test::close_to;

namespace {

/// What a test law saw: how often each phase ran, and the samples it was given.
struct LawLog {
  std::int64_t outputs = 0;
  std::int64_t advances = 0;
  std::int64_t resets = 0;
  std::vector<std::int64_t> indices;
  std::vector<double> times;
  std::vector<double> sigmas;
};

/// The discrete linear law u_k = −K·σ_k (stateless), logging every call when given a log.
/// Models ControlLaw.
template <class S>
struct ProportionalLaw {
  using signal_type = S;
  S gain;
  LawLog* log = nullptr;

  S output(const hosm::Sample<S>& s) {
    if (log != nullptr) {
      ++log->outputs;
      log->indices.push_back(s.index);
      log->times.push_back(static_cast<double>(s.time));
      log->sigmas.push_back(static_cast<double>(s.sigma));
    }
    return -gain * s.sigma;
  }
  void advance(const hosm::Sample<S>&, const S&) {
    if (log != nullptr) ++log->advances;
  }
  void reset() {
    if (log != nullptr) ++log->resets;
  }
};

/// u_k = u0 for every k. Models ControlLaw.
struct ConstantLaw {
  using signal_type = double;
  double u0;
  double output(const hosm::Sample<double>&) const { return u0; }
  void advance(const hosm::Sample<double>&, const double&) {}
  void reset() {}
};

static_assert(hosm::ControlLaw<ProportionalLaw<double>>);
static_assert(hosm::ControlLaw<ConstantLaw>);

/// Every call of a plant's right-hand side: its time and the input it was given.
struct DerivativeLog {
  std::vector<double> t;
  std::vector<double> u;
};

/// A scalar plant that records each derivative call, and otherwise is `Inner`. Models Plant.
template <class Inner>
struct RecordingPlant {
  using scalar_type = typename Inner::scalar_type;
  using state_type = typename Inner::state_type;
  using input_type = typename Inner::input_type;
  using output_type = typename Inner::output_type;
  Inner inner;
  DerivativeLog* log;

  state_type derivative(scalar_type t, const state_type& x, const input_type& u) const {
    log->t.push_back(static_cast<double>(t));
    log->u.push_back(static_cast<double>(u));
    return inner.derivative(t, x, u);
  }
  output_type output(scalar_type t, const state_type& x) const { return inner.output(t, x); }
  state_type initial_state() const { return inner.initial_state(); }
};

static_assert(hosm::Plant<RecordingPlant<hosm::LinearPlant<double>>>);

/// Right-hand-side evaluations per sub-step.
template <class Integ>
inline constexpr int stages_of = 0;
template <>
inline constexpr int stages_of<hosm::ExplicitEuler> = 1;
template <>
inline constexpr int stages_of<hosm::RK4> = 4;

/// Largest |x_loop[k] − x_ref[k]| / |x_ref[k]| over the run, for the linear plant under
/// u_k = −K·x_k, against the exact ZOH recursion.
template <class Integ>
double zoh_relative_error(int substeps, int samples) {
  const double a = 0.5;  // open-loop unstable
  const double b = 1.0;
  const double K = 1.5;  // closed loop ≈ e^{−t}
  const double T = 0.01;
  const hosm::LinearPlant<double> plant(a, b, 1.0);
  hosm::SampledDataLoop<hosm::LinearPlant<double>,
                        hosm::SampledController<ProportionalLaw<double>>,
                        hosm::IdealActuator<double>, Integ>
      loop(plant, hosm::sampled(ProportionalLaw<double>{K}, T), hosm::IdealActuator<double>{},
           substeps);
  double x_ref = plant.initial_state();
  double worst = 0.0;
  std::int64_t k = 0;
  loop.run(static_cast<double>(samples) * T, [&](const auto& s) {
    REQUIRE(s.index == k);
    worst = std::max(worst, std::fabs(s.plant_state - x_ref) / std::fabs(x_ref));
    REQUIRE(s.u == -K * s.plant_state);
    x_ref = plant.exact_zoh_step(x_ref, -K * x_ref, T);
    ++k;
  });
  REQUIRE(k == samples);
  // The state after the last sample too.
  worst = std::max(worst, std::fabs(loop.plant_state() - x_ref) / std::fabs(x_ref));
  return worst;
}

}  // namespace

TEST_CASE("RK4 sub-steps reproduce the exact zero-order-hold recursion",
          "[sim][sampled_data_loop]") {
  // 1000 samples of T = 0.01 with 100 RK4 sub-steps: x[k+1] = e^{aT}x[k] + (e^{aT}−1)/a·b·u[k].
  const double e = zoh_relative_error<hosm::RK4>(100, 1000);
  INFO("max relative error " << e);
  CHECK(e <= 1e-12);
}

TEST_CASE("Euler sub-steps reproduce the ZOH recursion to O(tau)", "[sim][sampled_data_loop]") {
  const double e100 = zoh_relative_error<hosm::ExplicitEuler>(100, 1000);
  const double e200 = zoh_relative_error<hosm::ExplicitEuler>(200, 1000);
  INFO("N = 100: " << e100 << ", N = 200: " << e200);
  // τ = T/N = 1e-4 with |a| = 0.5 over 10 s: a relative error of order τ, halving with τ.
  CHECK(e100 <= 1e-3);
  CHECK(e100 / e200 >= 1.8);
  CHECK(e100 / e200 <= 2.2);
}

TEMPLATE_TEST_CASE("sub-steps, sample times and the held input are honoured",
                   "[sim][sampled_data_loop]", hosm::ExplicitEuler, hosm::RK4) {
  using Integ = TestType;
  constexpr int stages = stages_of<Integ>;
  const int N = 7;
  const double T = 0.01;  // not a binary fraction
  const int samples = 50;
  DerivativeLog dlog;
  LawLog llog;
  using Plant = RecordingPlant<hosm::LinearPlant<double>>;
  const Plant plant{hosm::LinearPlant<double>(-1.0, 2.0, 1.5), &dlog};
  hosm::SampledDataLoop<Plant, hosm::SampledController<ProportionalLaw<double>>,
                        hosm::IdealActuator<double>, Integ>
      loop(plant, hosm::sampled(ProportionalLaw<double>{0.8, &llog}, T),
           hosm::IdealActuator<double>{}, N);
  CHECK(loop.substeps() == N);

  std::vector<double> held;
  std::int64_t k = 0;
  loop.run(samples * T, [&](const auto& s) {
    REQUIRE(s.index == k);
    // t_k = k·T from the integer counter, never accumulated.
    REQUIRE(s.time == static_cast<double>(k) * T);
    // The plant's right-hand side ran exactly N·stages times per elapsed sample.
    REQUIRE(static_cast<std::int64_t>(dlog.t.size()) == k * N * stages);
    // The controller ran once for this sample, before the observer.
    REQUIRE(llog.outputs == k + 1);
    REQUIRE(llog.advances == k);
    REQUIRE(s.u_act == s.u);
    REQUIRE(&s.controller == &loop.controller());
    held.push_back(s.u);
    ++k;
  });
  REQUIRE(k == samples);
  REQUIRE(dlog.t.size() == static_cast<std::size_t>(samples * N * stages));
  CHECK(llog.outputs == samples);
  CHECK(llog.advances == samples);
  CHECK(loop.sample_index() == samples);
  CHECK(loop.controller().sample_index() == samples);

  // The law saw sample k at t_k = k·T.
  for (std::size_t i = 0; i < llog.indices.size(); ++i) {
    CHECK(llog.indices[i] == static_cast<std::int64_t>(i));
    CHECK(llog.times[i] == static_cast<double>(i) * T);
  }

  // Every sub-step and every stage of sample k saw the same held u_k, at a time inside
  // [t_k, t_{k+1}]; the sub-steps start at t_k + j·τ.
  const double tau = T / N;
  for (std::size_t call = 0; call < dlog.t.size(); ++call) {
    const std::size_t sample = call / static_cast<std::size_t>(N * stages);
    const std::size_t substep = (call / static_cast<std::size_t>(stages)) % static_cast<std::size_t>(N);
    const std::size_t stage = call % static_cast<std::size_t>(stages);
    INFO("call " << call << " (sample " << sample << ", sub-step " << substep << ", stage "
                 << stage << ")");
    REQUIRE(dlog.u[call] == held[sample]);
    const double t_k = static_cast<double>(sample) * T;
    const double start = t_k + static_cast<double>(substep) * tau;
    REQUIRE(dlog.t[call] >= t_k - 1e-15);
    REQUIRE(dlog.t[call] <= t_k + T + 1e-15);
    const double offset = stages == 1 ? 0.0 : std::array<double, 4>{0.0, 0.5, 0.5, 1.0}[stage];
    REQUIRE_THAT(dlog.t[call], close_to(start + offset * tau, 1e-13, 1e-15));
  }
  // And u really changed from sample to sample (so the check above could fail).
  CHECK(held.front() != held.back());
}

TEST_CASE("run(tf) runs ceil(tf/T) samples and continues where it stopped",
          "[sim][sampled_data_loop]") {
  const double T = 1e-3;
  const auto make = [T] {
    return hosm::SampledDataLoop(hosm::LinearPlant<double>(-1.0, 1.0, 1.0),
                                 hosm::sampled(ProportionalLaw<double>{2.0}, T), 1);
  };

  SECTION("tf = 10, T = 1e-3: 10 000 samples") {
    auto loop = make();
    std::int64_t calls = 0;
    std::int64_t last_index = -1;
    loop.run(10.0, [&](const auto& s) {
      ++calls;
      last_index = s.index;
    });
    CHECK(calls == 10000);
    CHECK(last_index == 9999);
    CHECK(loop.sample_index() == 10000);
    CHECK_THAT(loop.time(), close_to(10.0, 1e-15));
    CHECK(loop.samples_until(10.0) == 10000);
  }
  SECTION("samples_until rounds up, with a tolerance for representation error") {
    const auto loop = make();
    CHECK(loop.samples_until(0.0) == 0);
    CHECK(loop.samples_until(0.5e-3) == 1);
    CHECK(loop.samples_until(1e-3) == 1);
    CHECK(loop.samples_until(1.5e-3) == 2);
    CHECK(loop.samples_until(0.3) == 300);  // 0.3/1e-3 = 299.99999999999994
    CHECK(loop.samples_until(20.0) == 20000);
    // The allowance is needed: 4.001/1e-3 = 4001.0000000000005 in double, whose ceil is 4002,
    // though tf is 4001 periods. And it is small: 1e-8 s past 4.001 is one more sample.
    CHECK(4.001 / 1e-3 > 4001.0);
    CHECK(loop.samples_until(4.001) == 4001);
    CHECK(loop.samples_until(4.001 + 1e-8) == 4002);
  }
  SECTION("a second run continues the first, sample by sample") {
    auto split = make();
    auto whole = make();
    std::vector<std::int64_t> indices;
    std::vector<double> split_x;
    std::vector<double> whole_x;
    const auto record = [&](const auto& s) {
      indices.push_back(s.index);
      split_x.push_back(s.plant_state);
    };
    split.run(0.5, record);
    CHECK(split.sample_index() == 500);
    split.run(1.0, record);
    CHECK(split.sample_index() == 1000);
    // tf already reached: nothing happens.
    split.run(0.25, record);
    CHECK(split.sample_index() == 1000);
    whole.run(1.0, [&](const auto& s) { whole_x.push_back(s.plant_state); });
    REQUIRE(indices.size() == 1000);
    for (std::size_t i = 0; i < indices.size(); ++i)
      REQUIRE(indices[i] == static_cast<std::int64_t>(i));
    CHECK(split_x == whole_x);
    CHECK(split.plant_state() == whole.plant_state());
  }
  SECTION("step advances exactly one sample") {
    auto loop = make();
    int calls = 0;
    loop.step([&](const auto& s) {
      ++calls;
      CHECK(s.index == 0);
      CHECK(s.time == 0.0);
    });
    CHECK(calls == 1);
    CHECK(loop.sample_index() == 1);
    CHECK(loop.time() == T);
    loop.step();
    CHECK(loop.sample_index() == 2);
  }
}

TEST_CASE("reset returns to t = 0 and reproduces the trajectory bit for bit",
          "[sim][sampled_data_loop]") {
  hosm::SampledDataLoop loop(hosm::SlidingVariablePlant<double>(1.0), hosm::paper::eq14<double>(),
                             100);
  std::vector<double> first_sigma;
  std::vector<double> first_u;
  loop.run(0.3, [&](const auto& s) {
    first_sigma.push_back(s.sigma);
    first_u.push_back(s.u);
  });
  REQUIRE(first_sigma.size() == 300);
  REQUIRE(loop.plant_state() != 1.0);

  loop.reset();
  CHECK(loop.sample_index() == 0);
  CHECK(loop.time() == 0.0);
  CHECK(loop.plant_state() == 1.0);
  CHECK(loop.controller().sample_index() == 0);

  std::vector<double> second_sigma;
  std::vector<double> second_u;
  loop.run(0.3, [&](const auto& s) {
    second_sigma.push_back(s.sigma);
    second_u.push_back(s.u);
  });
  // Eq. (14) has integral, observer and filter states: the second run matches the first only
  // if all of them went back to 0 with the plant.
  CHECK(second_sigma == first_sigma);
  CHECK(second_u == first_u);
}

TEST_CASE("reset resets the controller's law", "[sim][sampled_data_loop]") {
  LawLog log;
  hosm::SampledDataLoop loop(hosm::LinearPlant<double>(-1.0, 1.0, 1.0),
                             hosm::sampled(ProportionalLaw<double>{1.0, &log}, 0.1), 2);
  loop.run(1.0);
  CHECK(log.resets == 0);
  loop.reset();
  CHECK(log.resets == 1);
}

TEST_CASE("at t = 0 the controller sees sigma(0) of the plant's initial state",
          "[sim][sampled_data_loop]") {
  for (const double sigma0 : {0.7, -2.5, 0.0}) {
    INFO("sigma0 = " << sigma0);
    LawLog log;
    const hosm::SlidingVariablePlant<double> plant(sigma0);
    hosm::SampledDataLoop loop(plant, hosm::sampled(ProportionalLaw<double>{4.0, &log}, 1e-3),
                               10);
    bool seen = false;
    loop.step([&](const auto& s) {
      seen = true;
      CHECK(s.index == 0);
      CHECK(s.time == 0.0);
      CHECK(s.sigma == plant.output(0.0, plant.initial_state()));
      CHECK(s.plant_state == sigma0);
      CHECK(s.u == -4.0 * sigma0);
      CHECK(s.u_act == s.u);
    });
    REQUIRE(seen);
    REQUIRE(log.sigmas.size() == 1);
    CHECK(log.sigmas[0] == sigma0);
    CHECK(log.indices[0] == 0);
    CHECK(log.times[0] == 0.0);
  }
}

TEST_CASE("the actuator is integrated with the plant and u_act is its output at t_k",
          "[sim][sampled_data_loop]") {
  // u ≡ 1 through one lag μ: u_act = 1 − e^{−t/μ}; plant dx/dt = b·u_act, x(0) = 0:
  // x(t) = b·(t − μ·(1 − e^{−t/μ})).
  const double mu = 0.05;
  const double b = 2.0;
  const double T = 0.01;
  hosm::SampledDataLoop<hosm::LinearPlant<double>, hosm::SampledController<ConstantLaw>,
                        hosm::LagCascade<double, 1>, hosm::RK4>
      loop(hosm::LinearPlant<double>(0.0, b, 0.0), hosm::sampled(ConstantLaw{1.0}, T),
           hosm::LagCascade<double, 1>(mu), 50);
  std::int64_t k = 0;
  loop.run(1.0, [&](const auto& s) {
    const double t = static_cast<double>(k) * T;
    const double lag = 1.0 - std::exp(-t / mu);
    INFO("t = " << t);
    REQUIRE(s.u == 1.0);
    REQUIRE_THAT(s.u_act, close_to(lag, 1e-10, 1e-12));
    REQUIRE_THAT(s.plant_state, close_to(b * (t - mu * lag), 1e-10, 1e-12));
    ++k;
  });
  CHECK(k == 100);
}

TEMPLATE_TEST_CASE("the paper's smooth loop runs in float and double",
                   "[sim][sampled_data_loop]", float, double) {
  using S = TestType;
  // Eq. (14) with the plant of eq. (1), σ(0) = 1, T = 1e-3, 100 Euler sub-steps, 2 s.
  hosm::SampledDataLoop loop(hosm::SlidingVariablePlant<S>(S(1)), hosm::paper::eq14<S>(S(1e-3)),
                             100);
  std::vector<S> sigma;
  loop.run(S(2), [&](const auto& s) { sigma.push_back(s.sigma); });
  REQUIRE(sigma.size() == 2000);
  CHECK(sigma.front() == S(1));
  CHECK(std::all_of(sigma.begin(), sigma.end(), [](S x) { return std::isfinite(x); }));
  // σ overshoots and rings, so "decreasing" is for its envelope: the largest |σ| over each
  // 0.4 s window falls from window to window.
  S previous = std::numeric_limits<S>::infinity();
  for (std::size_t start = 0; start < sigma.size(); start += 400) {
    S peak = S(0);
    for (std::size_t i = start; i < start + 400; ++i) peak = std::max(peak, std::fabs(sigma[i]));
    INFO("window from t = " << static_cast<double>(start) * 1e-3 << " s: max|sigma| " << peak);
    CHECK(peak < previous);
    previous = peak;
  }
  S tail = S(0);
  for (std::size_t i = 1800; i < sigma.size(); ++i) tail = std::max(tail, std::fabs(sigma[i]));
  INFO("max|sigma| over [1.8, 2) s: " << tail);
  CHECK(tail < S(1e-3));
}

TEST_CASE("the float loop tracks the double loop", "[sim][sampled_data_loop]") {
  hosm::SampledDataLoop loop_f(hosm::SlidingVariablePlant<float>(1.0f),
                               hosm::paper::eq14<float>(1e-3f), 100);
  hosm::SampledDataLoop loop_d(hosm::SlidingVariablePlant<double>(1.0),
                               hosm::paper::eq14<double>(1e-3), 100);
  std::vector<double> sigma_f;
  loop_f.run(2.0f, [&](const auto& s) { sigma_f.push_back(static_cast<double>(s.sigma)); });
  std::size_t k = 0;
  double worst = 0.0;
  loop_d.run(2.0, [&](const auto& s) {
    worst = std::max(worst, std::fabs(sigma_f.at(k) - s.sigma));
    ++k;
  });
  REQUIRE(k == sigma_f.size());
  INFO("max |sigma_float - sigma_double| = " << worst);
  CHECK(worst < 1e-4);
}

TEST_CASE("a 3-channel loop equals three scalar loops, sample by sample",
          "[sim][sampled_data_loop]") {
  using V3 = Eigen::Vector3d;
  const std::array<double, 3> sigma0{1.0, -0.5, 2.0};
  hosm::SampledDataLoop vector_loop(hosm::SlidingVariablePlant<V3>(V3(sigma0[0], sigma0[1], sigma0[2])),
                                    hosm::paper::eq14<V3>(1e-3), 100);
  std::vector<V3> sigma_v;
  std::vector<V3> u_v;
  vector_loop.run(1.0, [&](const auto& s) {
    sigma_v.push_back(s.sigma);
    u_v.push_back(s.u);
  });
  REQUIRE(sigma_v.size() == 1000);

  for (std::size_t c = 0; c < 3; ++c) {
    hosm::SampledDataLoop scalar_loop(hosm::SlidingVariablePlant<double>(sigma0[c]),
                                      hosm::paper::eq14<double>(1e-3), 100);
    std::size_t k = 0;
    const int ch = static_cast<int>(c);
    scalar_loop.run(1.0, [&](const auto& s) {
      INFO("channel " << c << ", sample " << k);
      REQUIRE_THAT(sigma_v[k][ch], close_to(s.sigma, 1e-15, 1e-15));
      REQUIRE_THAT(u_v[k][ch], close_to(s.u, 1e-15, 1e-15));
      ++k;
    });
    REQUIRE(k == sigma_v.size());
    CHECK_THAT(vector_loop.plant_state()[ch], close_to(scalar_loop.plant_state(), 1e-15, 1e-15));
  }
}

TEST_CASE("invalid sub-step counts and end times are rejected by name",
          "[sim][sampled_data_loop]") {
  const auto plant = hosm::SlidingVariablePlant<double>(1.0);
  const auto controller = hosm::sampled(ProportionalLaw<double>{1.0}, 1e-3);
  for (const int bad : {0, -1}) {
    INFO("substeps = " << bad);
    REQUIRE_THROWS_MATCHES(hosm::SampledDataLoop(plant, controller, bad), std::invalid_argument,
                           MessageMatches(ContainsSubstring("substeps")));
    using Loop = hosm::SampledDataLoop<hosm::SlidingVariablePlant<double>,
                                       hosm::SampledController<ProportionalLaw<double>>>;
    CHECK_FALSE(Loop::check(bad).ok());
  }
  CHECK_NOTHROW(hosm::SampledDataLoop(plant, controller, 1));

  hosm::SampledDataLoop loop(plant, controller, 1);
  for (const double bad : {-1.0, std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity()}) {
    INFO("tf = " << bad);
    REQUIRE_THROWS_MATCHES(loop.run(bad), std::invalid_argument,
                           MessageMatches(ContainsSubstring("tf")));
  }
  // A rejected run leaves the loop where it was.
  CHECK(loop.sample_index() == 0);
  CHECK(loop.plant_state() == 1.0);
}
