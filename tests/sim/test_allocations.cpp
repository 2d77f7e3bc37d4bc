// The hot path allocates nothing: one controller update (output + advance) and one step of
// the sampled-data loop, for the paper's controllers eq. 14, 18 and 19, in float and double,
// scalar and Eigen::Vector4{f,d}. Two independent detectors:
//  * every global operator new/delete of this executable is replaced by a counting version
//    (all the replaceable forms: plain, array, nothrow, aligned, sized);
//  * Eigen is built with EIGEN_RUNTIME_NO_MALLOC and its malloc is forbidden around the hot
//    section (Eigen allocates with std::malloc, which the operator-new counter does not see).
//    Its check is an eigen_assert, redirected here to a counter so that it also works under
//    NDEBUG and reports instead of aborting.
// Constructing controllers and loops may allocate; only the counted sections must not.

#define EIGEN_RUNTIME_NO_MALLOC
#include <atomic>
#include <cstddef>
#include <cstring>

namespace hosm_alloc_test {
inline std::atomic<std::size_t> eigen_mallocs{0};
inline std::atomic<std::size_t> eigen_other_asserts{0};

inline void eigen_assertion_failed(const char* expression) noexcept {
  if (std::strstr(expression, "heap allocation is forbidden") != nullptr) {
    eigen_mallocs.fetch_add(1, std::memory_order_relaxed);
  } else {
    eigen_other_asserts.fetch_add(1, std::memory_order_relaxed);
  }
}
}  // namespace hosm_alloc_test

#define eigen_assert(x) \
  ((x) ? static_cast<void>(0) : ::hosm_alloc_test::eigen_assertion_failed(#x))

#include "hosm/actuators/ideal.hpp"
#include "hosm/actuators/lag_cascade.hpp"
#include "hosm/controllers/discrete_lqr.hpp"
#include "hosm/controllers/fixed_time_smc.hpp"
#include "hosm/controllers/hierarchical_smc.hpp"
#include "hosm/controllers/input_gain.hpp"
#include "hosm/controllers/nested_hosm.hpp"
#include "hosm/controllers/quasi_continuous_hosm.hpp"
#include "hosm/controllers/pid.hpp"
#include "hosm/core/signal.hpp"
#include "hosm/paper/laws.hpp"
#include "hosm/plants/inverted_pendulum_cart.hpp"
#include "hosm/plants/overhead_crane.hpp"
#include "hosm/plants/sliding_variable_plant.hpp"
#include "hosm/core/explicit_euler.hpp"
#include "hosm/sim/rk4.hpp"
#include "hosm/sim/sampled_data_loop.hpp"
#include "hosm/sim/sensor.hpp"

#include <Eigen/Core>
#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <type_traits>
#include <new>
#include <utility>
#include <vector>

// ---------------------------------------------------------------------------------------------
// Counting replacements of the global allocation functions.
// ---------------------------------------------------------------------------------------------
namespace {
std::atomic<std::size_t> g_news{0};
std::atomic<std::size_t> g_deletes{0};

void* counted_alloc(std::size_t n) noexcept {
  g_news.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n == 0 ? 1 : n);
}
void* counted_aligned_alloc(std::size_t n, std::align_val_t al) noexcept {
  g_news.fetch_add(1, std::memory_order_relaxed);
  const auto a = static_cast<std::size_t>(al);
  const std::size_t size = ((n == 0 ? 1 : n) + a - 1) / a * a;  // aligned_alloc: multiple of a
  return std::aligned_alloc(a, size);
}
void counted_free(void* p) noexcept {
  if (p == nullptr) return;
  g_deletes.fetch_add(1, std::memory_order_relaxed);
  std::free(p);
}
void* or_throw(void* p) {
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t n) { return or_throw(counted_alloc(n)); }
void* operator new[](std::size_t n) { return or_throw(counted_alloc(n)); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counted_alloc(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return counted_alloc(n); }
void* operator new(std::size_t n, std::align_val_t a) { return or_throw(counted_aligned_alloc(n, a)); }
void* operator new[](std::size_t n, std::align_val_t a) {
  return or_throw(counted_aligned_alloc(n, a));
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return counted_aligned_alloc(n, a);
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return counted_aligned_alloc(n, a);
}
void operator delete(void* p) noexcept { counted_free(p); }
void operator delete[](void* p) noexcept { counted_free(p); }
void operator delete(void* p, std::size_t) noexcept { counted_free(p); }
void operator delete[](void* p, std::size_t) noexcept { counted_free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { counted_free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { counted_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { counted_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { counted_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { counted_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { counted_free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { counted_free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  counted_free(p);
}

namespace {

/// What one counted section did.
struct Allocations {
  std::size_t news = 0;
  std::size_t deletes = 0;
  std::size_t eigen_mallocs = 0;
  std::size_t eigen_asserts = 0;  ///< any other Eigen assertion that failed
};

/// Runs f with Eigen's malloc forbidden and counts what it allocated.
template <class F>
Allocations allocations_during(F&& f) {
  using hosm_alloc_test::eigen_mallocs;
  using hosm_alloc_test::eigen_other_asserts;
  const std::size_t n0 = g_news.load();
  const std::size_t d0 = g_deletes.load();
  const std::size_t m0 = eigen_mallocs.load();
  const std::size_t a0 = eigen_other_asserts.load();
  Eigen::internal::set_is_malloc_allowed(false);
  f();
  Eigen::internal::set_is_malloc_allowed(true);
  return {g_news.load() - n0, g_deletes.load() - d0, eigen_mallocs.load() - m0,
          eigen_other_asserts.load() - a0};
}

void require_none(const Allocations& a) {
  CHECK(a.news == 0);
  CHECK(a.deletes == 0);
  CHECK(a.eigen_mallocs == 0);
  CHECK(a.eigen_asserts == 0);
}

/// Keeps a pointer observable so that the compiler cannot elide the allocation behind it.
void* volatile g_sink = nullptr;

constexpr int n_samples = 400;
constexpr std::int64_t fault_at = 250;

/// σ_k for a controller fed open loop: a decaying oscillation with a small sliding-phase
/// ripple, each channel at its own phase, and a NaN at sample `fault_at` (the fault path
/// must not allocate either).
template <hosm::Signal V>
std::vector<V> sigma_sequence() {
  using S = hosm::scalar_of<V>;
  std::vector<V> out(n_samples, hosm::zero_signal<V>());
  for (int k = 0; k < n_samples; ++k) {
    for (int i = 0; i < hosm::channels_of<V>; ++i) {
      const double x = static_cast<double>(k) + 37.0 * i;
      hosm::channel(out[static_cast<std::size_t>(k)], i) =
          static_cast<S>(0.8 * std::exp(-x / 80.0) * std::cos(0.07 * x) + 2e-6 * std::sin(0.9 * x));
    }
  }
  hosm::channel(out[static_cast<std::size_t>(fault_at)], 0) = std::numeric_limits<S>::quiet_NaN();
  return out;
}

/// Feeds `sigma` to `c` (output + advance) inside a counted section.
template <class Ctrl, class V>
void check_controller_updates(Ctrl c, const std::vector<V>& sigma) {
  std::vector<V> u(sigma.size(), hosm::zero_signal<V>());
  const Allocations a = allocations_during([&] {
    for (std::size_t k = 0; k < sigma.size(); ++k) {
      const auto result = c.compute(sigma[k]);
      u[k] = result.u;
      c.commit(result, u[k]);
    }
  });
  require_none(a);
  // It really ran: every sample counted, exactly the one faulty sample caught, and every
  // output finite (the faulty one holds the previous output).
  CHECK(c.sample_index() == static_cast<std::int64_t>(sigma.size()));
  CHECK(c.fault_count() == 1);
  bool outputs_finite = true;
  for (const V& uk : u) outputs_finite = outputs_finite && hosm::all_finite(uk);
  CHECK(outputs_finite);
  // (channel 0 faulted; the other channels keep working)
  CHECK(hosm::channel(u[static_cast<std::size_t>(fault_at)], 0) ==
        hosm::channel(u[static_cast<std::size_t>(fault_at - 1)], 0));
}

/// step(), step(observer) and run(tf) of `loop`, each inside a counted section.
template <class Loop>
void check_loop_steps(Loop loop) {
  using S = typename Loop::scalar_type;
  const Allocations plain = allocations_during([&] {
    for (int k = 0; k < 100; ++k) loop.step();
  });
  require_none(plain);
  CHECK(loop.sample_index() == 100);

  std::vector<S> recorded(100, S{0});
  const Allocations observed = allocations_during([&] {
    for (int k = 0; k < 100; ++k) {
      loop.step([&recorded](const auto& s) {
        recorded[static_cast<std::size_t>(s.index - 100)] = hosm::channel(s.sigma, 0);
      });
    }
  });
  require_none(observed);
  CHECK(loop.sample_index() == 200);
  CHECK(recorded.front() != recorded.back());

  const S tf = loop.time() + S(0.1);
  const Allocations ran = allocations_during([&] { loop.run(tf); });
  require_none(ran);
  CHECK(loop.sample_index() == 300);
  CHECK(hosm::all_finite(loop.plant_state()));
  CHECK(loop.controller().fault_count() == 0);
}

template <class V, class Ctrl, class Act, class Integ>
auto make_loop(Ctrl controller, Act actuator, Integ) {
  using S = hosm::scalar_of<V>;
  return hosm::SampledDataLoop<hosm::SlidingVariablePlant<V>, Ctrl, Act, Integ>(
      hosm::SlidingVariablePlant<V>(hosm::constant_signal<V>(S(1))), std::move(controller),
      std::move(actuator), 100);
}

}  // namespace

TEST_CASE("the operator new counter sees every form of allocation", "[allocations]") {
  const Allocations plain = allocations_during([] {
    std::vector<double> v(64, 1.0);
    g_sink = v.data();
  });
  CHECK(plain.news == 1);
  CHECK(plain.deletes == 1);

  struct alignas(64) Wide {
    double x[8];
  };
  const Allocations aligned = allocations_during([] {
    auto p = std::make_unique<Wide>();
    g_sink = p.get();
    auto q = std::unique_ptr<double[]>(new (std::nothrow) double[16]);
    g_sink = q.get();
  });
  CHECK(aligned.news == 2);
  CHECK(aligned.deletes == 2);
  CHECK(aligned.eigen_mallocs == 0);
}

TEST_CASE("the Eigen guard sees a dynamic-size Eigen allocation", "[allocations]") {
  const Allocations a = allocations_during([] {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(64);
    g_sink = x.data();
  });
  CHECK(a.eigen_mallocs >= 1);
  CHECK(a.news == 0);  // Eigen uses std::malloc: the operator new counter alone would miss it
}

TEMPLATE_TEST_CASE("a controller update (output + advance) allocates nothing", "[allocations]",
                   float, double, Eigen::Vector4f, Eigen::Vector4d) {
  using V = TestType;
  using S = hosm::scalar_of<V>;
  const std::vector<V> sigma = sigma_sequence<V>();
  SECTION("eq. 14") { check_controller_updates(hosm::paper::eq14<V>(S(1e-3)), sigma); }
  SECTION("eq. 18") { check_controller_updates(hosm::paper::eq18<V>(S(1e-3)), sigma); }
  SECTION("eq. 19") { check_controller_updates(hosm::paper::eq19<V>(S(1e-3)), sigma); }
}

TEMPLATE_TEST_CASE("a sampled-data loop step allocates nothing", "[allocations]", float, double,
                   Eigen::Vector4f, Eigen::Vector4d) {
  using V = TestType;
  using S = hosm::scalar_of<V>;
  const S T = S(1e-3);
  SECTION("eq. 14, ideal actuator, Euler") {
    check_loop_steps(make_loop<V>(hosm::paper::eq14<V>(T), hosm::IdealActuator<V>{}, hosm::ExplicitEuler{}));
  }
  SECTION("eq. 14, ideal actuator, RK4") {
    check_loop_steps(make_loop<V>(hosm::paper::eq14<V>(T), hosm::IdealActuator<V>{}, hosm::RK4{}));
  }
  SECTION("eq. 18, eq. 17 actuator, Euler") {
    check_loop_steps(
        make_loop<V>(hosm::paper::eq18<V>(T), hosm::SecondOrderLag<V>{}, hosm::ExplicitEuler{}));
  }
  SECTION("eq. 19, eq. 17 actuator, RK4") {
    check_loop_steps(make_loop<V>(hosm::paper::eq19<V>(T), hosm::SecondOrderLag<V>{}, hosm::RK4{}));
  }
}

TEMPLATE_TEST_CASE("with_input_gain (scalar, diagonal, matrix b) allocates nothing", "[allocations]",
                   float, double, Eigen::Vector4f, Eigen::Vector4d) {
  using V = TestType;
  using S = hosm::scalar_of<V>;
  const std::vector<V> sigma = sigma_sequence<V>();
  SECTION("scalar b") {
    check_controller_updates(hosm::with_input_gain(hosm::paper::eq14<V>(S(1e-3)), S(2)), sigma);
  }
  if constexpr (!std::floating_point<V>) {
    SECTION("diagonal b") {
      check_controller_updates(
          hosm::with_input_gain(hosm::paper::eq14<V>(S(1e-3)), hosm::constant_signal<V>(S(0.5))),
          sigma);
    }
    SECTION("matrix b") {
      using M = Eigen::Matrix<S, hosm::channels_of<V>, hosm::channels_of<V>>;
      M b = M::Identity() * S(2);
      b(0, 1) = S(0.5);
      check_controller_updates(hosm::with_input_gain(hosm::paper::eq14<V>(S(1e-3)), b), sigma);
    }
  }
}

TEMPLATE_TEST_CASE("the per-channel fault paths allocate nothing", "[allocations]", float, double,
                   Eigen::Vector4f, Eigen::Vector4d) {
  using V = TestType;
  using S = hosm::scalar_of<V>;
  auto c = hosm::paper::eq14<V>(S(1e-3), S(1), S(0.01));
  std::vector<V> sigma(600, hosm::constant_signal<V>(S(0.1)));
  for (std::size_t k = 100; k < 150; ++k) hosm::channel(sigma[k], 0) = std::numeric_limits<S>::quiet_NaN();
  for (std::size_t k = 200; k < 260; ++k) hosm::channel(sigma[k], 0) = S(5);  // out of range
  for (std::size_t k = 300; k < 330; ++k) hosm::channel(sigma[k], 0) = std::numeric_limits<S>::max();
  std::vector<V> u(sigma.size(), hosm::zero_signal<V>());
  int statuses = 0;
  const Allocations a = allocations_during([&] {
    for (std::size_t k = 0; k < sigma.size(); ++k) {
      const auto result = c.compute(sigma[k]);
      u[k] = result.u;
      statuses += result.status == hosm::SampleStatus::out_of_range;
      c.commit(result, u[k]);
    }
  });
  require_none(a);
  CHECK(statuses == 50);  // 60 samples beyond the range, the first 10 (0.01 s) held
  CHECK(c.law_resets() == 0);
}

TEMPLATE_TEST_CASE("a loop step through a sensor chain allocates nothing", "[allocations]", float,
                   double, Eigen::Vector4f, Eigen::Vector4d) {
  using V = TestType;
  using S = hosm::scalar_of<V>;
  // noise, then an encoder's quantization, then a delay of 3 samples (sim/sensor.hpp)
  const auto sensor = hosm::sensor_chain(hosm::BoundedNoise<V>(S(1e-4), 7),
                                         hosm::Quantizer<V>(S(1e-5), hosm::QuantizerRounding::floor),
                                         hosm::SampleDelay<V, 3>{});
  using Sensor = std::remove_const_t<decltype(sensor)>;
  using Ctrl = decltype(hosm::paper::eq14<V>(S(1e-3)));
  check_loop_steps(hosm::SampledDataLoop<hosm::SlidingVariablePlant<V>, Ctrl, hosm::IdealActuator<V>,
                                         hosm::ExplicitEuler, Sensor>(
      hosm::SlidingVariablePlant<V>(hosm::constant_signal<V>(S(1))), hosm::paper::eq14<V>(S(1e-3)),
      hosm::IdealActuator<V>{}, 100, sensor));
}

// The baselines (PID, DiscreteLQR; issue 17): construction (the Riccati solve) may allocate, the
// updates and loop steps must not.
TEST_CASE("baselines: PID updates allocate nothing", "[controllers][allocations]") {
  using V = Eigen::Vector3f;
  auto scalar = hosm::sampled(hosm::PID<double>(2.0, 1.0, 0.1, 10.0), 1e-3);
  auto vec = hosm::sampled(hosm::PID<V, hosm::BackCalculation<float>>(2.0f, 1.0f, 0.1f, 10.0f,
                                                                      hosm::BackCalculation{0.2f}),
                           1e-3f);
  static_assert(noexcept(std::declval<hosm::PID<double>&>().output(
      std::declval<const hosm::Sample<double>&>())));
  static_assert(noexcept(std::declval<hosm::PID<double>&>().advance(
      std::declval<const hosm::Sample<double>&>(), 0.0)));
  double sum = 0.0;
  const Allocations a = allocations_during([&] {
    for (int k = 0; k < 500; ++k) {
      const double sigma = std::cos(0.01 * k);
      const auto result = scalar.compute(sigma);
      const double u = result.u;
      scalar.commit(result, u);
      const V s = V::Constant(static_cast<float>(sigma));
      const auto r = vec.compute(s);
      const V w = r.u;
      vec.commit(r, w.cwiseMin(V::Constant(0.5f)));
      sum += u + static_cast<double>(w[2]);
    }
  });
  require_none(a);
  CHECK(std::isfinite(sum));
  CHECK(scalar.sample_index() == 500);
}

TEST_CASE("baselines: DiscreteLQR updates and loop steps allocate nothing",
          "[controllers][allocations]") {
  const hosm::InvertedPendulumCart<double> plant({}, Eigen::Vector4d(0.0, 0.0, 0.1, 0.0));
  const hosm::DiscreteLQR<double, 4, 1> lqr(plant.upright_a_matrix(), plant.upright_b_matrix(),
                                            Eigen::Matrix4d::Identity(),
                                            Eigen::Matrix<double, 1, 1>::Constant(1.0), 1e-2);
  static_assert(noexcept(lqr.output(std::declval<const hosm::Sample<Eigen::Vector4d>&>())));
  auto controller = hosm::sampled(lqr, 1e-2);
  auto loop = hosm::make_loop<hosm::RK4>(plant, hosm::sampled(lqr, 1e-2),
                                         hosm::StateFeedbackInput<double, 4, 1>{}, 10);
  double sum = 0.0;
  const Allocations a = allocations_during([&] {
    for (int k = 0; k < 200; ++k) {
      const Eigen::Vector4d x = Eigen::Vector4d::Constant(std::sin(0.1 * k));
      const auto result = controller.compute(x);
      const Eigen::Vector4d u = result.u;
      controller.commit(result, u);
      sum += u[0];
      loop.step();
    }
  });
  require_none(a);
  CHECK(std::isfinite(sum));
  CHECK(loop.sample_index() == 200);
  CHECK(std::fabs(loop.plant_state()[2]) < 0.1);  // it ran and kept the pendulum up
}

// Levant's arbitrary-order laws (issue 17): an update with the order-(r − 1) differentiator,
// r = 3 and the largest r = 5, allocates nothing (the fault path included).
TEMPLATE_TEST_CASE("arbitrary-order HOSM: NestedHOSM and QuasiContinuousHOSM updates allocate "
                   "nothing",
                   "[controllers][allocations]", float, double, Eigen::Vector4f, Eigen::Vector4d) {
  using V = TestType;
  using S = hosm::scalar_of<V>;
  const std::vector<V> sigma = sigma_sequence<V>();
  const S T = S(1e-3);
  SECTION("nested, r = 3") {
    check_controller_updates(
        hosm::sampled(hosm::NestedHOSM<V, 3>({S(5), {S(1), S(2)}},
                                             hosm::LevantDifferentiator<V, 2>(S(20))),
                      T),
        sigma);
  }
  SECTION("nested, r = 5") {
    check_controller_updates(
        hosm::sampled(hosm::NestedHOSM<V, 5>({S(5), {S(1), S(2), S(3), S(4)}},
                                             hosm::LevantDifferentiator<V, 4>(S(20))),
                      T),
        sigma);
  }
  SECTION("quasi-continuous, r = 4") {
    check_controller_updates(
        hosm::sampled(hosm::QuasiContinuousHOSM<V, 4>({S(5), {S(0.5), S(1), S(3)}},
                                                      hosm::LevantDifferentiator<V, 3>(S(20))),
                      T),
        sigma);
  }
}

// Fixed-time SMC and hierarchical SMC on the overhead crane (issue 17 item 3): updates and a
// crane loop step allocate nothing.
TEMPLATE_TEST_CASE("FixedTimeSMC updates allocate nothing", "[controllers][allocations]", double,
                   Eigen::Vector4f) {
  using V = TestType;
  using S = hosm::scalar_of<V>;
  check_controller_updates(
      hosm::sampled(hosm::FixedTimeSMC<V>(S(1), S(1), S(0.5), S(0.5), S(1.5)), S(1e-3)),
      sigma_sequence<V>());
}

TEST_CASE("HierarchicalSMC updates and crane loop steps allocate nothing",
          "[controllers][allocations]") {
  const hosm::OverheadCrane<double> crane;
  const hosm::HierarchicalSMC<hosm::OverheadCrane<double>> law(
      crane, {0.5, 4.0, -1.0, 2.0, 0.5, 0.05, 1.0});
  static_assert(noexcept(law.output(std::declval<const hosm::Sample<Eigen::Vector4d>&>())));
  auto loop = hosm::make_loop<hosm::RK4>(crane, hosm::sampled(law, 1e-3),
                                         hosm::StateFeedbackInput<double, 4, 1>{}, 10);
  const Allocations a = allocations_during([&] {
    for (int k = 0; k < 200; ++k) loop.step();
  });
  require_none(a);
  CHECK(loop.sample_index() == 200);
  CHECK(loop.plant_state()[0] > 0.0);  // it ran: the cart moved towards the target
}
