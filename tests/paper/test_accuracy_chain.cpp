// The mechanism behind the smooth law's asymptotic accuracy order (issue 18), with the
// library's own components:
//  - the cubic law of the PI loop: with exact compensation and a residual ε = ε0·sin ωt,
//    max|σ| = (ε0·ω/α0)³ while the integral follows ε (ω ≲ α0^¾·ε0^−½), σ ≈ ε0/ω beyond;
//  - filter stage 1 (super-twisting filter, eq. 16) turns a zero-mean chattering input of
//    amplitude O(T) into an O(T) bias: it tracks the median, not the mean;
//  - the loop from the observer to σ is one-way: the residual ε = f̄ − f̂_smooth, recorded
//    and replayed into the PI + linear loop with exact compensation, reproduces σ, and ε
//    barely depends on the feedback law.
// Plus the accuracy_chain measures themselves (definitions, scenario checks).

#include "hosm/controllers/linear.hpp"
#include "hosm/controllers/sampled_controller.hpp"
#include "hosm/controllers/smooth_pi.hpp"
#include "hosm/controllers/sum.hpp"
#include "hosm/filters/super_twisting_filter.hpp"
#include "hosm/paper/accuracy_chain.hpp"
#include "hosm/paper/laws.hpp"
#include "hosm/plants/sliding_variable_plant.hpp"
#include "hosm/core/explicit_euler.hpp"
#include "hosm/sim/rk4.hpp"
#include "hosm/sim/sampled_data_loop.hpp"

#include <catch2/catch_test_macros.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace {

namespace hp = hosm::paper;
using S = double;

constexpr S alpha1 = 0.05;  // eq. (14)'s PI gains
constexpr S alpha0 = 5.0;

/// A residual disturbance ε0·sin ωt: what is left of f after exact compensation.
struct InjectedResidual {
  S eps0 = 0;
  S omega = 0;
  [[nodiscard]] S operator()(S, S t) const noexcept { return eps0 * std::sin(omega * t); }
};

/// The PI + linear part of eq. (14), alone: the loop under exact compensation.
[[nodiscard]] auto pi_loop_controller(S T, S a0 = alpha0) {
  return hosm::sampled(hosm::Linear<S>(10) + hosm::SmoothPI<S>(alpha1, a0), T);
}

/// max|σ| over the second half of a run of the PI loop with residual ε0·sin ωt, σ(0) = 0.
[[nodiscard]] S pi_loop_max_sigma(S eps0, S omega, S T, S tf) {
  using P = hosm::SlidingVariablePlant<S, InjectedResidual>;
  auto c = pi_loop_controller(T);
  hosm::SampledDataLoop<P, decltype(c), hosm::IdealActuator<S>, hosm::RK4> loop(
      P(0.0, InjectedResidual{eps0, omega}), c, 4);
  S m = 0;
  loop.run(tf, [&](const auto& s) {
    if (s.time >= tf / 2) m = std::fmax(m, std::fabs(s.sigma));
  });
  return m;
}

/// A closed-loop run with the paper's observer and cascade: σ_k for k = 0..K (σ_K after the
/// last sample) and the residual ε_k = f̄_k − f̂_smooth,k, f̄_k = (σ_{k+1} − σ_k)/T − u_k.
struct ClosedLoopRecord {
  std::vector<S> sigma;
  std::vector<S> eps;
};

template <class Law>
[[nodiscard]] ClosedLoopRecord record_closed_loop(Law law, S T, S tf) {
  using P = hosm::SlidingVariablePlant<S>;
  using C = hosm::SampledController<Law>;
  hosm::SampledDataLoop<P, C, hosm::IdealActuator<S>, hosm::RK4> loop(P(1.0), C(std::move(law), T),
                                                                      2);
  ClosedLoopRecord r;
  std::vector<S> u, smooth;
  loop.run(tf, [&](const auto& s) {
    r.sigma.push_back(s.sigma);
    u.push_back(s.u);
    smooth.push_back(s.controller.law().template term<2>().smooth_estimate());
  });
  r.sigma.push_back(loop.plant_state());
  r.eps.reserve(r.sigma.size());
  for (std::size_t k = 0; k + 1 < r.sigma.size(); ++k)
    r.eps.push_back((r.sigma[k + 1] - r.sigma[k]) / T - u[k] - smooth[k]);
  return r;
}

/// ε replayed as a disturbance held over each sample interval: ε_k on [t_k, t_{k+1}).
struct ReplayedResidual {
  const std::vector<S>* eps = nullptr;
  S T = 0;
  [[nodiscard]] S operator()(S, S t) const noexcept {
    return (*eps)[static_cast<std::size_t>(std::floor(t / T + 1e-6))];
  }
};

/// σ_k of the PI + linear loop (exact compensation) driven by a replayed ε. Euler with one
/// sub-step: the replayed right-hand side is constant over each interval, so that is exact.
[[nodiscard]] std::vector<S> replay(const std::vector<S>& eps, S T, S tf) {
  using P = hosm::SlidingVariablePlant<S, ReplayedResidual>;
  auto c = pi_loop_controller(T);
  hosm::SampledDataLoop<P, decltype(c), hosm::IdealActuator<S>, hosm::ExplicitEuler> loop(
      P(1.0, ReplayedResidual{&eps, T}), c, 1);
  std::vector<S> sigma;
  loop.run(tf, [&](const auto& s) { sigma.push_back(s.sigma); });
  return sigma;
}

[[nodiscard]] S max_abs_from(const std::vector<S>& x, std::size_t begin, std::size_t end) {
  S m = 0;
  for (std::size_t k = begin; k < end; ++k) m = std::fmax(m, std::fabs(x[k]));
  return m;
}

[[nodiscard]] S max_abs_diff_from(const std::vector<S>& a, const std::vector<S>& b,
                                  std::size_t begin, std::size_t end) {
  S m = 0;
  for (std::size_t k = begin; k < end; ++k) m = std::fmax(m, std::fabs(a[k] - b[k]));
  return m;
}

}  // namespace

TEST_CASE("cubic law: a residual eps0 sin(wt) under exact compensation gives (eps0 w/alpha0)^3",
          "[paper][accuracy][mechanism]") {
  // In the range w < alpha0^(3/4) eps0^(-1/2) (about 106 rad/s for eps0 = 1e-3, 33 for
  // 1e-2), at T = 1e-4 where the sampled PI's own limit cycle is far below.
  struct Case {
    S eps0, omega;
  };
  for (const Case c : {Case{1e-3, 2 * std::numbers::pi}, Case{1e-3, 20.0}, Case{1e-2, 3.0}}) {
    const S tf = std::fmax(4.0, 8 * 2 * std::numbers::pi / c.omega);
    const S measured = pi_loop_max_sigma(c.eps0, c.omega, 1e-4, tf);
    const S predicted = std::pow(c.eps0 * c.omega / alpha0, 3);
    INFO("eps0 " << c.eps0 << ", omega " << c.omega << ": max|sigma| " << measured
                 << ", (eps0 omega/alpha0)^3 = " << predicted);
    CHECK(std::fabs(measured / predicted - 1.0) < 0.05);
  }
  SECTION("beyond the range the integral cannot follow: sigma ~ eps0/w") {
    const S eps0 = 1e-3, omega = 1000.0;  // 10x the range's end
    const S measured = pi_loop_max_sigma(eps0, omega, 1e-5, 0.5);
    INFO("max|sigma| " << measured << ", eps0/omega " << eps0 / omega);
    CHECK(std::fabs(measured / (eps0 / omega) - 1.0) < 0.1);
    CHECK(measured < 1e-3 * std::pow(eps0 * omega / alpha0, 3));
  }
}

TEST_CASE("filter stage 1 turns zero-mean chattering of amplitude O(T) into an O(T) bias",
          "[paper][accuracy][mechanism]") {
  // x_k = c + kappa*T*p_k, p = (2, -1, -1) repeating: mean 0, median -1. The super-twisting
  // filter (eq. 16, stage 1) settles where sign(x - z3) averages to zero, at the median: a
  // bias of -kappa*T, where a linear filter would have none.
  const std::array<S, 3> pattern{2, -1, -1};
  const S c = 0.5, kappa = 4;
  const auto bias = [&](S T, bool chatter) {
    hosm::SuperTwistingFilter<S> stage1{1.5, 2};  // the paper's lambda1 = 1.5, lambda0 = 2
    const auto K = static_cast<std::int64_t>(std::llround(20.0 / T));
    S sum = 0;
    std::int64_t n = 0;
    for (std::int64_t k = 0; k < K; ++k) {
      if (k >= K / 2) {
        sum += stage1.output() - c;
        ++n;
      }
      const S x = c + (chatter ? kappa * T * pattern[static_cast<std::size_t>(k % 3)] : 0.0);
      stage1.advance(x, T);
    }
    return sum / static_cast<S>(n);
  };
  for (const S T : {1e-3, 2.5e-4}) {
    INFO("T " << T);
    const S b = bias(T, true);
    CHECK(std::fabs(b / (-kappa * T) - 1.0) < 0.05);  // the median, -kappa*T
    CHECK(std::fabs(bias(T, false)) < 1e-6 * kappa * T);  // no chattering, no bias
  }
  // O(T): a quarter of T, a quarter of the bias.
  CHECK(std::fabs(bias(1e-3, true) / bias(2.5e-4, true) / 4.0 - 1.0) < 0.05);
}

TEST_CASE("the loop from the observer to sigma is one-way: a replayed residual reproduces sigma",
          "[paper][accuracy][mechanism]") {
  // In the asymptotic range (T = 1.25e-4). At T >= 5e-4 the sampled PI's cube root makes
  // the limit cycle sensitive: the replay then diverges from the original after a few
  // seconds while keeping its size.
  const S T = 1.25e-4, tf = 10;
  const ClosedLoopRecord a = record_closed_loop(hp::eq14_law<S>(), T, tf);
  const std::size_t K = a.eps.size();
  const std::size_t h = hosm::analysis::second_half_begin(K);
  const S sigma_a = max_abs_from(a.sigma, h, K);
  REQUIRE(sigma_a > 0.0);

  SECTION("replaying eq. 14's own residual into the PI + linear loop gives back its sigma") {
    const std::vector<S> sigma_r = replay(a.eps, T, tf);
    REQUIRE(sigma_r.size() == K);
    INFO("max|sigma| " << sigma_a << ", max|sigma_replay - sigma| "
                       << max_abs_diff_from(sigma_r, a.sigma, h, K));
    CHECK(max_abs_diff_from(sigma_r, a.sigma, h, K) <= 1e-6 * sigma_a);
  }
  SECTION("the residual barely depends on the feedback: eq. 14 with alpha0 halved") {
    const ClosedLoopRecord b = record_closed_loop(
        hosm::Linear<S>{10} + hosm::SmoothPI<S>{alpha1, alpha0 / 2} + hp::paper_compensation<S>(),
        T, tf);
    REQUIRE(b.eps.size() == K);
    const S eps_a = max_abs_from(a.eps, h, K);
    const S sigma_b = max_abs_from(b.sigma, h, K);
    INFO("max|eps| " << eps_a << ", max|eps_b - eps_a| " << max_abs_diff_from(a.eps, b.eps, h, K)
                     << "; max|sigma| " << sigma_a << " vs " << sigma_b);
    CHECK(max_abs_diff_from(a.eps, b.eps, h, K) <= 1e-3 * eps_a);
    CHECK(sigma_b > 2 * sigma_a);  // while sigma itself depends on the feedback
    // So eq. 14's sigma follows from the other loop's residual.
    const std::vector<S> sigma_r = replay(b.eps, T, tf);
    const S sigma_r_max = max_abs_from(sigma_r, h, K);
    INFO("replayed from the other loop: max|sigma| " << sigma_r_max << ", max diff "
                                                     << max_abs_diff_from(sigma_r, a.sigma, h, K));
    CHECK(std::fabs(sigma_r_max / sigma_a - 1.0) < 0.02);
    CHECK(max_abs_diff_from(sigma_r, a.sigma, h, K) <= 0.05 * sigma_a);
  }
}

TEST_CASE("measure_chain: the quantities each law has, and the definitions",
          "[paper][accuracy]") {
  hp::RunSettings<S> r;
  r.sample_period = 1e-3;
  r.substeps = 2;
  r.tf = 4;
  const auto smooth = hp::measure_chain(hp::Scenario::smooth, r);
  for (const auto q : hp::chain_quantities) {
    INFO(hp::name(q));
    REQUIRE(smooth[q].has_value());
    CHECK((std::isfinite(*smooth[q]) && *smooth[q] > 0.0));
  }
  // The two stages split eps = (fbar - z3) + (z3 - z1); stage 2 is much the smaller.
  CHECK(*smooth[hp::ChainQuantity::stage2_error] < 0.2 * *smooth[hp::ChainQuantity::stage1_error]);
  // max|sigma| is the trace measure of the same run.
  const auto trace = hp::run_scenario<hosm::RK4>(hp::Scenario::smooth, r);
  CHECK(*smooth[hp::ChainQuantity::sigma] == hosm::analysis::max_abs_second_half(trace.sigma));
  S obs = 0;
  for (std::size_t k = hosm::analysis::second_half_begin(trace.size()); k < trace.size(); ++k)
    obs = std::fmax(obs, std::fabs(trace.f[k] - trace.f_hat[k]));
  CHECK(*smooth[hp::ChainQuantity::observer_error] == obs);

  const auto raw = hp::measure_chain(hp::Scenario::smooth_no_filter, r);
  CHECK(raw[hp::ChainQuantity::observer_error].has_value());
  CHECK(raw[hp::ChainQuantity::eps_rate].has_value());
  CHECK_FALSE(raw[hp::ChainQuantity::stage1_error].has_value());
  CHECK_FALSE(raw[hp::ChainQuantity::stage2_error].has_value());
  const auto st = hp::measure_chain(hp::Scenario::super_twisting, r);
  CHECK(st[hp::ChainQuantity::sigma].has_value());
  CHECK_FALSE(st[hp::ChainQuantity::observer_error].has_value());
  CHECK_THROWS_AS(hp::measure_chain(hp::Scenario::smooth_actuator, r), std::invalid_argument);
  r.substeps = 0;
  CHECK_THROWS_AS(hp::measure_chain(hp::Scenario::smooth, r), std::invalid_argument);
}

TEST_CASE("smooth_no_filter applies the raw observer estimate: u = eq. 14's PI + linear - f_hat",
          "[paper][scenarios]") {
  CHECK(hp::info(hp::Scenario::smooth_no_filter).name == "smooth_no_filter");
  CHECK(hp::info(hp::Scenario::smooth_no_filter).has_observer);
  hp::RunSettings<S> r;
  r.tf = 1;
  const auto tr = hp::run_scenario(hp::Scenario::smooth_no_filter, r);
  REQUIRE(tr.has_estimate());
  CHECK(tr.f_hat == tr.f_hat_smooth);
  // u_k = -10 sigma_k - 0.05 sig(sigma_k)^1/2 - 5 I_k - f_hat_k, I_0 = 0.
  const S s0 = tr.sigma[0];
  CHECK(std::fabs(tr.u[0] - (-10 * s0 - 0.05 * std::sqrt(s0) - tr.f_hat[0])) < 1e-12);
  // The same observer as eq. 14's: the first estimate agrees.
  const auto smooth = hp::run_scenario(hp::Scenario::smooth, r);
  CHECK(smooth.f_hat[0] == tr.f_hat[0]);
  CHECK(smooth.u[0] == -10 * s0 - 0.05 * std::sqrt(s0));  // f_smooth,0 = 0 there
  CHECK(tr.u[0] != smooth.u[0]);
  CHECK(std::fabs(tr.sigma.back()) < 0.05);
}
