// Tests of include/hosm/sim/sensor.hpp: the sensor models between the plant's output and the
// controller of SampledDataLoop (ideal, quantization, bounded noise, delay, composition).

#include <hosm/controllers/sampled_controller.hpp>
#include <hosm/core/concepts.hpp>
#include <hosm/paper/laws.hpp>
#include <hosm/plants/linear_plant.hpp>
#include <hosm/plants/sliding_variable_plant.hpp>
#include <hosm/sim/sampled_data_loop.hpp>
#include <hosm/core/explicit_euler.hpp>
#include <hosm/sim/sensor.hpp>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_exception.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::MessageMatches;

namespace {

static_assert(hosm::Sensor<hosm::IdealSensor, double, double>);
static_assert(hosm::Sensor<hosm::IdealSensor, Eigen::Vector3f, float>);
static_assert(hosm::Sensor<hosm::Quantizer<float>, float, float>);
static_assert(hosm::Sensor<hosm::BoundedNoise<Eigen::Vector2d>, Eigen::Vector2d, double>);
static_assert(hosm::Sensor<hosm::SampleDelay<double, 4>, double, double>);
static_assert(hosm::Sensor<hosm::SensorChain<hosm::Quantizer<double>, hosm::SampleDelay<double, 1>>,
                           double, double>);
struct NoReset {
  double measure(double, double y) const { return y; }
};
static_assert(!hosm::Sensor<NoReset, double, double>);

/// The bit pattern of a double, so that equality also sees signed zeros and NaN payloads.
std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

/// σ seen, u and the true σ of the paper's eq. 14 loop (tf = 6 s, 100 Euler sub-steps)
/// through a sensor.
template <class Sn = hosm::IdealSensor>
std::vector<double> eq14_trace(Sn sensor = Sn{}) {
  using Loop = hosm::SampledDataLoop<hosm::SlidingVariablePlant<double>,
                                     decltype(hosm::paper::eq14<double>(1e-3)),
                                     hosm::IdealActuator<double>, hosm::ExplicitEuler, Sn>;
  Loop loop(hosm::SlidingVariablePlant<double>(1.0), hosm::paper::eq14<double>(1e-3),
            hosm::IdealActuator<double>{}, 100, sensor);
  std::vector<double> tr;
  loop.run(6.0, [&](const auto& s) {
    tr.push_back(s.sigma);
    tr.push_back(s.u);
    tr.push_back(s.true_output);
  });
  return tr;
}

}  // namespace

TEST_CASE("the default sensor is ideal and leaves the loop bit for bit unchanged", "[sensor]") {
  // The default loop, the explicit ideal sensor, an empty chain and a delay of 0 samples.
  hosm::SampledDataLoop loop(hosm::SlidingVariablePlant<double>(1.0),
                             hosm::paper::eq14<double>(1e-3), hosm::IdealActuator<double>{}, 100);
  static_assert(std::is_same_v<decltype(loop)::sensor_type, hosm::IdealSensor>);
  std::vector<double> defaulted;
  loop.run(6.0, [&](const auto& s) {
    REQUIRE(bits(s.sigma) == bits(s.true_output));
    defaulted.push_back(s.sigma);
    defaulted.push_back(s.u);
    defaulted.push_back(s.true_output);
  });
  const std::vector<std::vector<double>> others{eq14_trace(), eq14_trace(hosm::SensorChain<>{}),
                                                eq14_trace(hosm::SampleDelay<double, 0>{})};
  for (const auto& other : others) {
    REQUIRE(other.size() == defaulted.size());
    for (std::size_t i = 0; i < other.size(); ++i) REQUIRE(bits(other[i]) == bits(defaulted[i]));
  }
  // The controller sees exactly what the plant puts out: a hand-written ZOH loop agrees.
  hosm::SlidingVariablePlant<double> plant(1.0);
  auto c = hosm::paper::eq14<double>(1e-3);
  double x = plant.initial_state();
  for (std::size_t k = 0; k < 6000; ++k) {
    const double t = static_cast<double>(k) * 1e-3;
    const double sigma = plant.output(t, x);
    const auto result = c.compute(sigma);
    const double u = result.u;
    REQUIRE(bits(sigma) == bits(defaulted[3 * k]));
    REQUIRE(bits(u) == bits(defaulted[3 * k + 1]));
    c.commit(result, u);
    for (int j = 0; j < 100; ++j)
      x = hosm::ExplicitEuler::step([&](double tt, double xx) { return plant.derivative(tt, xx, u); },
                            1e-3 * (static_cast<double>(k) + static_cast<double>(j) / 100.0), x,
                            1e-3 / 100.0);
  }
}

TEMPLATE_TEST_CASE("a quantizer puts every reading on its grid within half a step", "[sensor]",
                   float, double) {
  using S = TestType;
  const S q = S(2 * 3.14159265358979) / S(4096);  // a 1024-line encoder, 4096 counts per turn
  const hosm::Quantizer<S> nearest(q);
  const hosm::Quantizer<S> floor(q, hosm::QuantizerRounding::floor);
  S worst_nearest = 0;
  S worst_floor_low = 0;
  S worst_floor_high = -1;
  for (int i = -5000; i <= 5000; ++i) {
    const S y = S(0.0007) * S(i) + S(0.0001);
    const S a = nearest.measure(S(0), y);
    const S b = floor.measure(S(0), y);
    // On the grid: an integer number of steps.
    REQUIRE(std::fabs(a / q - std::round(a / q)) < S(1e-3));
    REQUIRE(std::fabs(b / q - std::round(b / q)) < S(1e-3));
    worst_nearest = std::max(worst_nearest, std::fabs(a - y));
    worst_floor_low = std::min(worst_floor_low, b - y);
    worst_floor_high = std::max(worst_floor_high, b - y);
  }
  const S slack = S(8) * std::numeric_limits<S>::epsilon() * S(4);
  CHECK(worst_nearest <= q / 2 + slack);
  CHECK(worst_nearest > q / 2 * S(0.9));  // the bound is reached, it is not loose
  CHECK(worst_floor_low >= -q - slack);
  CHECK(worst_floor_high <= slack);
  CHECK(std::isnan(nearest.measure(S(0), std::numeric_limits<S>::quiet_NaN())));
  CHECK(std::isinf(floor.measure(S(0), std::numeric_limits<S>::infinity())));
}

TEST_CASE("a quantizer on a vector signal quantizes every channel", "[sensor]") {
  const hosm::Quantizer<Eigen::Vector3d> qz(0.25);
  const Eigen::Vector3d y = qz.measure(0.0, Eigen::Vector3d(0.1, 0.13, -0.38));
  CHECK(y == Eigen::Vector3d(0.0, 0.25, -0.5));
}

TEMPLATE_TEST_CASE("bounded noise stays within its amplitude and is seeded", "[sensor]", float,
                   double) {
  using S = TestType;
  const S a = S(0.01);
  hosm::BoundedNoise<S> n(a, 42);
  std::vector<S> first;
  double mean = 0;
  S lo = 1, hi = -1;
  const int samples = 20000;
  for (int k = 0; k < samples; ++k) {
    const S e = n.measure(S(0), S(1)) - S(1);
    first.push_back(e);
    lo = std::min(lo, e);
    hi = std::max(hi, e);
    mean += static_cast<double>(e);
  }
  mean /= samples;
  const S slack = S(4) * std::numeric_limits<S>::epsilon();
  CHECK(lo >= -a - slack);
  CHECK(hi <= a + slack);
  CHECK(hi - lo > S(1.99) * a);  // it spreads over the whole band
  // Uniform on [−a, a): standard deviation of the mean a/√(3n) ≈ 4e-5; 5 of them.
  CHECK(std::fabs(mean) < 5.0 * 0.01 / std::sqrt(3.0 * samples));
  // Deterministic: the same seed repeats, reset repeats, another seed differs.
  hosm::BoundedNoise<S> same(a, 42);
  hosm::BoundedNoise<S> other(a, 43);
  n.reset();
  int differ = 0;
  for (int k = 0; k < samples; ++k) {
    REQUIRE(same.measure(S(0), S(1)) - S(1) == first[static_cast<std::size_t>(k)]);
    REQUIRE(n.measure(S(0), S(1)) - S(1) == first[static_cast<std::size_t>(k)]);
    differ += other.measure(S(0), S(1)) - S(1) != first[static_cast<std::size_t>(k)];
  }
  CHECK(differ > samples * 99 / 100);
  // Amplitude 0: y unchanged.
  hosm::BoundedNoise<S> none(S(0));
  CHECK(none.measure(S(0), S(0.3)) == S(0.3));
}

TEST_CASE("bounded noise draws one independent value per channel", "[sensor]") {
  hosm::BoundedNoise<Eigen::Vector2d> n(1.0, 5);
  hosm::BoundedNoise<double> scalar(1.0, 5);
  // Channel 0 then channel 1 take consecutive numbers of the one generator.
  const Eigen::Vector2d v = n.measure(0.0, Eigen::Vector2d::Zero());
  CHECK(v[0] == scalar.measure(0.0, 0.0));
  CHECK(v[1] == scalar.measure(0.0, 0.0));
  CHECK(v[0] != v[1]);
}

TEST_CASE("a delay of d samples shows y_(k-d) and holds y_0 before it", "[sensor]") {
  hosm::SampleDelay<double, 3> d;
  const std::vector<double> y{1, 2, 3, 4, 5, 6, 7};
  const std::vector<double> expected{1, 1, 1, 1, 2, 3, 4};
  for (std::size_t k = 0; k < y.size(); ++k) CHECK(d.measure(0.0, y[k]) == expected[k]);
  d.reset();
  CHECK(d.measure(0.0, 10.0) == 10.0);
  CHECK(d.measure(0.0, 11.0) == 10.0);
  hosm::SampleDelay<Eigen::Vector2f, 1> v;
  CHECK(v.measure(0.0F, Eigen::Vector2f(1, 2)) == Eigen::Vector2f(1, 2));
  CHECK(v.measure(0.0F, Eigen::Vector2f(3, 4)) == Eigen::Vector2f(1, 2));
  CHECK(v.measure(0.0F, Eigen::Vector2f(5, 6)) == Eigen::Vector2f(3, 4));
}

TEST_CASE("a sensor chain applies its parts in order", "[sensor]") {
  // Noise then quantization: every reading on the grid. Quantization then noise: not.
  auto noisy_then_quantized = hosm::sensor_chain(hosm::BoundedNoise<double>(0.3, 9),
                                                 hosm::Quantizer<double>(0.5));
  auto quantized_then_noisy = hosm::sensor_chain(hosm::Quantizer<double>(0.5),
                                                 hosm::BoundedNoise<double>(0.3, 9));
  hosm::BoundedNoise<double> reference(0.3, 9);
  int off_grid = 0;
  for (int k = 0; k < 100; ++k) {
    const double y = 0.01 * k;
    const double a = noisy_then_quantized.measure(0.0, y);
    CHECK(a == 0.5 * std::round(reference.measure(0.0, y) / 0.5));
    const double b = quantized_then_noisy.measure(0.0, y);
    off_grid += std::fabs(b / 0.5 - std::round(b / 0.5)) > 1e-9;
  }
  CHECK(off_grid > 90);
  // With a delay last, the chain's reading is the quantized one of two samples before.
  auto delayed = hosm::sensor_chain(hosm::Quantizer<double>(0.5), hosm::SampleDelay<double, 2>{});
  CHECK(delayed.measure(0.0, 0.9) == 1.0);
  CHECK(delayed.measure(0.0, 2.2) == 1.0);
  CHECK(delayed.measure(0.0, 3.1) == 1.0);
  CHECK(delayed.measure(0.0, 0.0) == 2.0);
  delayed.reset();
  CHECK(delayed.measure(0.0, 0.0) == 0.0);
  CHECK(delayed.part<0>().step() == 0.5);
}

TEST_CASE("in the loop the controller sees the sensor's reading and reset restarts it",
          "[sensor]") {
  // u_k = −K·σ_seen on dx/dt = a·x + b·u: with a delay of one sample, σ_seen at k is the true
  // output of k − 1.
  struct Proportional {
    using signal_type = double;
    double output(const hosm::Sample<double>& s) const { return -1.5 * s.sigma; }
    void advance(const hosm::Sample<double>&, double) {}
    void reset() {}
  };
  auto loop = hosm::make_loop(hosm::LinearPlant<double>(0.5, 1.0, 1.0),
                              hosm::sampled(Proportional{}, 0.01), hosm::IdealActuator<double>{},
                              10, hosm::SampleDelay<double, 1>{});
  std::vector<double> truth, seen;
  loop.run(0.5, [&](const auto& s) {
    truth.push_back(s.true_output);
    seen.push_back(s.sigma);
    REQUIRE(s.u == -1.5 * s.sigma);
  });
  REQUIRE(truth.size() == 50);
  CHECK(seen[0] == truth[0]);
  for (std::size_t k = 1; k < truth.size(); ++k) REQUIRE(seen[k] == truth[k - 1]);
  CHECK(truth[1] != truth[0]);
  loop.reset();
  std::vector<double> again;
  loop.run(0.5, [&](const auto& s) { again.push_back(s.sigma); });
  CHECK(again == seen);
}

TEST_CASE("a quantized and noisy sensor costs the eq. 14 loop accuracy of the order of its error",
          "[sensor]") {
  // max|σ| over [4, 6] s: about 1e-6 ideal; with noise of 1e-4 the controller's σ is off by
  // up to 1e-4, and the true σ stays within a few times that, not beyond.
  const auto ideal = eq14_trace();
  const auto noisy = eq14_trace(hosm::sensor_chain(hosm::BoundedNoise<double>(1e-4, 3),
                                                   hosm::Quantizer<double>(1e-5)));
  double ideal_max = 0, noisy_max = 0, seen_err = 0;
  for (std::size_t k = 4000; k < 6000; ++k) {
    ideal_max = std::max(ideal_max, std::fabs(ideal[3 * k + 2]));
    noisy_max = std::max(noisy_max, std::fabs(noisy[3 * k + 2]));
    seen_err = std::max(seen_err, std::fabs(noisy[3 * k] - noisy[3 * k + 2]));
  }
  CHECK(ideal_max < 1e-5);
  CHECK(seen_err <= 1e-4 + 0.5e-5 + 1e-12);
  CHECK(seen_err > 0.9e-4);
  CHECK(noisy_max > 3 * ideal_max);
  CHECK(noisy_max < 1e-3);
}

TEST_CASE("bad sensor settings are rejected naming the parameter", "[sensor]") {
  CHECK_THROWS_MATCHES(hosm::Quantizer<double>(0.0), std::invalid_argument,
                       MessageMatches(ContainsSubstring("hosm::Quantizer: parameter 'step'")));
  CHECK_THROWS_MATCHES(hosm::Quantizer<float>(std::numeric_limits<float>::quiet_NaN()),
                       std::invalid_argument, MessageMatches(ContainsSubstring("'step'")));
  CHECK_THROWS_MATCHES(hosm::BoundedNoise<double>(-1e-3), std::invalid_argument,
                       MessageMatches(ContainsSubstring(
                           "hosm::BoundedNoise: parameter 'amplitude' must be finite and >= 0")));
  CHECK_FALSE(hosm::try_make<hosm::Quantizer<double>>(-2.0).ok());
  CHECK(hosm::try_make<hosm::BoundedNoise<double>>(0.5, std::uint64_t{3}).ok());
}

TEST_CASE("a loop with a sensor is built by try_make and rejects bad sub-steps", "[sensor]") {
  using C = decltype(hosm::paper::eq14<double>(1e-3));
  using Sn = hosm::SensorChain<hosm::Quantizer<double>, hosm::SampleDelay<double, 2>>;
  using Loop = hosm::SampledDataLoop<hosm::SlidingVariablePlant<double>, C,
                                     hosm::IdealActuator<double>, hosm::ExplicitEuler, Sn>;
  const Sn sensor(hosm::Quantizer<double>(1e-6), hosm::SampleDelay<double, 2>{});
  const auto good = hosm::try_make<Loop>(hosm::SlidingVariablePlant<double>(1.0),
                                         hosm::paper::eq14<double>(1e-3),
                                         hosm::IdealActuator<double>{}, 10, sensor);
  REQUIRE(good.ok());
  CHECK(good.value().sensor().part<0>().step() == 1e-6);
  const auto bad = hosm::try_make<Loop>(hosm::SlidingVariablePlant<double>(1.0),
                                        hosm::paper::eq14<double>(1e-3),
                                        hosm::IdealActuator<double>{}, 0, sensor);
  REQUIRE_FALSE(bad.ok());
  CHECK_THAT(bad.error().message(), ContainsSubstring("substeps"));
}
