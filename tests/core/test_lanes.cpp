// Tests of include/hosm/core/lanes.hpp: every operation on SIMD lanes gives, bit for bit,
// the scalar operation on each lane, for the values that stress them (signed zeros,
// subnormals, the extremes, ±Inf, NaN); and the block iteration visits every channel once.

#include <hosm/core/integral_clamp.hpp>
#include <hosm/core/lanes.hpp>
#include <hosm/core/math.hpp>
#include <hosm/core/sample.hpp>
#include <hosm/controllers/deadband.hpp>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

namespace {

template <class S>
std::vector<S> lane_values() {
  using L = std::numeric_limits<S>;
  std::vector<S> v{S(0),          -S(0),          S(1),           S(-1),
                   S(0.5),        S(-2.5),        S(1e-7),        S(-3e-6),
                   L::min(),      -L::min(),      L::denorm_min(), -L::denorm_min(),
                   L::max(),      -L::max(),      L::infinity(),  -L::infinity(),
                   L::quiet_NaN(), S(123.456),    S(-7e5),        L::epsilon()};
  return v;
}

/// Same value and same sign bit (so +0 and −0 differ), or both NaN (a NaN's payload is not
/// part of the contract).
template <class S>
bool same(S a, S b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return a == b && std::signbit(a) == std::signbit(b);
}

/// Runs op on lanes over every window of the value table and compares with ref per lane.
template <class S, class LaneOp, class ScalarOp>
void require_lanewise(LaneOp lane_op, ScalarOp ref) {
  const auto values = lane_values<S>();
  constexpr int W = hosm::lane_width<S>;
  for (std::size_t start = 0; start + W <= values.size(); ++start) {
    std::array<S, W> in{};
    for (int j = 0; j < W; ++j) in[static_cast<std::size_t>(j)] = values[start + static_cast<std::size_t>(j)];
    std::array<S, W> out{};
    lane_op(hosm::Lanes<S>::load(in.data())).store(out.data());
    for (std::size_t j = 0; j < W; ++j) {
      CAPTURE(start, j, in[j]);
      REQUIRE(same(out[j], ref(in[j])));
    }
  }
}

}  // namespace

#if HOSM_SSE2_LANES

TEMPLATE_TEST_CASE("Lanes: width and layout", "[core][lanes]", float, double) {
  using S = TestType;
  STATIC_REQUIRE(hosm::lane_width<S> == 16 / static_cast<int>(sizeof(S)));
  STATIC_REQUIRE(std::is_same_v<hosm::widest_lane<S>, hosm::Lanes<S>>);
  STATIC_REQUIRE(std::is_same_v<hosm::lane_scalar<hosm::Lanes<S>>, S>);
  STATIC_REQUIRE(std::is_same_v<hosm::lane_scalar<S>, S>);
  STATIC_REQUIRE(hosm::LaneType<hosm::Lanes<S>>);
  STATIC_REQUIRE_FALSE(hosm::LaneType<S>);
  STATIC_REQUIRE_FALSE(hosm::Signal<hosm::Lanes<S>>);
  // Default construction and broadcast.
  std::array<S, hosm::lane_width<S>> out{};
  hosm::Lanes<S>().store(out.data());
  for (const S x : out) CHECK(same(x, S(0)));
  hosm::broadcast<hosm::Lanes<S>>(S(-2.5)).store(out.data());
  for (const S x : out) CHECK(x == S(-2.5));
  CHECK(hosm::broadcast<S>(S(3)) == S(3));
}

TEMPLATE_TEST_CASE("Lanes: arithmetic is the scalar arithmetic lane by lane", "[core][lanes]",
                   float, double) {
  using S = TestType;
  using L = hosm::Lanes<S>;
  const S c = S(0.37);
  require_lanewise<S>([c](L x) { return x + L(c); }, [c](S x) { return x + c; });
  require_lanewise<S>([c](L x) { return x - L(c); }, [c](S x) { return x - c; });
  require_lanewise<S>([c](L x) { return L(c) - x; }, [c](S x) { return c - x; });
  require_lanewise<S>([c](L x) { return L(c) * x; }, [c](S x) { return c * x; });
  require_lanewise<S>([](L x) { return x * x; }, [](S x) { return x * x; });
  require_lanewise<S>([](L x) { return -x; }, [](S x) { return -x; });
  require_lanewise<S>(
      [c](L x) {
        L y = x;
        y += L(c);
        return y;
      },
      [c](S x) { return x + c; });
  require_lanewise<S>([](L x) { return hosm::abs(x); }, [](S x) { return std::fabs(x); });
}

TEMPLATE_TEST_CASE("Lanes: sign and the signed powers are the scalar ones lane by lane",
                   "[core][lanes]", float, double) {
  using S = TestType;
  using L = hosm::Lanes<S>;
  require_lanewise<S>([](L x) { return hosm::sign(x); }, [](S x) { return hosm::sign(x); });
  require_lanewise<S>([](L x) { return hosm::sig_half(x); },
                      [](S x) { return hosm::sig_half(x); });
  require_lanewise<S>([](L x) { return hosm::sig_third(x); },
                      [](S x) { return hosm::sig_third(x); });
  require_lanewise<S>([](L x) { return hosm::sig_two_thirds(x); },
                      [](S x) { return hosm::sig_two_thirds(x); });
}

TEMPLATE_TEST_CASE("Lanes: the integral clamp and the deadband are the scalar ones lane by lane",
                   "[core][lanes]", float, double) {
  using S = TestType;
  using L = hosm::Lanes<S>;
  const hosm::IntegralClamp<S> clamp{S(0.75)};
  require_lanewise<S>([&](L x) { return clamp(x); }, [&](S x) { return clamp(x); });
  require_lanewise<S>(
      [&](L x) {
        hosm::apply_clamp(clamp, x);
        return x;
      },
      [&](S x) {
        hosm::apply_clamp(clamp, x);
        return x;
      });
  const hosm::Deadband<S> deadband(S(2.5e-6));
  require_lanewise<S>([&](L x) { return deadband(x); }, [&](S x) { return deadband(x); });
  const hosm::Deadband<S> none(S(0));
  require_lanewise<S>([&](L x) { return none(x); }, [&](S x) { return none(x); });
}

TEMPLATE_TEST_CASE("Lanes: load_channels/store_channels and lane_sample address channels i…",
                   "[core][lanes]", float, double) {
  using S = TestType;
  using L = hosm::Lanes<S>;
  constexpr int W = hosm::lane_width<S>;
  using V = Eigen::Matrix<S, 2 * W + 1, 1>;
  V v;
  for (int i = 0; i < v.size(); ++i) v[i] = S(i);
  const L block = hosm::load_channels<L>(v, W);
  std::array<S, W> out{};
  block.store(out.data());
  for (int j = 0; j < W; ++j) CHECK(out[static_cast<std::size_t>(j)] == S(W + j));
  V w = V::Zero();
  hosm::store_channels(w, W + 1, block);
  for (int i = 0; i < w.size(); ++i) {
    CAPTURE(i);
    CHECK(w[i] == (i >= W + 1 && i < 2 * W + 1 ? S(i - 1) : S(0)));
  }
  CHECK(hosm::load_channels<S>(v, 2) == S(2));
  const hosm::Sample<V> s{5, S(0.005), v, S(1e-3)};
  const auto ls = hosm::lane_sample<L>(s, 1);
  ls.sigma.store(out.data());
  CHECK(ls.index == 5);
  CHECK(ls.period == S(1e-3));
  for (int j = 0; j < W; ++j) CHECK(out[static_cast<std::size_t>(j)] == S(1 + j));
}

#endif  // HOSM_SSE2_LANES

TEMPLATE_TEST_CASE("for_each_lane_block: every channel once, in order, blocks then the rest",
                   "[core][lanes]", float, double) {
  using S = TestType;
  constexpr int W = hosm::lane_width<S>;
  using V = Eigen::Matrix<S, 2 * W + 1, 1>;
  std::vector<int> starts;
  std::vector<int> widths;
  hosm::for_each_lane_block<V, true>([&]<class L>(int i) {
    starts.push_back(i);
    widths.push_back(std::is_same_v<L, S> ? 1 : W);
  });
  std::vector<int> expected_starts;
  std::vector<int> expected_widths;
  int next = 0;
  if (W > 1) {
    expected_starts = {0, W};
    expected_widths = {W, W};
    next = 2 * W;
  }
  for (; next < 2 * W + 1; ++next) {
    expected_starts.push_back(next);
    expected_widths.push_back(1);
  }
  CHECK(starts == expected_starts);
  CHECK(widths == expected_widths);
  // Without lanes (or for a scalar signal): channel by channel.
  starts.clear();
  hosm::for_each_lane_block<V, false>([&]<class L>(int i) {
    STATIC_REQUIRE(std::is_same_v<L, S>);
    starts.push_back(i);
  });
  CHECK(starts.size() == static_cast<std::size_t>(2 * W + 1));
  starts.clear();
  hosm::for_each_lane_block<S, true>([&]<class L>(int i) {
    STATIC_REQUIRE(std::is_same_v<L, S>);
    starts.push_back(i);
  });
  CHECK(starts == std::vector<int>{0});
}
