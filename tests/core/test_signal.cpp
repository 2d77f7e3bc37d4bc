// Tests of include/hosm/core/signal.hpp: the Signal channel types and their helpers.

#include <hosm/core/signal.hpp>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <type_traits>

namespace {

/// A fixed-size m-channel signal of scalar S, or S itself for m = 1 ("scalar" case).
template <class S, int M>
using Channels = std::conditional_t<M == 1, S, Eigen::Matrix<S, M, 1>>;

template <class S, int M>
struct Shape {
  using scalar = S;
  static constexpr int m = M;
  using signal = Channels<S, M>;
};

}  // namespace

TEST_CASE("signal traits: scalar_of and channels_of", "[core][signal]") {
  STATIC_REQUIRE(std::is_same_v<hosm::scalar_of<double>, double>);
  STATIC_REQUIRE(std::is_same_v<hosm::scalar_of<float>, float>);
  STATIC_REQUIRE(std::is_same_v<hosm::scalar_of<Eigen::Vector3d>, double>);
  STATIC_REQUIRE(std::is_same_v<hosm::scalar_of<Eigen::Vector2f>, float>);
  STATIC_REQUIRE(std::is_same_v<hosm::scalar_of<Eigen::Matrix<float, 7, 1>>, float>);
  STATIC_REQUIRE(hosm::channels_of<double> == 1);
  STATIC_REQUIRE(hosm::channels_of<float> == 1);
  STATIC_REQUIRE(hosm::channels_of<Eigen::Matrix<double, 1, 1>> == 1);
  STATIC_REQUIRE(hosm::channels_of<Eigen::Vector3d> == 3);
  STATIC_REQUIRE(hosm::channels_of<Eigen::Vector4f> == 4);
  STATIC_REQUIRE(hosm::channels_of<Eigen::Matrix<double, 9, 1>> == 9);
  // Storage options do not matter: an unaligned fixed-size column is a Signal too.
  STATIC_REQUIRE(hosm::Signal<Eigen::Matrix<double, 3, 1, Eigen::DontAlign>>);
  STATIC_REQUIRE(hosm::channels_of<Eigen::Matrix<double, 3, 1, Eigen::DontAlign>> == 3);
}

TEST_CASE("Signal rejects integers, dynamic sizes, matrices and row vectors", "[core][signal]") {
  STATIC_REQUIRE_FALSE(hosm::Signal<int>);
  STATIC_REQUIRE_FALSE(hosm::Signal<long double*>);
  STATIC_REQUIRE_FALSE(hosm::Signal<Eigen::VectorXd>);
  STATIC_REQUIRE_FALSE(hosm::Signal<Eigen::Matrix2d>);
  STATIC_REQUIRE_FALSE(hosm::Signal<Eigen::RowVector3d>);
  STATIC_REQUIRE_FALSE(hosm::Signal<Eigen::Vector3i>);
  STATIC_REQUIRE_FALSE(hosm::Signal<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 4, 1>>);
}

TEMPLATE_TEST_CASE("zero_signal and constant_signal fill every channel", "[core][signal]",
                   (Shape<float, 1>), (Shape<double, 1>), (Shape<float, 3>),
                   (Shape<double, 3>), (Shape<double, 6>)) {
  using V = typename TestType::signal;
  using S = typename TestType::scalar;
  STATIC_REQUIRE(std::is_same_v<decltype(hosm::zero_signal<V>()), V>);
  const V z = hosm::zero_signal<V>();
  const V c = hosm::constant_signal<V>(S(-2.5));
  for (int i = 0; i < TestType::m; ++i) {
    CHECK(hosm::channel(z, i) == S(0));
    CHECK(hosm::channel(c, i) == S(-2.5));
  }
  CHECK(hosm::channels_of<V> == TestType::m);
}

TEMPLATE_TEST_CASE("channel reads and writes one channel", "[core][signal]", (Shape<float, 1>),
                   (Shape<double, 1>), (Shape<double, 4>)) {
  using V = typename TestType::signal;
  using S = typename TestType::scalar;
  V v = hosm::zero_signal<V>();
  for (int i = 0; i < TestType::m; ++i) hosm::channel(v, i) = S(i + 1);
  for (int i = 0; i < TestType::m; ++i) {
    const V& cv = v;
    CHECK(hosm::channel(cv, i) == S(i + 1));
  }
}

TEMPLATE_TEST_CASE("all_finite is false as soon as one channel is NaN or Inf", "[core][signal]",
                   (Shape<float, 1>), (Shape<double, 1>), (Shape<float, 3>),
                   (Shape<double, 3>), (Shape<double, 5>)) {
  using V = typename TestType::signal;
  using S = typename TestType::scalar;
  using L = std::numeric_limits<S>;
  const V good = hosm::constant_signal<V>(L::max());
  CHECK(hosm::all_finite(good));
  CHECK(hosm::all_finite(hosm::zero_signal<V>()));
  CHECK(hosm::all_finite(hosm::constant_signal<V>(L::denorm_min())));
  for (const S bad : {L::quiet_NaN(), L::infinity(), -L::infinity()}) {
    for (int i = 0; i < TestType::m; ++i) {
      V v = good;
      hosm::channel(v, i) = bad;
      INFO("channel " << i << " = " << bad);
      CHECK_FALSE(hosm::all_finite(v));
    }
  }
}

TEMPLATE_TEST_CASE("map_channels applies a scalar function channel by channel",
                   "[core][signal]", (Shape<float, 1>), (Shape<double, 1>),
                   (Shape<float, 3>), (Shape<double, 4>)) {
  using V = typename TestType::signal;
  using S = typename TestType::scalar;
  V a = hosm::zero_signal<V>();
  V b = hosm::zero_signal<V>();
  for (int i = 0; i < TestType::m; ++i) {
    hosm::channel(a, i) = S(i) - S(1.5);
    hosm::channel(b, i) = S(2 * i + 1);
  }
  const V unary = hosm::map_channels(a, [](S x) { return x * x + S(1); });
  const V binary = hosm::map_channels(a, b, [](S x, S y) { return x - S(2) * y; });
  STATIC_REQUIRE(std::is_same_v<std::remove_cvref_t<decltype(hosm::map_channels(
                                    a, [](S x) { return x; }))>,
                                V>);
  for (int i = 0; i < TestType::m; ++i) {
    const S x = hosm::channel(a, i);
    const S y = hosm::channel(b, i);
    CHECK(hosm::channel(unary, i) == x * x + S(1));
    CHECK(hosm::channel(binary, i) == x - S(2) * y);
  }
}

TEST_CASE("map_channels is noexcept exactly when the function is", "[core][signal]") {
  const auto nothrow = [](double x) noexcept { return x; };
  const auto may_throw = [](double x) { return x; };
  const Eigen::Vector3d v = Eigen::Vector3d::Ones();
  STATIC_REQUIRE(noexcept(hosm::map_channels(v, nothrow)));
  STATIC_REQUIRE_FALSE(noexcept(hosm::map_channels(v, may_throw)));
  STATIC_REQUIRE(noexcept(hosm::map_channels(1.0, nothrow)));
  CHECK(hosm::map_channels(v, nothrow) == v);
  CHECK(hosm::map_channels(v, may_throw) == v);
}

TEMPLATE_TEST_CASE("generate_channels and for_each_channel visit every channel index once, in "
                   "order",
                   "[core][signal]", (Shape<float, 1>), (Shape<double, 1>), (Shape<double, 3>),
                   (Shape<float, 64>)) {
  using V = typename TestType::signal;
  using S = typename TestType::scalar;
  const V v = hosm::generate_channels<V>([](int i) { return S(2 * i + 1); });
  STATIC_REQUIRE(std::is_same_v<decltype(hosm::generate_channels<V>([](int) { return S(0); })),
                                V>);
  int expected = 0;
  hosm::for_each_channel<V>([&](int i) {
    CHECK(i == expected);
    CHECK(hosm::channel(v, i) == S(2 * i + 1));
    ++expected;
  });
  CHECK(expected == TestType::m);
}

TEMPLATE_TEST_CASE("max_abs_channel is the largest |channel|, NaN as soon as one channel is NaN",
                   "[core][signal]", (Shape<float, 1>), (Shape<double, 1>), (Shape<double, 3>),
                   (Shape<double, 64>), (Shape<float, 5>)) {
  using V = typename TestType::signal;
  using S = typename TestType::scalar;
  using L = std::numeric_limits<S>;
  constexpr int m = TestType::m;
  V v = hosm::generate_channels<V>([](int i) { return S(i % 2 == 0 ? 1 : -1) * S(i) / S(8); });
  const S largest = S(m - 1) / S(8);
  CHECK(hosm::max_abs_channel(v) == largest);
  for (int j = 0; j < m; ++j) {
    CAPTURE(j);
    V w = v;
    hosm::channel(w, j) = -S(1000);
    CHECK(hosm::max_abs_channel(w) == S(1000));
    hosm::channel(w, j) = L::quiet_NaN();
    CHECK(std::isnan(hosm::max_abs_channel(w)));
    CHECK_FALSE(hosm::all_finite(w));
    hosm::channel(w, j) = -L::infinity();
    CHECK(hosm::max_abs_channel(w) == L::infinity());
    CHECK_FALSE(hosm::all_finite(w));
    hosm::channel(w, j) = L::max();
    CHECK(hosm::all_finite(w));
  }
}
