// Tests for hosm/paper/scenarios.hpp: the scenario table, the recorded trace, and the paper's
// Section VII claims as regression tests on the paper's settings (T = 1e-3 s, 100 sub-steps,
// σ(0) = 1, tf = 10 s for smooth and 20 s for the others), with Euler and with RK4.
//
// The bounds below are written out here on purpose (not read from paper_claims), so that a
// change to the header's claim list cannot silently loosen a test; one test also checks that
// the header's own list agrees (every claim PASS on the same measures).

#include "hosm/paper/scenarios.hpp"

#include "../support/approx.hpp"
#include "hosm/core/explicit_euler.hpp"
#include "hosm/sim/rk4.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_exception.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace hp = hosm::paper;
using hosm::test::close_to;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::MessageMatches;

namespace {

/// The measures of the four paper scenarios with integrator Integ, computed once per test
/// process (a claim test case runs its sections from the start each time).
template <class Integ>
const std::map<hp::Scenario, hp::ScenarioMetrics<double>>& paper_metrics() {
  static const auto metrics = [] {
    std::map<hp::Scenario, hp::ScenarioMetrics<double>> m;
    for (const hp::Scenario s : hp::paper_scenarios) m.emplace(s, hp::measure(hp::run_scenario<Integ>(s)));
    return m;
  }();
  return metrics;
}

template <class Integ>
void check_paper_claims() {
  const auto& m = paper_metrics<Integ>();
  const auto& smooth = m.at(hp::Scenario::smooth);
  const auto& st = m.at(hp::Scenario::super_twisting);
  const auto& smooth_act = m.at(hp::Scenario::smooth_actuator);
  const auto& st_act = m.at(hp::Scenario::super_twisting_actuator);
  INFO("integrator " << Integ::name);

  SECTION("smooth (Figs. 1-3): sigma ~1e-6, no chattering, f_smooth tracks f") {
    INFO("max|sigma| = " << smooth.max_abs_sigma << ", hf = " << smooth.hf_fraction);
    CHECK(smooth.max_abs_sigma <= 5e-6);
    CHECK(smooth.hf_fraction < 0.05);
    REQUIRE(smooth.max_abs_estimation_error.has_value());
    CHECK(*smooth.max_abs_estimation_error < 1e-2);
  }
  SECTION("super_twisting (Figs. 6-7): second-order accuracy, but du/dt chatters") {
    INFO("max|sigma| = " << st.max_abs_sigma << ", hf = " << st.hf_fraction);
    CHECK(st.max_abs_sigma <= 2e-5);
    CHECK(st.hf_fraction > 0.2);
    CHECK_FALSE(st.max_abs_estimation_error.has_value());
  }
  SECTION("with the actuator (Figs. 4-5, 8-9): super-twisting loses accuracy and chatters") {
    INFO("max|sigma| smooth_actuator = " << smooth_act.max_abs_sigma
                                          << ", super_twisting_actuator = " << st_act.max_abs_sigma
                                          << "; hf " << smooth_act.hf_fraction << ", "
                                          << st_act.hf_fraction);
    CHECK(st_act.max_abs_sigma >= 1.5 * smooth_act.max_abs_sigma);
    CHECK(st_act.hf_fraction > 0.2);
    CHECK(smooth_act.hf_fraction < 0.05);
  }
  SECTION("chattering measure (b) agrees: super-twisting's du/dt changes more per sample") {
    CHECK(st.mean_abs_dudot_change > 5.0 * smooth.mean_abs_dudot_change);
    CHECK(st_act.mean_abs_dudot_change > 2.0 * smooth_act.mean_abs_dudot_change);
  }
  SECTION("the header's claim list agrees: every claim PASS") {
    std::vector<hp::ScenarioOutcome<double>> outcomes;
    outcomes.reserve(m.size());
    for (const auto& [s, metrics] : m) outcomes.push_back({s, metrics});
    const auto claims = hp::paper_claims<double>(outcomes);
    CHECK(claims.size() == 8);
    for (const auto& c : claims) {
      INFO(c.figures << ": " << c.measure << " = " << c.measured << " "
                     << hp::symbol(c.relation) << " " << c.bound);
      CHECK(c.pass());
    }
  }
}

template <class Integ>
void check_accuracy_order() {
  INFO("integrator " << Integ::name);
  std::vector<hp::AccuracySweep<double>> sweeps;
  sweeps.reserve(hp::accuracy_scenarios.size());
  for (const hp::Scenario s : hp::accuracy_scenarios) sweeps.push_back(hp::accuracy_sweep<Integ>(s));
  for (const auto& w : sweeps) {
    INFO(hp::info(w.scenario).name << ": slope " << w.slope);
    REQUIRE(w.periods.size() == hp::accuracy_sweep_periods.size());
    REQUIRE(w.max_abs_sigma.size() == w.periods.size());
    // Every run settled to a finite, non-zero accuracy.
    for (const double a : w.max_abs_sigma) CHECK((std::isfinite(a) && a > 0.0));
  }
  const auto& smooth = sweeps[0];
  const auto& st = sweeps[1];
  const auto& first = sweeps[2];
  REQUIRE(smooth.scenario == hp::Scenario::smooth);
  REQUIRE(st.scenario == hp::Scenario::super_twisting);
  REQUIRE(first.scenario == hp::Scenario::first_order);
  // Over the paper's range the smooth law's slope is about 3: pre-asymptotic (the asymptotic
  // orders, 1.5 with the filter cascade and 2 without, are checked in
  // test_accuracy_asymptotic.cpp). Super-twisting: |sigma| ~ T^2 (Section IV).
  CHECK(smooth.slope >= 2.5);
  CHECK(smooth.slope <= 3.5);
  CHECK(st.slope >= 1.8);
  // The first-order law (4): its band is set by L and rho, not by T (Section III).
  CHECK(first.slope <= 1.3);
  // Halving T cuts super-twisting's |sigma| about fourfold at every step of the sweep.
  for (std::size_t i = 0; i + 1 < st.periods.size(); ++i)
    CHECK(st.max_abs_sigma[i] / st.max_abs_sigma[i + 1] > 3.0);
  // And the second-order laws beat the first-order one by orders of magnitude at T = 1e-3.
  CHECK(smooth.max_abs_sigma[2] < 1e-3 * first.max_abs_sigma[2]);
  CHECK(st.max_abs_sigma[2] < 1e-3 * first.max_abs_sigma[2]);
  for (const auto& c : hp::accuracy_claims<double>(sweeps)) CHECK(c.pass());
}

}  // namespace

TEST_CASE("scenario table: the paper's four scenarios, the first-order and the no-filter contrasts",
          "[paper][scenarios]") {
  CHECK(hp::info(hp::Scenario::smooth).name == "smooth");
  CHECK(hp::info(hp::Scenario::smooth_actuator).name == "smooth_actuator");
  CHECK(hp::info(hp::Scenario::super_twisting).name == "super_twisting");
  CHECK(hp::info(hp::Scenario::super_twisting_actuator).name == "super_twisting_actuator");
  CHECK(hp::info(hp::Scenario::first_order).name == "first_order");
  CHECK(hp::info(hp::Scenario::smooth_no_filter).name == "smooth_no_filter");
  for (const auto& i : hp::scenario_table) {
    CHECK(hp::info(i.id).name == i.name);  // the table is in the order of the enum
    CHECK(hp::scenario_from_name(i.name) == i.id);
  }
  CHECK_FALSE(hp::scenario_from_name("smoth").has_value());
  CHECK_FALSE(hp::scenario_from_name("").has_value());
  // The paper's run lengths: 10 s for Figs. 1-3, 20 s for the others.
  CHECK(hp::info(hp::Scenario::smooth).tf == 10.0);
  for (const hp::Scenario s : {hp::Scenario::smooth_actuator, hp::Scenario::super_twisting,
                               hp::Scenario::super_twisting_actuator})
    CHECK(hp::info(s).tf == 20.0);
  CHECK(hp::info(hp::Scenario::smooth).has_observer);
  CHECK(hp::info(hp::Scenario::smooth_actuator).has_observer);
  CHECK_FALSE(hp::info(hp::Scenario::super_twisting).has_observer);

  const hp::RunSettings<double> p = hp::paper_settings(hp::Scenario::super_twisting);
  CHECK(p.sample_period == 1e-3);
  CHECK(p.substeps == 100);
  CHECK(p.tf == 20.0);
  CHECK(p.sigma0 == 1.0);
  CHECK(p.check().ok());
}

TEST_CASE("run settings are validated and name the bad parameter", "[paper][scenarios]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  hp::RunSettings<double> r;
  r.sample_period = 0.0;
  CHECK(std::string(r.check().parameter) == "sample_period");
  r.sample_period = nan;
  CHECK(std::string(r.check().parameter) == "sample_period");
  r = {};
  r.substeps = 0;
  CHECK(std::string(r.check().parameter) == "substeps");
  r = {};
  r.tf = 3e-3;  // fewer than 4 samples: no second half to measure
  CHECK(std::string(r.check().parameter) == "tf");
  r.tf = std::numeric_limits<double>::infinity();
  CHECK(std::string(r.check().parameter) == "tf");
  r = {};
  r.sigma0 = nan;
  CHECK(std::string(r.check().parameter) == "sigma0");

  r = {};
  r.substeps = 0;
  REQUIRE_THROWS_MATCHES(hp::run_scenario(hp::Scenario::smooth, r), std::invalid_argument,
                         MessageMatches(ContainsSubstring("substeps")));
}

TEST_CASE("a recorded trace holds one value per sample t_k = k*T and is reserved before the run",
          "[paper][scenarios]") {
  hp::RunSettings<double> r;
  r.tf = 0.5;
  r.sigma0 = 0.5;
  const std::size_t K = 500;

  SECTION("smooth: observer estimates recorded, ideal actuator") {
    const auto tr = hp::run_scenario(hp::Scenario::smooth, r);
    REQUIRE(tr.size() == K);
    CHECK(tr.integrator == "euler");
    REQUIRE(tr.has_estimate());
    for (const auto* v : {&tr.t, &tr.sigma, &tr.u, &tr.u_act, &tr.f, &tr.f_hat, &tr.f_hat_smooth}) {
      CHECK(v->size() == K);
      CHECK(v->capacity() == K);  // reserved exactly once: no reallocation during the run
    }
    for (std::size_t k = 0; k < K; ++k) {
      CHECK(tr.t[k] == static_cast<double>(k) * 1e-3);  // integer sample counter, not t += T
      CHECK(tr.u_act[k] == tr.u[k]);
      CHECK_THAT(tr.f[k], close_to(std::exp(tr.sigma[k]) - 1.0 + std::sin(tr.t[k]), 1e-14, 1e-15));
    }
    CHECK(tr.sigma[0] == 0.5);
    CHECK(tr.f_hat_smooth[0] == 0.0);  // every controller state starts at 0
    CHECK_THAT(tr.f_hat[0], close_to(3.0 * std::sqrt(0.5), 1e-14, 0.0));  // 3 sig(e)^1/2, e = sigma0
    CHECK(std::fabs(tr.sigma[K - 1]) < 0.2 * tr.sigma[0]);  // -10 sigma pulls sigma in
  }
  SECTION("super_twisting_actuator: no observer, the lag delays the applied control") {
    const auto tr = hp::run_scenario<hosm::RK4>(hp::Scenario::super_twisting_actuator, r);
    REQUIRE(tr.size() == K);
    CHECK(tr.integrator == "rk4");
    CHECK_FALSE(tr.has_estimate());
    CHECK(tr.f_hat.empty());
    CHECK(tr.u_act[0] == 0.0);  // both lags start at 0
    CHECK(tr.u[0] != 0.0);
    CHECK(tr.u_act[1] != tr.u[1]);
  }
  SECTION("a run is deterministic: the same settings give the same trace") {
    const auto a = hp::run_scenario(hp::Scenario::super_twisting, r);
    const auto b = hp::run_scenario(hp::Scenario::super_twisting, r);
    CHECK(a.sigma == b.sigma);
    CHECK(a.u == b.u);
  }
}

TEST_CASE("measure() applies the analysis measures to the second half", "[paper][scenarios]") {
  hp::RunSettings<double> r;
  r.tf = 1.0;
  const auto tr = hp::run_scenario(hp::Scenario::smooth, r);
  const auto m = hp::measure(tr);
  CHECK(m.max_abs_sigma == hosm::analysis::max_abs_second_half(tr.sigma));
  CHECK(m.hf_fraction == hosm::analysis::chattering_hf_fraction(tr.u, 1e-3, 50.0));
  CHECK(m.mean_abs_dudot_change == hosm::analysis::chattering_mean_abs_dudot_change(tr.u, 1e-3));
  REQUIRE(m.max_abs_estimation_error.has_value());
  CHECK(*m.max_abs_estimation_error ==
        hosm::analysis::max_abs_error_second_half(tr.f, tr.f_hat_smooth));
  CHECK((m.hf_fraction >= 0.0 && m.hf_fraction <= 1.0));
}

TEST_CASE("float scenarios run and agree with double", "[paper][scenarios]") {
  hp::RunSettings<float> rf;
  rf.tf = 2.0f;
  hp::RunSettings<double> rd;
  rd.tf = 2.0;
  for (const hp::Scenario s : hp::paper_scenarios) {
    INFO(hp::info(s).name);
    const auto tf = hp::run_scenario<hosm::ExplicitEuler, float>(s, rf);
    const auto td = hp::run_scenario<hosm::ExplicitEuler, double>(s, rd);
    REQUIRE(tf.size() == 2000);
    const auto mf = hp::measure(tf);
    const auto md = hp::measure(td);
    INFO("max|sigma| float " << mf.max_abs_sigma << ", double " << md.max_abs_sigma);
    CHECK(std::isfinite(mf.max_abs_sigma));
    CHECK(mf.max_abs_sigma < 0.05f);  // from sigma(0) = 1 into a small band within 2 s
    CHECK_THAT(static_cast<double>(mf.max_abs_sigma), close_to(md.max_abs_sigma, 0.1, 1e-6));
  }
}

TEST_CASE("paper claims hold with Euler (the paper's integrator)", "[paper][scenarios][claims]") {
  check_paper_claims<hosm::ExplicitEuler>();
}

TEST_CASE("paper claims hold with RK4", "[paper][scenarios][claims]") {
  check_paper_claims<hosm::RK4>();
}

TEST_CASE("accuracy order with Euler, paper's range: smooth ~3, super-twisting >= 1.8, first order <= 1.3",
          "[paper][scenarios][accuracy]") {
  check_accuracy_order<hosm::ExplicitEuler>();
}

TEST_CASE("accuracy order with RK4, paper's range: smooth ~3, super-twisting >= 1.8, first order <= 1.3",
          "[paper][scenarios][accuracy]") {
  check_accuracy_order<hosm::RK4>();
}

TEST_CASE("claims are checked only for the scenarios that were run", "[paper][scenarios]") {
  const hp::ScenarioMetrics<double> fake{1e-6, 0.01, 0.1, 1e-3};
  const std::array<hp::ScenarioOutcome<double>, 1> one{{{hp::Scenario::smooth, fake}}};
  const auto claims = hp::paper_claims<double>(one);
  CHECK(claims.size() == 3);
  for (const auto& c : claims) CHECK(c.pass());
  const hp::ScenarioMetrics<double> bad{1e-5, 0.5, 1.0, 0.1};
  const std::array<hp::ScenarioOutcome<double>, 1> failing{{{hp::Scenario::smooth, bad}}};
  for (const auto& c : hp::paper_claims<double>(failing)) CHECK_FALSE(c.pass());
  CHECK(hp::holds(1.0, hp::Relation::less_equal, 1.0));
  CHECK_FALSE(hp::holds(1.0, hp::Relation::less, 1.0));
  CHECK(hp::holds(2.0, hp::Relation::greater, 1.0));
  CHECK_FALSE(hp::holds(1.0, hp::Relation::greater_equal, 1.5));
}
