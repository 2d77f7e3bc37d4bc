// design::observer, design::filter_cascade, design::differentiator
// (include/hosm/design/components.hpp).
#include <hosm/design/design.hpp>
#include <hosm/hosm.hpp>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <string>

namespace design = hosm::design;

namespace {
design::Bounds bounds(double L1, double L2, double T, double b_min = 1.0, double b_max = 1.0) {
  design::Bounds b;
  b.L1 = L1;
  b.L2 = L2;
  b.T = T;
  b.b_min = b_min;
  b.b_max = b_max;
  return b;
}
bool near(double a, double b) { return std::abs(a - b) <= 1e-12 * std::abs(b); }
}  // namespace

TEST_CASE("observer gains: rho0 = 2*L1/b_min, rho1 = 1.1*sqrt(12*L1/b_min), both conditions hold") {
  for (const double L1 : {0.01, 1.0, 3.6, 250.0}) {
    const auto d = design::observer(bounds(L1, 1.0, 1e-3, 0.5, 2.0));
    const double C = L1 / 0.5;
    CHECK(near(d.C, C));
    CHECK(near(d.rho0, 2.0 * C));
    CHECK(near(d.rho1, 1.1 * std::sqrt(12.0 * C)));
    for (const auto& c : d.conditions) {
      INFO(c.text);
      CHECK(c.holds());
      CHECK(c.margin() > 0.2);
      CHECK(std::string(c.source).size() > 10);
    }
    CHECK(near(d.conditions[1].margin(), 0.21));  // 1.1² − 1
    CHECK(d.rule.enabled());
    CHECK(near(d.rule.tolerance, design::calibration::observer_error * (C + 1.0 / 0.5) * 1e-6));
    CHECK(d.rule.hold_samples == 50);  // 50 ms at T = 1 ms
  }
}

TEST_CASE("the paper's observer gains (3, 4) meet the conditions hosm checks, for L1 <= 1") {
  // A cross-check of the condition's formula on the paper's own eq. 15 gains.
  const double C = 1.0;
  CHECK(4.0 > C);
  CHECK(3.0 * 3.0 >= 4.0 * C * (4.0 + C) / (4.0 - C));
}

TEST_CASE("filter gains: lambda0 = 2*L2/b_min; for the DC motor's 3.6 the paper's 2 is too small") {
  const auto d = design::filter_cascade(bounds(2.4, 3.6, 1e-3));
  CHECK(near(d.lambda0, 7.2));
  CHECK(d.lambda0 > 3.6);
  CHECK(near(d.lambda1, 1.1 * std::sqrt(12.0 * 3.6)));
  CHECK(near(d.CJ, 3.6 + (2.0 / 3.0) * 0.04));
  CHECK(near(d.k2, 2.0 * d.CJ));
  for (const auto& c : d.conditions) {
    INFO(c.text);
    CHECK(c.holds());
  }
  // The paper's stage 1 (λ1 = 1.5, λ0 = 2) fails the same condition on this plant.
  const design::Condition paper{"lambda0", "", "", 2.0, d.C2, true};
  CHECK_FALSE(paper.holds());
}

TEST_CASE("designs that need L2 reject bounds without it, naming L2") {
  auto b = bounds(1.0, std::numeric_limits<double>::quiet_NaN(), 1e-3);
  CHECK(design::try_observer(b).ok());
  const auto r = design::try_filter_cascade(b);
  REQUIRE_FALSE(r.ok());
  CHECK(std::string(r.error().parameter) == "L2");
  CHECK_THROWS_AS(design::filter_cascade(b), std::invalid_argument);
  b.T = -1.0;
  const auto o = design::try_observer(b);
  REQUIRE_FALSE(o.ok());
  CHECK(std::string(o.error().parameter) == "T");
  CHECK(o.error().value == -1.0);
}

TEMPLATE_TEST_CASE("designed components are built with the gains and rules, float and double", "",
                   float, double, Eigen::Vector3d, Eigen::Vector4f) {
  using V = TestType;
  using S = hosm::scalar_of<V>;
  const auto b = bounds(1.5, 2.5, 2e-3);
  const auto od = design::observer(b);
  const auto o = od.template make<V>();
  CHECK(o.rho1() == static_cast<S>(od.rho1));
  CHECK(o.rho0() == static_cast<S>(od.rho0));
  const auto fd = design::filter_cascade(b);
  const auto f = fd.template make<V>();
  CHECK(f.first().lambda1() == static_cast<S>(fd.lambda1));
  CHECK(f.first().lambda0() == static_cast<S>(fd.lambda0));
  CHECK(f.second().k1() == static_cast<S>(fd.k1));
  CHECK(f.second().k2() == static_cast<S>(fd.k2));
  CHECK(f.second().manifold_gain() == static_cast<S>(0.2));
  CHECK(f.first().telemetry().convergence.tolerance == static_cast<S>(fd.stage_rule.tolerance));
  CHECK(f.second().telemetry().convergence.tolerance == static_cast<S>(fd.manifold_rule.tolerance));
  CHECK(o.telemetry().convergence.tolerance == static_cast<S>(od.rule.tolerance));
}

TEST_CASE("differentiator gains are lambda_{n-i} * L^((i+1)/(n+1)), as LevantDifferentiator's") {
  const double L = 7.0;
  const auto d2 = design::differentiator(2, L, 1e-3);
  const hosm::LevantDifferentiator<double, 2> ref{L};
  for (int i = 0; i <= 2; ++i) CHECK(near(d2.gains[static_cast<std::size_t>(i)], ref.gain(i)));
  CHECK(near(d2.gains[0], 2.0 * std::pow(L, 1.0 / 3.0)));  // λ_2 = 2 (Levant 2018 table)
  CHECK(near(d2.gains[2], 1.1 * L));                      // λ_0 = 1.1
  CHECK(near(d2.rule.tolerance, design::calibration::differentiator_innovation[2] * L * 1e-9));
  const auto made = d2.make<double, 2>();
  CHECK(made.gain(1) == ref.gain(1));
  CHECK(made.telemetry().convergence.tolerance == d2.rule.tolerance);
  // Without T: gains only, no monitor band.
  const auto d5 = design::differentiator(5, L);
  CHECK_FALSE(d5.rule.enabled());
  CHECK(near(d5.gains[5], 1.1 * L));
}

TEST_CASE("differentiator design rejects a bad order, L or T") {
  CHECK(std::string(design::try_differentiator(0, 1.0).error().parameter) == "n");
  CHECK(std::string(design::try_differentiator(8, 1.0).error().parameter) == "n");
  CHECK(std::string(design::try_differentiator(2, -1.0).error().parameter) == "L");
  CHECK(std::string(design::try_differentiator(2, 1.0, 0.0).error().parameter) == "T");
  CHECK(std::string(design::try_differentiator(2, 1.0, std::numeric_limits<double>::infinity())
                        .error()
                        .parameter) == "T");
  CHECK_THROWS_AS(design::differentiator(2, 0.0), std::invalid_argument);
}
