// Tests for hosm/paper/batch.hpp: a default row is the paper's scenario bit for bit, the
// result does not depend on the thread count, the parameters reach the run, and bad rows are
// rejected naming the row and the parameter.
//
// Runs are short (tf of a few seconds, 20 sub-steps) except where the paper's own settings are compared.

#include "hosm/paper/batch.hpp"

#include "hosm/core/explicit_euler.hpp"
#include "hosm/sim/rk4.hpp"

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_exception.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace hp = hosm::paper;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::MessageMatches;

namespace {

std::vector<double> default_row(hp::Scenario s) {
  const hp::BatchLayout l = hp::batch_layout(s);
  return {l.defaults.begin(), l.defaults.end()};
}

void set(std::vector<double>& row, hp::Scenario s, const char* name, double v) {
  const std::size_t i = hp::batch_layout(s).index(name);
  REQUIRE(i < row.size());
  row[i] = v;
}

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

}  // namespace

TEST_CASE("batch: a default row is run_scenario + measure, bit for bit") {
  for (const hp::Scenario s : {hp::Scenario::smooth, hp::Scenario::super_twisting_actuator,
                               hp::Scenario::smooth_actuator, hp::Scenario::first_order}) {
    INFO(hp::info(s).name);
    std::vector<double> row = default_row(s);
    set(row, s, "tf", 2.0);
    hp::RunSettings<double> settings = hp::paper_settings(s);
    settings.tf = 2.0;
    const hp::ScenarioMetrics<double> m = hp::measure(hp::run_scenario(s, settings));
    const hp::BatchMetrics b = hp::run_batch_row(s, row, 100);
    CHECK(b.max_abs_sigma == m.max_abs_sigma);
    CHECK(b.hf_fraction == m.hf_fraction);
    CHECK(b.mean_abs_dudot_change == m.mean_abs_dudot_change);
    CHECK(same(b.max_abs_estimation_error,
               m.max_abs_estimation_error.value_or(std::nan(""))));
  }
}

TEST_CASE("batch: RK4 default row equals run_scenario<RK4>") {
  const hp::Scenario s = hp::Scenario::super_twisting;
  std::vector<double> row = default_row(s);
  set(row, s, "tf", 1.0);
  hp::RunSettings<double> settings = hp::paper_settings(s);
  settings.tf = 1.0;
  settings.substeps = 20;
  const auto m = hp::measure(hp::run_scenario<hosm::RK4>(s, settings));
  const auto b = hp::run_batch_row<hosm::RK4>(s, row, 20);
  CHECK(b.max_abs_sigma == m.max_abs_sigma);
  CHECK(b.hf_fraction == m.hf_fraction);
}

TEST_CASE("batch: the result does not depend on the thread count; parameters matter") {
  const hp::Scenario s = hp::Scenario::smooth;
  const std::size_t width = hp::batch_layout(s).names.size();
  std::vector<double> table;
  for (int i = 0; i < 7; ++i) {
    std::vector<double> row = default_row(s);
    set(row, s, "tf", 1.0);
    set(row, s, "alpha0", 2.0 + i);
    set(row, s, "f_b", 0.5 + 0.1 * i);
    set(row, s, "noise", i % 2 == 0 ? 0.0 : 1e-6);
    set(row, s, "seed", static_cast<double>(i));
    table.insert(table.end(), row.begin(), row.end());
  }
  std::vector<hp::BatchMetrics> one(7), three(7);
  hp::run_batch(s, table, 20, std::span<hp::BatchMetrics>(one), 1);
  hp::run_batch(s, table, 20, std::span<hp::BatchMetrics>(three), 3);
  for (std::size_t i = 0; i < 7; ++i) {
    INFO("row " << i);
    CHECK(one[i].max_abs_sigma == three[i].max_abs_sigma);
    CHECK(one[i].hf_fraction == three[i].hf_fraction);
    CHECK(one[i].max_abs_estimation_error == three[i].max_abs_estimation_error);
    // Each row is its own run: a different row gives a different accuracy.
    if (i > 0) CHECK(one[i].max_abs_sigma != one[i - 1].max_abs_sigma);
    // And the same row again (same seed) gives the same numbers.
    const hp::BatchMetrics again =
        hp::run_batch_row(s, std::span<const double>(table).subspan(i * width, width), 20);
    CHECK(again.max_abs_sigma == one[i].max_abs_sigma);
  }
}

TEST_CASE("batch: measurement noise worsens the accuracy, and the seed selects the sequence") {
  const hp::Scenario s = hp::Scenario::super_twisting;
  std::vector<double> row = default_row(s);
  set(row, s, "tf", 6.0);
  const double clean = hp::run_batch_row(s, row, 20).max_abs_sigma;
  set(row, s, "noise", 1e-3);
  const double noisy = hp::run_batch_row(s, row, 20).max_abs_sigma;
  set(row, s, "seed", 1.0);
  const double other_seed = hp::run_batch_row(s, row, 20).max_abs_sigma;
  CHECK(noisy > 2.0 * clean);
  CHECK(other_seed != noisy);
}

TEST_CASE("batch: bad rows name the row and the parameter") {
  const hp::Scenario s = hp::Scenario::smooth;
  std::vector<double> good = default_row(s);
  set(good, s, "tf", 0.1);
  std::vector<double> bad = good;
  set(bad, s, "alpha1", -1.0);
  std::vector<double> table = good;
  table.insert(table.end(), bad.begin(), bad.end());
  std::vector<hp::BatchMetrics> out(2);
  CHECK_THROWS_MATCHES(hp::run_batch(s, table, 20, std::span<hp::BatchMetrics>(out)),
                       std::invalid_argument,
                       MessageMatches(ContainsSubstring("row 1: ") &&
                                      ContainsSubstring("parameter 'alpha1'")));
  set(bad, s, "alpha1", 0.05);
  set(bad, s, "seed", 0.5);
  CHECK_THROWS_MATCHES(hp::run_batch_row(s, bad, 20), std::invalid_argument,
                       MessageMatches(ContainsSubstring("parameter 'seed'")));
  set(bad, s, "seed", 0.0);
  set(bad, s, "T", 0.02);
  CHECK_THROWS_MATCHES(hp::run_batch_row(s, bad, 20), std::invalid_argument,
                       MessageMatches(ContainsSubstring("parameter 'T'")));
  CHECK_THROWS_AS(hp::run_batch_row(s, std::vector<double>(3, 1.0), 20), std::invalid_argument);
  std::vector<hp::BatchMetrics> wrong(3);
  CHECK_THROWS_AS(hp::run_batch(s, table, 20, std::span<hp::BatchMetrics>(wrong)),
                  std::invalid_argument);
}
