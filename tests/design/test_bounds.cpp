// design::Bounds, design::check, design::Condition, design::Band (include/hosm/design/bounds.hpp).
#include <hosm/design/design.hpp>

#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace design = hosm::design;

namespace {
design::Bounds good() {
  design::Bounds b;
  b.L1 = 1.0;
  b.L2 = 2.0;
  b.T = 1e-3;
  return b;
}
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
}  // namespace

TEST_CASE("valid bounds pass; L2 is needed only where asked for") {
  CHECK(design::check(good(), {.L1 = true, .L2 = true}).ok());
  design::Bounds b = good();
  b.L2 = not_a_number;  // "not stated"
  CHECK(design::check(b, {.L1 = true, .L2 = false}).ok());
  const auto s = design::check(b, {.L1 = true, .L2 = true});
  REQUIRE_FALSE(s.ok());
  CHECK(std::string(s.parameter) == "L2");
  CHECK(s.message() == "hosm::design::Bounds: parameter 'L2' must be finite and > 0, got nan");
}

TEST_CASE("every invalid bound is named with its value") {
  struct Bad {
    const char* name;
    void (*set)(design::Bounds&, double);
    double value;
  };
  const Bad cases[] = {
      {"L1", [](design::Bounds& b, double v) { b.L1 = v; }, 0.0},
      {"L1", [](design::Bounds& b, double v) { b.L1 = v; }, -1.0},
      {"L1", [](design::Bounds& b, double v) { b.L1 = v; }, inf},
      {"L2", [](design::Bounds& b, double v) { b.L2 = v; }, -2.0},
      {"T", [](design::Bounds& b, double v) { b.T = v; }, 0.0},
      {"T", [](design::Bounds& b, double v) { b.T = v; }, not_a_number},
      {"mu", [](design::Bounds& b, double v) { b.mu = v; }, -1e-3},
      {"mu", [](design::Bounds& b, double v) { b.mu = v; }, inf},
      {"b_min", [](design::Bounds& b, double v) { b.b_min = v; }, 0.0},
      {"b_max", [](design::Bounds& b, double v) { b.b_max = v; }, 0.5},  // < b_min = 1
  };
  for (const Bad& c : cases) {
    design::Bounds b = good();
    c.set(b, c.value);
    const auto s = design::check(b, {.L1 = true, .L2 = true});
    INFO(c.name << " = " << c.value);
    REQUIRE_FALSE(s.ok());
    CHECK(std::string(s.parameter) == c.name);
    CHECK(std::string(s.component) == "design::Bounds");
    CHECK((s.value == c.value || (std::isnan(s.value) && std::isnan(c.value))));
  }
}

TEST_CASE("observed bounds divide by the smallest input gain") {
  design::Bounds b = good();
  b.b_min = 0.5;
  b.b_max = 2.0;
  CHECK(b.observed_L1() == 2.0);
  CHECK(b.observed_L2() == 4.0);
}

TEST_CASE("a condition's margin is relative, and an upper limit reads the other way") {
  const design::Condition lower{"rho0", "rho0 > C", "", 3.0, 2.0, true, false};
  CHECK(lower.holds());
  CHECK(lower.margin() == 0.5);
  const design::Condition equal_strict{"rho0", "rho0 > C", "", 2.0, 2.0, true, false};
  CHECK_FALSE(equal_strict.holds());
  const design::Condition equal_loose{"rho1", "rho1^2 >= x", "", 2.0, 2.0, false, false};
  CHECK(equal_loose.holds());
  const design::Condition upper{"k", "k*T < 2", "", 0.5, 2.0, true, true};
  CHECK(upper.holds());
  CHECK(upper.margin() == 3.0);
  const design::Condition broken{"k", "k*T < 2", "", 4.0, 2.0, true, true};
  CHECK_FALSE(broken.holds());
  CHECK(broken.margin() < 0.0);
}

TEST_CASE("a band is c*L*T^r") {
  const design::Band band{3.0, 2.0, 2.0, 1e-2, ""};
  CHECK(std::abs(band.value() - 6e-4) < 1e-18);
}

TEST_CASE("design bounds: L0 raises L1 and L2 to L0 per second (squared), never lowers them") {
  design::Bounds b = good();  // L1 = 1, L2 = 2, L0 not stated
  CHECK(b.observed_L0() == 0.0);
  CHECK(b.design_L1() == 1.0);
  CHECK(b.design_L2() == 2.0);
  b.L0 = 1.5;
  CHECK(b.design_L1() == 1.5);
  CHECK(b.design_L2() == 2.0);
  b.b_min = 0.5;
  CHECK(b.design_L1() == 3.0);
  CHECK(b.design_L2() == 4.0);
  b.L0 = -1.0;
  const auto s = design::check(b, {.L1 = true, .L2 = true});
  REQUIRE_FALSE(s.ok());
  CHECK(std::string(s.parameter) == "L0");
}
