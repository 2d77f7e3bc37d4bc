// Tests for hosm/controllers/adaptive_super_twisting.hpp: the adaptive-gain super-twisting law
// of Shtessel, Taleb & Plestan (2012), with gain bounds.

#include <hosm/analysis/steady_state.hpp>
#include <hosm/controllers/adaptive_super_twisting.hpp>
#include <hosm/controllers/linear.hpp>
#include <hosm/controllers/sampled_controller.hpp>
#include <hosm/controllers/sum.hpp>
#include <hosm/core/concepts.hpp>
#include <hosm/plants/sliding_variable_plant.hpp>
#include <hosm/sim/sampled_data_loop.hpp>

#include "../support/approx.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_exception.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace {
using hosm::AdaptiveSuperTwisting;
using hosm::Sample;
using hosm::test::close_to;
using P = hosm::AdaptiveSuperTwistingParameters<double>;

static_assert(hosm::ControlLaw<AdaptiveSuperTwisting<double>>);
static_assert(hosm::ControlLaw<AdaptiveSuperTwisting<float>>);
static_assert(hosm::ControlLaw<AdaptiveSuperTwisting<Eigen::Vector2d>>);

/// Gains of the convergence test and of examples/law_comparison: rate ω1·√(γ1/2) = 1/s,
/// ε = λ = 1 (β = 2α + 5, so the integral gain β/2 ≥ 2.5 > |df/dt|), μ = 1e-4, α ∈ [0.05, 20].
P paper_parameters() { return P{1.0, 2.0, 1.0, 1.0, 1e-4, 0.05, 1.0, 20.0, 0.05}; }

double sgn(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }
}  // namespace

TEST_CASE("AdaptiveSuperTwisting: output, v and alpha follow the closed form",
          "[controllers][asta]") {
  const P p{2.0, 8.0, 0.5, 1.0, 0.1, 0.2, 3.0, 1.0, 0.5};  // rate 2·√4 = 4/s
  AdaptiveSuperTwisting<double> law(p);
  const double T = 0.01;
  double alpha = 0.5, v = 0.0;
  const double sigmas[] = {0.5, 0.5, 0.05, -0.02, 0.0, 0.3};
  for (int k = 0; k < 6; ++k) {
    const double x = sigmas[k];
    const Sample<double> s{k, k * T, x, T};
    CAPTURE(k, x, alpha, v);
    REQUIRE_THAT(law.output(s),
                 close_to(-alpha * std::sqrt(std::fabs(x)) * sgn(x) + v, 1e-14, 1e-15));
    const double beta = 2 * p.epsilon * alpha + p.lambda + 4 * p.epsilon * p.epsilon;
    REQUIRE_THAT(law.beta(), close_to(beta, 1e-14));
    law.advance(s, 0.0);
    v -= T * beta / 2 * sgn(x);
    const double alpha_dot = alpha > p.alpha_min ? 4.0 * sgn(std::fabs(x) - p.mu) : p.eta;
    alpha = std::clamp(alpha + T * alpha_dot, p.alpha_min, p.alpha_max);
    REQUIRE_THAT(law.integral(), close_to(v, 1e-14, 1e-16));
    REQUIRE_THAT(law.alpha(), close_to(alpha, 1e-14));
  }
  law.reset();
  REQUIRE(law.alpha() == 0.5);
  REQUIRE(law.integral() == 0.0);
}

TEST_CASE("AdaptiveSuperTwisting: alpha stays within [alpha_min, alpha_max]",
          "[controllers][asta][bounds]") {
  const P p{10.0, 2.0, 1.0, 1.0, 0.01, 0.1, 1.0, 0.5, 0.1};  // rate 10/s
  AdaptiveSuperTwisting<double> law(p);
  for (int k = 0; k < 1000; ++k) {  // |σ| > μ: α grows, and saturates at α_max
    law.advance(Sample<double>{k, 0.0, 1.0, 1e-3}, 0.0);
    REQUIRE(law.alpha() <= p.alpha_max);
  }
  REQUIRE(law.alpha() == p.alpha_max);
  // |σ| < μ: α shrinks to α_min, and from there alternates: at α = α_m it grows by T·η (the
  // branch α ≤ α_m of the law), above α_m it shrinks by T·rate and is clamped back to α_m.
  int visits = 0;
  for (int k = 0; k < 1000; ++k) {
    const double previous = law.alpha();
    law.advance(Sample<double>{k, 0.0, 0.0, 1e-3}, 0.0);
    REQUIRE(law.alpha() >= p.alpha_min);
    if (previous == p.alpha_min) {
      ++visits;
      CAPTURE(k);
      REQUIRE(law.alpha() == p.alpha_min + 1e-3 * p.eta);
    } else if (previous > p.alpha_min) {
      REQUIRE(law.alpha() == std::max(p.alpha_min, previous - 1e-3 * 10.0));
    }
  }
  REQUIRE(visits >= 450);  // α_m about every other sample once there, never stuck at it
}

TEST_CASE("AdaptiveSuperTwisting: at alpha = alpha_min the gain grows at eta, also inside the "
          "band |sigma| <= mu (the branch is alpha > alpha_m, strict)",
          "[controllers][asta][bounds]") {
  // The adaptation law of Shtessel, Taleb & Plestan (2012): dα/dt = ω1·√(γ1/2)·sign(|σ| − μ) only for
  // α > α_m; at α = α_m the gain grows at η whatever σ is. A non-strict α ≥ α_m would pin α at
  // α_m for ever inside the band (the shrinking branch, clamped at α_m).
  const P p{10.0, 2.0, 1.0, 1.0, 0.01, 0.1, 3.0, 0.5, 0.1};  // α0 = α_m = 0.1, η = 3/s
  const double T = 1e-3;
  for (const double sigma : {0.0, 0.005, -0.005, 0.5}) {
    CAPTURE(sigma);
    AdaptiveSuperTwisting<double> law(p);
    REQUIRE(law.alpha() == p.alpha_min);
    law.advance(Sample<double>{0, 0.0, sigma, T}, 0.0);
    REQUIRE(law.alpha() == p.alpha_min + T * p.eta);
  }
  // Just above α_m, inside the band, the adaptive branch shrinks α (back to α_m, clamped).
  P above = p;
  above.alpha0 = p.alpha_min + 1e-6;
  AdaptiveSuperTwisting<double> law(above);
  law.advance(Sample<double>{0, 0.0, 0.0, T}, 0.0);
  REQUIRE(law.alpha() == p.alpha_min);
}

TEST_CASE("AdaptiveSuperTwisting: bad parameters are rejected, naming the parameter",
          "[controllers][asta][config]") {
  using Catch::Matchers::ContainsSubstring;
  using Catch::Matchers::MessageMatches;
  P p = paper_parameters();
  p.mu = 0.0;
  REQUIRE_THROWS_MATCHES(AdaptiveSuperTwisting<double>(p), std::invalid_argument,
                         MessageMatches(ContainsSubstring("'mu'")));
  p = paper_parameters();
  p.alpha0 = 100.0;
  REQUIRE_THROWS_MATCHES(AdaptiveSuperTwisting<double>(p), std::invalid_argument,
                         MessageMatches(ContainsSubstring("'alpha0'")));
  p = paper_parameters();
  p.alpha_max = 0.01;
  REQUIRE_FALSE(AdaptiveSuperTwisting<double>::check(p).ok());
  REQUIRE(AdaptiveSuperTwisting<double>::check(paper_parameters()).ok());
}

TEST_CASE("AdaptiveSuperTwisting: converges on the paper's plant and adapts its gain",
          "[controllers][asta][convergence]") {
  hosm::SlidingVariablePlant<double> plant(1.0);
  hosm::SampledDataLoop loop(
      plant,
      hosm::sampled(hosm::Linear<double>(10.0) + AdaptiveSuperTwisting<double>(paper_parameters()),
                    1e-3),
      100);
  std::vector<double> sigma;
  double alpha_max_seen = 0.0;
  loop.run(20.0, [&](const auto& s) {
    sigma.push_back(s.sigma);
    alpha_max_seen = std::max(alpha_max_seen, s.controller.law().template term<1>().alpha());
  });
  const double acc = hosm::analysis::max_abs_second_half(sigma);
  CAPTURE(acc, alpha_max_seen);
  // The gain grows while |σ| > μ (reaching phase) and falls back inside |σ| ≤ μ, so σ is held
  // at a few μ rather than at the O(T²) of a worst-case super-twisting design.
  REQUIRE(acc < 5 * paper_parameters().mu);
  REQUIRE(alpha_max_seen > 0.2);
  REQUIRE(alpha_max_seen < paper_parameters().alpha_max);
}
