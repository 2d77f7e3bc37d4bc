// What holds for the accuracy order of the smooth law (issue 18), each claim a ctest. They
// replace the former claim "|sigma| = O(T^2) for the smooth law", which holds for neither
// range of T: over the paper's sweep (4e-3 ... 2.5e-4 s) the slope is about 3, a
// pre-asymptotic mix (tests/paper/test_scenarios.cpp checks it); below 2.5e-4 s it is about
// 1.5 with the paper's filter cascade and about 2 without it.
//
// The sweeps here are shorter than the accuracy_order program's (30 s runs instead of 60 s,
// the four periods 2.5e-4, 6.25e-5, 1.5625e-5, 3.9e-6 s; RK4, 2 sub-steps), and built with
// -O2 (tests/CMakeLists.txt). Measured (30 s): smooth 1.55, smooth_no_filter 2.04,
// super_twisting 2.00; observer error 0.99, stage 1 1.00, stage 2 1.50, max|d eps/dt| 0.65.
// The smooth law's bursts are modulated slowly, so its 30 s slope can move by about ±0.1.

#include "hosm/paper/accuracy_chain.hpp"

#include <catch2/catch_test_macros.hpp>

#include <array>
#include <span>
#include <vector>

namespace {

namespace hp = hosm::paper;
using S = double;

constexpr std::array<S, 4> asymptotic_periods{0.25e-3, 6.25e-5, 1.5625e-5, 3.90625e-6};

[[nodiscard]] hp::AsymptoticSettings test_settings() {
  hp::AsymptoticSettings a;
  a.tf = 30;
  a.substeps = 2;
  return a;
}

[[nodiscard]] hp::ChainSweep<S> sweep(hp::Scenario id) {
  return hp::chain_sweep<hosm::RK4, S>(id, std::span<const S>(asymptotic_periods), test_settings());
}

[[nodiscard]] S asymptotic_slope(const hp::ChainSweep<S>& w, hp::ChainQuantity q) {
  const auto& r = hp::asymptotic_ranges[1];
  const auto s = w.slope(q, r.T_min, r.T_max);
  REQUIRE(s.has_value());
  return *s;
}

void check_claims(const std::vector<hp::ChainSweep<S>>& sweeps) {
  const auto claims = hp::asymptotic_claims<S>(sweeps);
  REQUIRE_FALSE(claims.empty());
  for (const auto& c : claims) {
    INFO(c.paper_says << ": " << c.measure << " = " << c.measured << " " << hp::symbol(c.relation)
                      << " " << c.bound);
    CHECK(c.pass());
  }
}

}  // namespace

TEST_CASE("smooth law (14): asymptotic order about 1.5, below the paper's 2 (filter cascade)",
          "[paper][accuracy][asymptotic]") {
  const auto w = sweep(hp::Scenario::smooth);
  const S s = asymptotic_slope(w, hp::ChainQuantity::sigma);
  INFO("slope of max|sigma| over 3.9e-6 ... 2.5e-4 s: " << s);
  CHECK(s >= 1.2);
  CHECK(s <= 1.8);
  check_claims({w});
}

TEST_CASE("smooth law (14): the chain observer O(T), stage 1 O(T), stage 2 O(T^1.5), eps' O(T^1/2)",
          "[paper][accuracy][asymptotic]") {
  const auto w = sweep(hp::Scenario::smooth);
  const S obs = asymptotic_slope(w, hp::ChainQuantity::observer_error);
  const S st1 = asymptotic_slope(w, hp::ChainQuantity::stage1_error);
  const S st2 = asymptotic_slope(w, hp::ChainQuantity::stage2_error);
  const S rate = asymptotic_slope(w, hp::ChainQuantity::eps_rate);
  INFO("slopes: observer " << obs << ", stage 1 " << st1 << ", stage 2 " << st2
                           << ", max|d eps/dt| " << rate);
  CHECK((obs > 0.9 && obs < 1.1));
  CHECK((st1 > 0.9 && st1 < 1.1));
  CHECK((st2 > 1.3 && st2 < 1.7));
  CHECK((rate > 0.4 && rate < 0.75));
  // And the size: the observer's error is a few T, stage 1 keeps it (its bias).
  const S T = asymptotic_periods.back();
  CHECK(*w.measures.back()[hp::ChainQuantity::observer_error] < 10 * T);
  CHECK(*w.measures.back()[hp::ChainQuantity::stage1_error] > 1 * T);
}

TEST_CASE("eq. 14 with the raw observer estimate (no filter): asymptotic order about 2",
          "[paper][accuracy][asymptotic]") {
  const auto w = sweep(hp::Scenario::smooth_no_filter);
  const S s = asymptotic_slope(w, hp::ChainQuantity::sigma);
  INFO("slope " << s);
  CHECK(s >= 1.8);
  CHECK(s <= 2.2);
  check_claims({w});
}

TEST_CASE("eq. 14 with a Levant differentiator (n = 2) as the filter: order >= 1.9, smooth u",
          "[paper][accuracy][asymptotic]") {
  const auto w = sweep(hp::Scenario::smooth_levant_filter);
  const S s = asymptotic_slope(w, hp::ChainQuantity::sigma);
  INFO("slope " << s);
  CHECK(s >= 1.9);
  check_claims({w});
  // At the paper's settings (T = 1e-3, Euler, 100 sub-steps, 10 s): as accurate as the
  // paper's cascade, and u-dot without high-frequency content.
  const auto m = hp::measure(hp::run_scenario(hp::Scenario::smooth_levant_filter));
  const auto paper = hp::measure(hp::run_scenario(hp::Scenario::smooth));
  INFO("max|sigma| " << m.max_abs_sigma << " (paper's cascade " << paper.max_abs_sigma
                     << "), hf_fraction " << m.hf_fraction);
  CHECK(m.hf_fraction < 0.05);
  CHECK(m.max_abs_sigma <= paper.max_abs_sigma);
}

TEST_CASE("super-twisting (19): asymptotic order about 2", "[paper][accuracy][asymptotic]") {
  const auto w = sweep(hp::Scenario::super_twisting);
  const S s = asymptotic_slope(w, hp::ChainQuantity::sigma);
  INFO("slope " << s);
  CHECK(s >= 1.8);
  CHECK(s <= 2.2);
  check_claims({w});
}

TEST_CASE("the filter cascade still lowers |sigma| at every swept T, though it costs the order",
          "[paper][accuracy][asymptotic]") {
  // 1e-3 (the paper's T) to 7.8e-6 s; 30 s runs.
  constexpr std::array<S, 3> periods{1e-3, 6.25e-5, 7.8125e-6};
  const auto smooth =
      hp::chain_sweep<hosm::RK4, S>(hp::Scenario::smooth, std::span<const S>(periods), test_settings());
  const auto raw = hp::chain_sweep<hosm::RK4, S>(hp::Scenario::smooth_no_filter,
                                                 std::span<const S>(periods), test_settings());
  for (std::size_t i = 0; i < periods.size(); ++i) {
    const S a = *smooth.measures[i][hp::ChainQuantity::sigma];
    const S b = *raw.measures[i][hp::ChainQuantity::sigma];
    INFO("T " << periods[i] << ": smooth " << a << ", smooth_no_filter " << b);
    CHECK(a < b);
  }
  // The same check as accuracy_order prints (its slope claims need the full range: not here).
  const std::vector<hp::ChainSweep<S>> both{smooth, raw};
  bool found = false;
  for (const auto& c : hp::asymptotic_claims<S>(both)) {
    if (c.measure != "max over T of max|sigma| smooth / smooth_no_filter") continue;
    found = true;
    INFO(c.measure << " = " << c.measured);
    CHECK(c.pass());
    CHECK(c.measured < 0.9);
  }
  CHECK(found);
}
