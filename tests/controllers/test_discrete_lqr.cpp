// DiscreteLQR (controllers/discrete_lqr.hpp): K against the closed-form root of the scalar
// DARE, the double integrator against the continuous LQR it tends to as T → 0, the DARE's
// residual and the closed-loop eigenvalues recomputed here (2×2 in closed form), closed loops in the sampled-data
// loop (double integrator, inverted pendulum on a cart), and the rejected designs.

#include "hosm/controllers/discrete_lqr.hpp"
#include "hosm/controllers/sampled_controller.hpp"
#include "hosm/core/config_error.hpp"
#include "hosm/plants/double_integrator.hpp"
#include "hosm/plants/inverted_pendulum_cart.hpp"
#include "hosm/sim/rk4.hpp"
#include "hosm/sim/sampled_data_loop.hpp"

#include <Eigen/Core>
#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

template <class S, int N, int M>
hosm::DiscreteLQR<S, N, M> make(const Eigen::Matrix<S, N, N>& a, const Eigen::Matrix<S, N, M>& b,
                                const Eigen::Matrix<S, N, N>& q, const Eigen::Matrix<S, M, M>& r,
                                S T) {
  return hosm::DiscreteLQR<S, N, M>(a, b, q, r, T);
}

template <class S, int N, int M>
hosm::ConfigStatus status_of(const Eigen::Matrix<S, N, N>& a, const Eigen::Matrix<S, N, M>& b,
                             const Eigen::Matrix<S, N, N>& q, const Eigen::Matrix<S, M, M>& r,
                             S T) {
  return hosm::DiscreteLQR<S, N, M>::check(a, b, q, r, T);
}

using M1 = Eigen::Matrix<double, 1, 1>;

}  // namespace

TEMPLATE_TEST_CASE("DiscreteLQR: scalar gain equals the closed-form root of the DARE",
                   "[controllers][lqr]", float, double) {
  using S = TestType;
  using Mat = Eigen::Matrix<S, 1, 1>;
  // dx/dt = a_c·x + b_c·u, a_c = 1 (unstable), b_c = 2, q = 3, r = 0.5, T = 0.1. ZOH:
  // a = e^{a_c T}, b = (e^{a_c T} − 1)/a_c·b_c. The scalar DARE p = q + a²p − a²b²p²/(r + b²p)
  // is b²p² + (r − q·b² − a²·r)·p − q·r = 0, whose positive root is the stabilizing one;
  // k = a·b·p/(r + b²p).
  const double ac = 1.0, bc = 2.0, q = 3.0, r = 0.5, T = 0.1;
  const double a = std::exp(ac * T);
  const double b = std::expm1(ac * T) / ac * bc;
  const double beta = r - q * b * b - a * a * r;
  const double p = (-beta + std::sqrt(beta * beta + 4.0 * b * b * q * r)) / (2.0 * b * b);
  const double k = a * b * p / (r + b * b * p);
  const auto lqr = make<S, 1, 1>(Mat::Constant(S(ac)), Mat::Constant(S(bc)), Mat::Constant(S(q)),
                                 Mat::Constant(S(r)), S(T));
  const double tol = std::is_same_v<S, float> ? 1e-6 : 1e-12;
  CHECK_THAT(static_cast<double>(lqr.discrete_a()(0, 0)), WithinRel(a, tol));
  CHECK_THAT(static_cast<double>(lqr.discrete_b()(0, 0)), WithinRel(b, tol));
  CHECK_THAT(static_cast<double>(lqr.riccati_solution()(0, 0)), WithinRel(p, tol));
  CHECK_THAT(static_cast<double>(lqr.gain()(0, 0)), WithinRel(k, tol));
  CHECK_THAT(static_cast<double>(lqr.closed_loop_spectral_radius()),
             WithinRel(std::fabs(a - b * k), std::is_same_v<S, float> ? 1e-5 : 1e-10));
  CHECK(lqr.closed_loop_spectral_radius() < S(1));
  CHECK(lqr.iterations() < 20);  // quadratic convergence
  // u = −K·x in the law's output.
  const hosm::Sample<Mat> s{0, S(0), Mat::Constant(S(2)), S(T)};
  CHECK_THAT(static_cast<double>(lqr.output(s)(0)), WithinRel(-2.0 * k, tol));
}

TEST_CASE("DiscreteLQR: stable plant with q = 0 needs no control", "[controllers][lqr]") {
  const auto lqr = make<double, 1, 1>(M1::Constant(-1.0), M1::Constant(1.0), M1::Constant(0.0),
                                      M1::Constant(1.0), 0.1);
  CHECK(lqr.gain()(0, 0) == 0.0);
  CHECK_THAT(lqr.closed_loop_spectral_radius(), WithinRel(std::exp(-0.1), 1e-12));
}

TEST_CASE("DiscreteLQR: the double integrator tends to the continuous LQR K = (1 sqrt3)",
          "[controllers][lqr]") {
  // Continuous LQR of ÿ = u, Q = I, R = 1: the CARE AᵀP + PA − PBBᵀP + Q = 0 gives
  // P = [[√3, 1], [1, √3]] (p12² = 1, 2·p12 = p22², p11 = p12·p22), K = BᵀP = (1, √3). The
  // discrete K of the same Q, R (scaling both by T does not change K) differs by O(T), and
  // T·P_d → P.
  using Design = hosm::DiscreteLQR<double, 2, 1>;
  const Eigen::Matrix2d q = Eigen::Matrix2d::Identity();
  const M1 r = M1::Constant(1.0);
  const Eigen::RowVector2d kc(1.0, std::sqrt(3.0));
  std::vector<double> errors;
  for (const double T : {1e-2, 5e-3, 2.5e-3}) {
    const Design lqr(hosm::DoubleIntegrator<double>::a_matrix(),
                     hosm::DoubleIntegrator<double>::b_matrix(), q, r, T);
    INFO("T = " << T);
    // A_d, B_d of the ZOH in closed form.
    CHECK_THAT(lqr.discrete_a()(0, 1), WithinRel(T, 1e-13));
    CHECK_THAT(lqr.discrete_b()(0, 0), WithinRel(T * T / 2.0, 1e-12));
    CHECK_THAT(lqr.discrete_b()(1, 0), WithinRel(T, 1e-13));
    const double e = (lqr.gain() - kc).norm();
    errors.push_back(e);
    CHECK(e < 5.0 * T);
    CHECK_THAT(T * lqr.riccati_solution()(0, 0), WithinAbs(std::sqrt(3.0), 10.0 * T));
    CHECK_THAT(T * lqr.riccati_solution()(0, 1), WithinAbs(1.0, 10.0 * T));
    // The DARE's residual, recomputed here from P.
    const Eigen::Matrix2d& P = lqr.riccati_solution();
    const Eigen::Matrix2d& A = lqr.discrete_a();
    const Eigen::Vector2d& B = lqr.discrete_b();
    const double s = r(0, 0) + B.dot(P * B);
    const Eigen::Matrix2d residual =
        q + A.transpose() * P * A - (A.transpose() * P * B) * (B.transpose() * P * A) / s - P;
    CHECK(residual.norm() <= 1e-10 * P.norm());
    // Closed-loop eigenvalues, recomputed: inside the unit circle, the reported radius.
    // λ² − tr·λ + det = 0: |λ| = √det for a complex pair, else the larger root's magnitude.
    const Eigen::Matrix2d closed = A - B * lqr.gain();
    const double tr = closed.trace();
    const double det = closed.determinant();
    const double disc = tr * tr / 4.0 - det;
    const double radius =
        disc < 0.0 ? std::sqrt(det) : std::fabs(tr) / 2.0 + std::sqrt(disc);
    CHECK(radius < 1.0);
    CHECK_THAT(lqr.closed_loop_spectral_radius(), WithinRel(radius, 1e-12));
  }
  // First order in T: halving T halves the distance to the continuous gain.
  CHECK_THAT(errors[0] / errors[1], WithinAbs(2.0, 0.1));
  CHECK_THAT(errors[1] / errors[2], WithinAbs(2.0, 0.1));
}

TEST_CASE("DiscreteLQR: the double-integrator loop follows x(k+1) = (Ad - Bd K) x(k)",
          "[controllers][lqr]") {
  const double T = 0.05;
  const hosm::DiscreteLQR<double, 2, 1> lqr(hosm::DoubleIntegrator<double>::a_matrix(),
                                            hosm::DoubleIntegrator<double>::b_matrix(),
                                            Eigen::Matrix2d::Identity(), M1::Constant(0.1), T);
  const Eigen::Matrix2d closed = lqr.discrete_a() - lqr.discrete_b() * lqr.gain();
  const Eigen::Vector2d x0(1.0, -0.5);
  // RK4 is exact for the double integrator under a held input (polynomial solution).
  auto loop = hosm::make_loop<hosm::RK4>(hosm::DoubleIntegrator<double>(x0), hosm::sampled(lqr, T),
                                         hosm::StateFeedbackInput<double, 2, 1>{}, 10);
  Eigen::Vector2d x = x0;
  double worst = 0.0;
  loop.run(10.0, [&](const auto& s) {
    worst = std::fmax(worst, (s.plant_state - x).norm());
    CHECK(s.u_act == s.u[0]);  // the actuator applies row 0; row 1 is padding
    CHECK(s.u[1] == 0.0);
    CHECK_THAT(s.u[0], WithinAbs(-(lqr.gain() * x)(0, 0), 1e-11));
    x = closed * x;
  });
  CHECK(worst < 1e-12);
  CHECK(loop.plant_state().norm() < 1e-3);
}

TEST_CASE("DiscreteLQR: balances the nonlinear inverted pendulum on a cart",
          "[controllers][lqr]") {
  // Designed on the upright linearization (CTMS parameters), T = 10 ms, Q = diag(1, 0, 10, 0),
  // R = 0.1, run on the nonlinear model from φ(0) = 0.2 rad.
  const double T = 1e-2;
  const hosm::InvertedPendulumCart<double> plant({}, Eigen::Vector4d(0.0, 0.0, 0.2, 0.0));
  Eigen::Matrix4d q = Eigen::Matrix4d::Zero();
  q(0, 0) = 1.0;
  q(2, 2) = 10.0;
  const hosm::DiscreteLQR<double, 4, 1> lqr(plant.upright_a_matrix(), plant.upright_b_matrix(), q,
                                            M1::Constant(0.1), T);
  CHECK(lqr.closed_loop_spectral_radius() < 1.0);
  auto loop = hosm::make_loop<hosm::RK4>(plant, hosm::sampled(lqr, T),
                                         hosm::StateFeedbackInput<double, 4, 1>{}, 10);
  double max_angle = 0.0;
  loop.run(15.0, [&](const auto& s) { max_angle = std::fmax(max_angle, std::fabs(s.sigma[2])); });
  CHECK(max_angle < 0.3);  // it never falls
  CHECK(loop.plant_state().norm() < 1e-3);
}

TEST_CASE("DiscreteLQR: rejected designs name the parameter", "[controllers][lqr]") {
  const M1 one = M1::Constant(1.0);
  // Not stabilizable: unstable a with b = 0.
  hosm::ConfigStatus s = status_of<double, 1, 1>(one, M1::Constant(0.0), one, one, 0.1);
  CHECK(std::string(s.parameter == nullptr ? "" : s.parameter) == "B");
  // Double integrator with B = 0: marginal modes, no convergence either.
  s = status_of<double, 2, 1>(hosm::DoubleIntegrator<double>::a_matrix(), Eigen::Vector2d::Zero(),
                              Eigen::Matrix2d::Identity(), one, 0.1);
  CHECK(std::string(s.parameter == nullptr ? "" : s.parameter) == "B");
  // Not detectable: unstable a, q = 0 (P = 0, K = 0, closed loop e^{0.1} > 1).
  s = status_of<double, 1, 1>(one, one, M1::Constant(0.0), one, 0.1);
  CHECK(std::string(s.parameter == nullptr ? "" : s.parameter) == "Q");
  CHECK_THAT(s.value, WithinRel(std::exp(0.1), 1e-12));
  // R not positive definite, Q not symmetric / not semidefinite, T, non-finite entries.
  s = status_of<double, 1, 1>(one, one, one, M1::Constant(0.0), 0.1);
  CHECK(std::string(s.parameter) == "R");
  s = status_of<double, 1, 1>(one, one, one, M1::Constant(-2.0), 0.1);
  CHECK(std::string(s.parameter) == "R");
  Eigen::Matrix2d q_bad;
  q_bad << 1.0, 0.5, 0.0, 1.0;
  s = status_of<double, 2, 1>(hosm::DoubleIntegrator<double>::a_matrix(),
                              hosm::DoubleIntegrator<double>::b_matrix(), q_bad, one, 0.1);
  CHECK(std::string(s.parameter) == "Q");
  s = status_of<double, 2, 1>(hosm::DoubleIntegrator<double>::a_matrix(),
                              hosm::DoubleIntegrator<double>::b_matrix(),
                              Eigen::Matrix2d(Eigen::Vector2d(1.0, -1.0).asDiagonal()), one, 0.1);
  CHECK(std::string(s.parameter) == "Q");
  CHECK_THAT(s.value, WithinAbs(-1.0, 1e-12));
  s = status_of<double, 1, 1>(one, one, one, one, 0.0);
  CHECK(std::string(s.parameter) == "sample_period");
  s = status_of<double, 1, 1>(M1::Constant(std::numeric_limits<double>::quiet_NaN()), one, one, one,
                              0.1);
  CHECK(std::string(s.parameter) == "A");
  CHECK_THROWS_AS((make<double, 1, 1>(one, one, one, M1::Constant(0.0), 0.1)),
                  std::invalid_argument);
  const auto r = hosm::try_make<hosm::DiscreteLQR<double, 1, 1>>(one, M1::Constant(0.0), one, one, 0.1);
  CHECK_FALSE(r.ok());
  CHECK(hosm::try_make<hosm::DiscreteLQR<double, 1, 1>>(one, one, one, one, 0.1).ok());
}

TEST_CASE("DiscreteLQR: set_gains replaces K and rejects a non-finite one naming K",
          "[controllers][lqr]") {
  using Design = hosm::DiscreteLQR<double, 2, 1>;
  const auto a = hosm::DoubleIntegrator<double>::a_matrix();
  const auto b = hosm::DoubleIntegrator<double>::b_matrix();
  Design lqr(a, b, Eigen::Matrix2d::Identity(), M1::Constant(1.0), 1e-3);
  // A redesign with a heavier R: set_gains puts its K in, and the output is −K·x with it.
  const Design heavy(a, b, Eigen::Matrix2d::Identity(), M1::Constant(10.0), 1e-3);
  REQUIRE(lqr.set_gains(heavy.gains()).ok());
  CHECK(lqr.gain() == heavy.gain());
  const Eigen::Vector2d x(0.4, -0.1);
  const hosm::Sample<Eigen::Vector2d> s{0, 0.0, x, 1e-3};
  CHECK(lqr.output(s)[0] == heavy.output(s)[0]);
  auto bad = lqr.gains();
  bad.k(0, 1) = std::numeric_limits<double>::quiet_NaN();
  const hosm::ConfigStatus st = lqr.set_gains(bad);
  REQUIRE_FALSE(st.ok());
  CHECK(std::string(st.parameter) == "K");
  CHECK(lqr.gain() == heavy.gain());
}
