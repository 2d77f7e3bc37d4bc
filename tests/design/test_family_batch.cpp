// hosm::design::family batches (experiments/include/hosm/design/family_batch.hpp), the C++ side of the
// Python batch scenario "smooth_designed": a drawn row gives the property test's run of that
// case bit for bit, the result does not depend on the thread count, and bad rows name the
// column.
#include "support/plant_family.hpp"

#include <hosm/design/family_batch.hpp>

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace family = hosm::design::family;
using Catch::Matchers::ContainsSubstring;

namespace {

constexpr std::size_t width = family::batch_columns.size();

std::size_t column(std::string_view name) {
  return family::batch_layout().index(name);
}

std::string error_of(const std::vector<double>& table) {
  try {
    family::check_batch(table, family::default_substeps);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a drawn family row is the property test's run of that case") {
  for (std::int64_t i = 0; i < 3; ++i) {
    const hosm::testing::FamilyCase c = hosm::testing::draw_family_case(1, i);
    const auto row = family::row_of(c);
    const family::BatchMetrics m = family::run_batch_row(row, family::default_substeps);
    const auto run = hosm::testing::run_smooth(c);
    const double band = hosm::design::smooth_controller(c.bounds).predicted_max_abs_sigma;
    INFO(c);
    REQUIRE(run.finite);
    CHECK(m.max_abs_sigma == run.max_abs_sigma);
    CHECK(m.predicted_max_abs_sigma == band);
    CHECK(m.inside == (run.max_abs_sigma <= band ? 1.0 : 0.0));
    CHECK(m.observer_converged == (run.observer_converged ? 1.0 : 0.0));
    CHECK(m.filter_converged == (run.filter_converged ? 1.0 : 0.0));
    CHECK(m.diverged == 0.0);
    // draw_rows writes the same row
    std::array<double, width> drawn{};
    family::draw_rows(1, i, drawn);
    for (std::size_t j = 0; j < width; ++j) CHECK(drawn[j] == row[j]);
  }
}

TEST_CASE("the default family row is inside its band") {
  const family::BatchMetrics m =
      family::run_batch_row(family::batch_defaults, family::default_substeps);
  CHECK(m.diverged == 0.0);
  CHECK(m.max_abs_sigma > 0.0);
  CHECK(m.max_abs_sigma <= m.predicted_max_abs_sigma);
  CHECK(m.inside == 1.0);
}

TEST_CASE("family batches do not depend on the thread count") {
  constexpr std::size_t rows = 5;
  std::vector<double> table(rows * width);
  family::draw_rows(7, 10, table);
  for (std::size_t i = 0; i < rows; ++i) table[i * width + column("tf")] = 1.0;
  std::vector<family::BatchMetrics> one(rows), three(rows);
  family::run_batch(table, family::default_substeps, one, 1);
  family::run_batch(table, family::default_substeps, three, 3);
  for (std::size_t i = 0; i < rows; ++i) {
    CHECK(one[i].max_abs_sigma == three[i].max_abs_sigma);
    CHECK(one[i].predicted_max_abs_sigma == three[i].predicted_max_abs_sigma);
    const auto alone = family::run_batch_row(
        std::span<const double>(table).subspan(i * width, width), family::default_substeps);
    CHECK(alone.max_abs_sigma == one[i].max_abs_sigma);
  }
}

TEST_CASE("bad family rows name the row and the column") {
  std::vector<double> table(2 * width);
  family::draw_rows(1, 0, table);
  REQUIRE(error_of(table).empty());
  auto bad = table;
  bad[width + column("a1")] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(error_of(bad), ContainsSubstring("row 1: ") && ContainsSubstring("'a1'"));
  bad = table;
  bad[column("L2")] = 0.0;
  CHECK_THAT(error_of(bad), ContainsSubstring("row 0: ") && ContainsSubstring("'L2'"));
  bad = table;
  bad[width + column("b")] = -1.0;
  CHECK_THAT(error_of(bad), ContainsSubstring("row 1: ") && ContainsSubstring("'b'"));
  bad = table;
  bad[column("b_max")] = 0.1;  // below b_min
  CHECK_THAT(error_of(bad), ContainsSubstring("'b_max'"));
  bad = table;
  bad[column("tf")] = -1.0;
  CHECK_THAT(error_of(bad), ContainsSubstring("'tf'"));
  bad = table;
  bad[column("L0")] = std::numeric_limits<double>::quiet_NaN();  // not stated: allowed
  CHECK(error_of(bad).empty());
  CHECK_THROWS_WITH(family::check_batch(std::vector<double>(width + 1), family::default_substeps),
                    ContainsSubstring("columns"));
  std::vector<family::BatchMetrics> out(1);
  CHECK_THROWS_AS(family::run_batch(table, family::default_substeps, out), std::invalid_argument);
}
