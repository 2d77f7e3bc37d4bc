// The README's "Real plants" example, compiled and run (it must stay correct).
#include <hosm/hosm.hpp>

#include <catch2/catch_test_macros.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {
using namespace hosm;

struct DcMotor {  // full state (θ, ω) as the measured output
  using scalar_type = double;
  using state_type = Eigen::Vector2d;
  using input_type = double;  // τ
  using output_type = Eigen::Vector2d;
  double J = 0.5, b_f = 0.2;
  state_type initial_state() const { return state_type::Zero(); }
  state_type derivative(double t, const state_type& x, double tau) const {
    return state_type(x[1], (-b_f * x[1] + tau + 0.5 * std::sin(2 * t)) / J);
  }
  output_type output(double, const state_type& x) const { return x; }
};
}  // namespace

TEST_CASE("README: the DC motor with input gain, full state, RK4 and logging", "[readme]") {
  auto plant = with_surface(DcMotor{}, LinearSurface<double, 2>({5.0}), SineReference<double>{});
  auto controller = with_input_gain(paper::eq14<double>(1e-3), 1.0 / 0.5);
  auto loop = make_loop<RK4>(plant, controller, IdealActuator<double>{}, 100);

  std::FILE* log = std::tmpfile();
  REQUIRE(log != nullptr);
  int lines = 0;
  double tracking = 0.0;
  loop.run(10.0, [&](const auto& s) {
    const auto& observer = loop.controller().law().get<SuperTwistingObserver<double>>();
    std::fprintf(log, "%g,%g,%g,%g,%s\n", s.time, s.sigma, s.u, observer.estimate(),
                 to_string(s.result.status));
    ++lines;
    if (s.time >= 5.0) tracking = std::max(tracking, std::abs(s.plant_state[0] - std::sin(s.time)));
  });
  std::fclose(log);
  CHECK(lines == 10000);
  CHECK(tracking < 0.05);
  CHECK(loop.controller().fault_count() == 0);
}

// The README's "Run-time gains and state" example, compiled and run.
TEST_CASE("README: run-time gains and state", "[readme]") {
  auto c = paper::eq14<double>(1e-3);  // Linear + SmoothPI + DisturbanceCompensation
  double sigma = 0.5;
  const auto sample = [&](int k) {  // dσ/dt = f + u, one Euler step of the plant per sample
    const auto result = c.compute(sigma);
    const double u = result.u;
    c.commit(result, u);
    sigma += 1e-3 * (u + std::sin(1e-3 * k));
    return u;
  };
  for (int k = 0; k < 1000; ++k) sample(k);

  auto g = c.gains();                   // the sum's Gains: std::get<I>(g.terms) is term I's
  std::get<1>(g.terms).alpha0 = 8.0;    // SmoothPI's α0
  const auto before = c.state();
  REQUIRE(c.set_gains(g).ok());         // validated, then replaced; every state kept
  CHECK(c.state() == before);

  std::get<1>(g.terms).alpha1 = -1.0;
  const hosm::ConfigStatus rejected = c.set_gains(g);  // nothing changes
  CHECK(rejected.message() == "hosm::SmoothPI: parameter 'alpha1' must be finite and > 0, got -1");
  CHECK(std::get<1>(c.gains().terms).alpha1 == 0.05);

  const auto snapshot = c.state();      // a plain struct: every state, counter and status
  const double sigma_then = sigma;
  double u_first = 0.0;
  for (int k = 1000; k < 2000; ++k) u_first = sample(k);
  c.set_state(snapshot);                // back to sample 1000
  sigma = sigma_then;
  double u_again = 0.0;
  for (int k = 1000; k < 2000; ++k) u_again = sample(k);
  CHECK(u_again == u_first);            // bit for bit
  CHECK(c.sample_index() == 2000);
}

// The README's "Per-channel gains" example, compiled and run.
TEST_CASE("README: per-channel gains", "[readme]") {
  using Eigen::Vector3d;
  // rho1 one per channel, rho0 one for all three channels.
  const SuperTwisting<Vector3d> st({.rho1 = Vector3d(1.5, 2.0, 2.5), .rho0 = 1.1});
  auto c = sampled(Linear<Vector3d>{10.0} + st, 1e-3);
  CHECK(std::get<1>(c.gains().terms).rho1[2] == 2.5);
  CHECK(std::get<1>(c.gains().terms).rho0[2] == 1.1);

  // Channel 1 is the scalar controller with channel 1's gains, bit for bit.
  auto one =
      sampled(Linear<double>{10.0} + SuperTwisting<double>({.rho1 = 2.0, .rho0 = 1.1}), 1e-3);
  Vector3d sigma(0.5, -0.3, 0.2);
  double sigma1 = -0.3;
  bool same = true;
  for (int k = 0; k < 500; ++k) {
    const auto r = c.compute(sigma);
    const auto r1 = one.compute(sigma1);
    same = same && r.u[1] == r1.u;
    c.commit(r, r.u);
    one.commit(r1, r1.u);
    sigma += 1e-3 * (r.u + Vector3d::Constant(std::sin(1e-3 * k)));
    sigma1 += 1e-3 * (r1.u + std::sin(1e-3 * k));
  }
  CHECK(same);

  // A bad gain on one channel: rejected, naming the channel; nothing changes.
  auto g = c.gains();
  std::get<1>(g.terms).rho1 = Vector3d(1.5, -2.0, 2.5);
  const hosm::ConfigStatus rejected = c.set_gains(g);
  CHECK(rejected.message() ==
        "hosm::SuperTwisting: parameter 'rho1' (channel 1) must be finite and > 0, got -2");
  CHECK(std::get<1>(c.gains().terms).rho1[1] == 2.0);
}
