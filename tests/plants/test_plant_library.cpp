// The plant library beyond the double integrator and the cart-pendulum: TwoLinkArm
// (plants/two_link_arm.hpp), PMSM (plants/pmsm.hpp), SurfaceVessel (plants/surface_vessel.hpp)
// and Quadrotor (plants/quadrotor.hpp).
// One TU covers these plants to save CI compile time (every test TU is compiled twice in CI).
// Each plant is checked against a property that a wrong coefficient breaks: the arm's M(q)
// symmetric positive definite, Ṁ − 2C skew-symmetric along a trajectory and its energy
// conserved without input; the PMSM's power balance and its steady state computed by hand; the
// vessel's kinetic energy rate and its decay under damping alone; the quadrotor's hover
// equilibrium, its drag-limited free fall in closed form and Euler's equations' invariants. Bad parameters are rejected naming the
// parameter; float and double both model Plant.

#include "hosm/core/concepts.hpp"
#include "hosm/plants/pmsm.hpp"
#include "hosm/plants/quadrotor.hpp"
#include "hosm/plants/surface_vessel.hpp"
#include "hosm/plants/two_link_arm.hpp"
#include "hosm/sim/rk4.hpp"

#include <Eigen/Core>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

template <class Plant, class U>
typename Plant::state_type rk4_run(const Plant& plant, typename Plant::state_type x, U u,
                                   double tf, double h) {
  const auto rhs = [&](double t, const typename Plant::state_type& s) {
    return typename Plant::state_type(plant.derivative(t, s, u));
  };
  const auto n = static_cast<int>(std::lround(tf / h));
  for (int k = 0; k < n; ++k) x = hosm::RK4::step(rhs, k * h, x, h);
  return x;
}

/// The float plant's right-hand side at (x, u) against the double plant's, relative to its norm.
template <template <class> class Plant>
double float_relative_error(const typename Plant<double>::state_type& x,
                            const typename Plant<double>::input_type& u) {
  const auto dd = typename Plant<double>::state_type(Plant<double>{}.derivative(0.0, x, u));
  const auto df = Plant<float>{}.derivative(0.0f, x.template cast<float>(), u.template cast<float>());
  return (df.template cast<double>() - dd).norm() / dd.norm();
}

}  // namespace

// ----------------------------------------------------------------------------------------------
// TwoLinkArm

template <class S>
using TwoLinkArmOf = hosm::TwoLinkArm<S>;
using Arm = hosm::TwoLinkArm<double>;
using ArmX = Arm::state_type;
using Joint = Arm::input_type;
static_assert(hosm::Plant<Arm>);
static_assert(hosm::Plant<hosm::TwoLinkArm<float>>);
static_assert(Arm::relative_degree == 2);

TEST_CASE("TwoLinkArm: the lumped coefficients from Slotine and Li's parameters by hand",
          "[plants][two_link_arm]") {
  const Arm arm;
  const auto& c = arm.model();
  // a1 = 0.12 + 1·0.25 + 0.25 + 2·0.36 + 2·1 = 3.34, a2 = 0.25 + 0.72 = 0.97,
  // a3 = 1.2·cos 30° = 0.6·√3, a4 = 1.2·sin 30° = 0.6, g_a = (0.5 + 2)·9.81, g_b = 1.2·9.81.
  CHECK_THAT(c.a1, WithinRel(3.34, 1e-14));
  CHECK_THAT(c.a2, WithinRel(0.97, 1e-14));
  CHECK_THAT(c.a3, WithinRel(0.6 * std::sqrt(3.0), 1e-14));
  CHECK_THAT(c.a4, WithinRel(0.6, 1e-14));
  CHECK_THAT(c.g_a, WithinRel(2.5 * 9.81, 1e-14));
  CHECK_THAT(c.g_b, WithinRel(1.2 * 9.81, 1e-14));
  const auto half = hosm::TwoLinkArmCoefficients<double>::from(Arm{}.parameters(), 0.5);
  CHECK_THAT(half.a1, WithinRel(0.5 * 3.34, 1e-14));
  CHECK(half.delta_e == c.delta_e);
}

TEST_CASE("TwoLinkArm: M(q) is symmetric positive definite and Mdot - 2C is skew-symmetric",
          "[plants][two_link_arm]") {
  const Arm arm;
  const auto& c = arm.model();
  // Along a free (τ = 0) trajectory from a tilted start.
  ArmX x(0.3, -1.1, 2.0, -3.0);
  const double h = 1e-3;
  for (int k = 0; k < 2000; ++k) {
    const Joint q(x[0], x[1]), qd(x[2], x[3]);
    const Eigen::Matrix2d m = c.mass_matrix(q);
    CHECK(m(0, 1) == m(1, 0));
    CHECK(m(0, 0) > 0);
    CHECK(m.determinant() > 0.1);  // a1·a2 − (a2 + …)² ≥ 3.34·0.97 − (0.97 + 1.2)² > 0.2
    // Ṁ by the chain rule through q2 only, central difference in q2.
    const double dq = 1e-6;
    const Eigen::Matrix2d mdot =
        (c.mass_matrix(Joint(q[0], q[1] + dq)) - c.mass_matrix(Joint(q[0], q[1] - dq))) /
        (2 * dq) * qd[1];
    const Eigen::Matrix2d n = mdot - 2 * c.coriolis_matrix(q, qd);
    CHECK(std::fabs(n(0, 0)) < 1e-7);
    CHECK(std::fabs(n(1, 1)) < 1e-7);
    CHECK(std::fabs(n(0, 1) + n(1, 0)) < 1e-7);
    // C·q̇ + g written out equals the matrices.
    CHECK((c.bias(q, qd) - (c.coriolis_matrix(q, qd) * qd + c.gravity_torque(q))).norm() < 1e-12);
    x = hosm::RK4::step([&](double t, const ArmX& s) { return arm.derivative(t, s, Joint::Zero()); },
                        k * h, x, h);
  }
}

TEST_CASE("TwoLinkArm: energy is conserved without torque and g(q) is the gradient of the "
          "potential",
          "[plants][two_link_arm]") {
  const Arm arm;
  const auto& c = arm.model();
  const auto energy = [&](const ArmX& s) {
    const Joint q(s[0], s[1]), qd(s[2], s[3]);
    return c.kinetic_energy(q, qd) + c.potential_energy(q);
  };
  const ArmX x0(0.3, -1.1, 2.0, -3.0);
  const ArmX x1 = rk4_run(arm, x0, Joint::Zero(), 2.0, 1e-4);
  CHECK_THAT(energy(x1), WithinAbs(energy(x0), 1e-8 * std::fabs(energy(x0))));
  CHECK(std::fabs(x1[0] - x0[0]) > 0.1);  // it did move
  const Joint q(0.4, 0.7);
  const double dq = 1e-6;
  CHECK_THAT((c.potential_energy(Joint(q[0] + dq, q[1])) - c.potential_energy(Joint(q[0] - dq, q[1]))) /
                 (2 * dq),
             WithinAbs(c.gravity_torque(q)[0], 1e-7));
  CHECK_THAT((c.potential_energy(Joint(q[0], q[1] + dq)) - c.potential_energy(Joint(q[0], q[1] - dq))) /
                 (2 * dq),
             WithinAbs(c.gravity_torque(q)[1], 1e-7));
  // Held at rest by τ = g(q): an equilibrium.
  const ArmX rest(q[0], q[1], 0, 0);
  CHECK(arm.derivative(0.0, rest, c.gravity_torque(q)).norm() < 1e-13);
}

TEST_CASE("TwoLinkArm: bad parameters are rejected naming the parameter and float works",
          "[plants][two_link_arm]") {
  hosm::TwoLinkArmParameters<double> p;
  p.end_mass = -2;
  const auto s = Arm::check(p);
  REQUIRE_FALSE(s.ok());
  CHECK(std::string(s.parameter) == "end_mass");
  CHECK(s.value == -2);
  CHECK_THROWS_AS(Arm(p), std::invalid_argument);
  p = {};
  p.link1_com = 1.5;  // beyond the 1 m link
  CHECK(std::string(Arm::check(p).parameter) == "link1_com");
  p = {};
  CHECK(std::string(Arm::check(p, ArmX(0, std::numeric_limits<double>::quiet_NaN(), 0, 0)).parameter) == "x0");
  // float: the same right-hand side to float precision.
  CHECK(float_relative_error<TwoLinkArmOf>(ArmX(0.3, -1.1, 2.0, -3.0), Joint(5.0, -2.0)) < 1e-4);
}

// ----------------------------------------------------------------------------------------------
// PMSM

namespace {
/// A constant load torque.
struct ConstantLoad {
  double value;
  double operator()(double) const noexcept { return value; }
};
}  // namespace

template <class S>
using PMSMOf = hosm::PMSM<S>;
using Motor = hosm::PMSM<double>;
using MotorX = Motor::state_type;
using Volts = Motor::input_type;
static_assert(hosm::Plant<Motor>);
static_assert(hosm::Plant<hosm::PMSM<float>>);
static_assert(Motor::relative_degree == 2);

TEST_CASE("PMSM: the power balance holds at any state and input", "[plants][pmsm]") {
  hosm::PMSMParameters<double> p;
  p.friction = 0.01;
  const hosm::PMSM<double, ConstantLoad> motor(p, MotorX::Zero(), ConstantLoad{4.0});
  // d/dt [0.75(L_d i_d² + L_q i_q²) + 0.5 J ω²] = 1.5 u·i − 1.5 R |i|² − B ω² − T_L ω: the
  // cross terms p·ω·(L_q − L_d)·i_d·i_q and p·ω·ψ_f·i_q cancel between the electrical and the
  // mechanical equations only if every coefficient is right.
  const MotorX xs[] = {MotorX(1.0, 2.0, 50.0), MotorX(-3.0, 0.5, -120.0), MotorX(0.2, -4.0, 10.0)};
  const Volts us[] = {Volts(10.0, 200.0), Volts(-50.0, 30.0), Volts(0.0, -100.0)};
  for (const auto& x : xs)
    for (const auto& u : us) {
      const MotorX dx = motor.derivative(0.0, x, u);
      const double de = 1.5 * (p.inductance_d * x[0] * dx[0] + p.inductance_q * x[1] * dx[1]) +
                        p.inertia * x[2] * dx[2];
      const double power = 1.5 * u.dot(x.head<2>()) - 1.5 * p.resistance * x.head<2>().squaredNorm() -
                           p.friction * x[2] * x[2] - 4.0 * x[2];
      CHECK_THAT(de, WithinAbs(power, 1e-10 * (1.0 + std::fabs(power))));
      // And `energy` is the function whose rate that is (central difference along dx).
      const double h = 1e-6;
      CHECK_THAT((motor.energy(x + h * dx) - motor.energy(x - h * dx)) / (2 * h),
                 WithinAbs(de, 1e-6 * (1.0 + std::fabs(de))));
    }
}

TEST_CASE("PMSM: constant voltages reach the steady state computed by hand", "[plants][pmsm]") {
  hosm::PMSMParameters<double> p;
  p.friction = 0.01;
  const double load = 5.0;
  const hosm::PMSM<double, ConstantLoad> motor(p, MotorX::Zero(), ConstantLoad{load});
  // Equilibrium i_d = −1 A, ω = 100 rad/s: the torque 1.5·3·(0.545 + (0.036 − 0.051)·(−1))·i_q
  // = 2.52·i_q must equal B·ω + T_L = 1 + 5 = 6 N·m, so i_q = 6/2.52 A; the voltages follow
  // from di/dt = 0: u_d = R·i_d − p·ω·L_q·i_q = −3.6 − 15.3·i_q,
  // u_q = R·i_q + p·ω·(L_d·i_d + ψ_f) = 3.6·i_q + 300·0.509.
  const double id = -1.0, w = 100.0, iq = 6.0 / 2.52;
  const Volts u(-3.6 - 15.3 * iq, 3.6 * iq + 300 * 0.509);
  CHECK(motor.derivative(0.0, MotorX(id, iq, w), u).norm() < 1e-12);
  CHECK_THAT(motor.torque(MotorX(id, iq, w)), WithinRel(6.0, 1e-14));
  // From rest the motor runs up to it (the open loop is stable at this point).
  const MotorX x = rk4_run(motor, MotorX::Zero(), u, 6.0, 1e-4);
  CHECK_THAT(x[0], WithinAbs(id, 1e-6));
  CHECK_THAT(x[1], WithinAbs(iq, 1e-6));
  CHECK_THAT(x[2], WithinAbs(w, 1e-4));
}

TEST_CASE("PMSM: bad parameters are rejected naming the parameter and float works",
          "[plants][pmsm]") {
  hosm::PMSMParameters<double> p;
  p.inductance_q = 0;
  auto s = Motor::check(p);
  REQUIRE_FALSE(s.ok());
  CHECK(std::string(s.parameter) == "inductance_q");
  CHECK_THROWS_AS(Motor(p), std::invalid_argument);
  p = {};
  p.pole_pairs = 0;
  s = Motor::check(p);
  CHECK(std::string(s.parameter) == "pole_pairs");
  CHECK(s.value == 0);
  p = {};
  p.friction = -0.1;
  CHECK(std::string(Motor::check(p).parameter) == "friction");
  CHECK(std::string(Motor::check({}, MotorX(0, std::numeric_limits<double>::infinity(), 0)).parameter) == "x0");
  CHECK(float_relative_error<PMSMOf>(MotorX(1.0, 2.0, 50.0), Volts(10.0, 200.0)) < 1e-5);
}

// ----------------------------------------------------------------------------------------------
// SurfaceVessel

using Vessel = hosm::SurfaceVessel<double>;
using VesselX = Vessel::state_type;
using Tau = Vessel::input_type;
static_assert(hosm::Plant<Vessel>);
static_assert(hosm::Plant<hosm::SurfaceVessel<float>>);
static_assert(Vessel::relative_degree == 2);

TEST_CASE("SurfaceVessel: kinetic energy rate is nu'tau - nu'D nu and C is skew-symmetric",
          "[plants][surface_vessel]") {
  const Vessel ship;
  const Eigen::Matrix3d m = ship.mass_matrix();
  // CyberShip II by hand: m11 = 23.8 + 2 = 25.8, m22 = 33.8, m23 = 23.8·0.046 = 1.0948,
  // m33 = 1.76 + 1 = 2.76.
  CHECK_THAT(m(0, 0), WithinRel(25.8, 1e-14));
  CHECK_THAT(m(1, 1), WithinRel(33.8, 1e-14));
  CHECK_THAT(m(1, 2), WithinRel(1.0948, 1e-14));
  CHECK(m(2, 1) == m(1, 2));
  CHECK_THAT(m(2, 2), WithinRel(2.76, 1e-14));
  const VesselX xs[] = {VesselX(0, 0, 0, 1.0, 0.3, 0.2), VesselX(1, -2, 2.5, -0.4, 0.1, -0.6),
                        VesselX(0, 0, -1, 0.05, -0.2, 0.4)};
  const Tau taus[] = {Tau(2.0, 0.0, 0.0), Tau(-1.0, 1.5, 0.5), Tau(0.0, 0.0, -1.5)};
  for (const auto& x : xs) {
    const Eigen::Vector3d nu = x.tail<3>();
    const Eigen::Matrix3d c = ship.coriolis_matrix(nu);
    CHECK((c + c.transpose()).norm() == 0.0);
    for (const auto& tau : taus) {
      const VesselX dx = ship.derivative(0.0, x, tau);
      const double rate = nu.dot(m * dx.tail<3>());  // d/dt ½νᵀMν
      const double expected = nu.dot(tau) - nu.dot(ship.damping_matrix(nu) * nu);
      CHECK_THAT(rate, WithinAbs(expected, 1e-12 * (1.0 + std::fabs(expected))));
      // η̇ = R(ψ)ν: the earth-frame speed equals the body-frame speed.
      CHECK_THAT(dx.head<2>().norm(), WithinRel(nu.head<2>().norm(), 1e-14));
      CHECK(dx[2] == nu[2]);
    }
  }
}

TEST_CASE("SurfaceVessel: pure surge decays as the hand-written damping says and energy falls",
          "[plants][surface_vessel]") {
  const Vessel ship;
  // ν = (u, 0, 0) stays pure surge: (m − X_u̇)·u̇ = (X_u + X_|u|u·|u| + X_uuu·u²)·u. At u = 1:
  // (−0.72253 − 1.32742 − 5.86643)/25.8.
  const VesselX dx = ship.derivative(0.0, VesselX(0, 0, 0.7, 1.0, 0, 0), Tau::Zero());
  CHECK_THAT(dx[3], WithinRel((-0.72253 - 1.32742 - 5.86643) / 25.8, 1e-13));
  CHECK(dx[4] == 0.0);
  CHECK(dx[5] == 0.0);
  CHECK_THAT(dx[0], WithinRel(std::cos(0.7), 1e-14));
  // Unforced from a turning, drifting start (where the nonlinear damping dominates) the kinetic
  // energy falls monotonically.
  VesselX x(0, 0, 0, 1.0, 0.3, 0.2);
  double e = ship.kinetic_energy(x);
  const double e0 = e;
  const auto rhs = [&](double t, const VesselX& s) { return ship.derivative(t, s, Tau::Zero()); };
  bool monotone = true;
  for (int k = 0; k < 2000; ++k) {
    x = hosm::RK4::step(rhs, k * 1e-3, x, 1e-3);
    const double e1 = ship.kinetic_energy(x);
    monotone = monotone && e1 < e;
    e = e1;
  }
  CHECK(monotone);
  CHECK(e < 0.5 * e0);
  // The finding stated in the doc comment: the identified damping is not dissipative at every
  // small sway-yaw velocity: νᵀDν < 0 at ν = (0, 0.01, −0.01).
  const Eigen::Vector3d nu(0, 0.01, -0.01);
  CHECK(nu.dot(ship.damping_matrix(nu) * nu) < 0);
}

TEST_CASE("SurfaceVessel: bad parameters are rejected naming the parameter and float works",
          "[plants][surface_vessel]") {
  hosm::SurfaceVesselParameters<double> p;
  p.mass = 0;
  auto s = Vessel::check(p);
  REQUIRE_FALSE(s.ok());
  CHECK(std::string(s.parameter) == "mass");
  CHECK_THROWS_AS(Vessel(p), std::invalid_argument);
  p = {};
  p.Y_rr = std::numeric_limits<double>::quiet_NaN();
  CHECK(std::string(Vessel::check(p).parameter) == "Y_rr");
  p = {};
  p.X_udot = 30;  // m − X_u̇ < 0
  CHECK(std::string(Vessel::check(p).parameter).starts_with("X_udot"));
  p = {};
  p.x_g = 1.0;  // (m − Y_v̇)(I_z − N_ṙ) = 93.3 < (m·x_g)² = 566
  CHECK(std::string(Vessel::check(p).parameter).starts_with("N_rdot"));
  CHECK(std::string(Vessel::check({}, VesselX(0, 0, 0, 0, std::numeric_limits<double>::quiet_NaN(), 0)).parameter) == "x0");
  CHECK(float_relative_error<hosm::SurfaceVessel>(VesselX(1, -2, 2.5, -0.4, 0.1, -0.6),
                                                 Tau(-1.0, 1.5, 0.5)) < 1e-5);
}

// ----------------------------------------------------------------------------------------------
// Quadrotor

using Quad = hosm::Quadrotor<double>;
using QuadX = Quad::state_type;
using QuadU = Quad::input_type;
static_assert(hosm::Plant<Quad>);
static_assert(hosm::Plant<hosm::Quadrotor<float>>);
static_assert(Quad::relative_degree == 2);

TEST_CASE("Quadrotor: hover is an equilibrium and a tilt turns thrust sideways",
          "[plants][quadrotor]") {
  const Quad quad;
  CHECK_THAT(quad.hover_thrust(), WithinRel(0.468 * 9.81, 1e-15));
  QuadX x = QuadX::Zero();
  x[0] = 1.0;
  x[2] = 5.0;
  x[8] = 0.7;  // any yaw
  CHECK(quad.derivative(0.0, x, QuadU(quad.hover_thrust(), 0, 0, 0)).norm() < 1e-15);
  // Roll φ with ψ = θ = 0: R·e3 = (0, −sin φ, cos φ), so ÿ = −T·sin φ/m, z̈ = T·cos φ/m − g.
  QuadX tilt = QuadX::Zero();
  tilt[6] = 0.2;
  const QuadX dx = quad.derivative(0.0, tilt, QuadU(6.0, 0, 0, 0));
  CHECK_THAT(dx[3], WithinAbs(0.0, 1e-15));
  CHECK_THAT(dx[4], WithinRel(-6.0 * std::sin(0.2) / 0.468, 1e-14));
  CHECK_THAT(dx[5], WithinRel(6.0 * std::cos(0.2) / 0.468 - 9.81, 1e-14));
  // A yaw torque alone: ṙ = τ_ψ/I_zz.
  CHECK_THAT(quad.derivative(0.0, QuadX::Zero(), QuadU(0, 0, 0, 0.01))[11],
             WithinRel(0.01 / 8.801e-3, 1e-14));
}

TEST_CASE("Quadrotor: free fall against drag matches the closed form", "[plants][quadrotor]") {
  const Quad quad;
  // T = 0: m·ż' = −m·g − A·ż, ż(0) = 0, so ż(t) = −(m·g/A)·(1 − exp(−A·t/m)).
  const double t = 2.0, m = 0.468, A = 0.25, g = 9.81;
  const QuadX x = rk4_run(quad, QuadX::Zero(), QuadU::Zero(), t, 1e-3);
  CHECK_THAT(x[5], WithinRel(-(m * g / A) * (1 - std::exp(-A * t / m)), 1e-9));
  CHECK_THAT(x[2], WithinRel(-(m * g / A) * (t - (m / A) * (1 - std::exp(-A * t / m))), 1e-9));
}

TEST_CASE("Quadrotor: without torque the rotational energy and angular momentum are conserved",
          "[plants][quadrotor]") {
  hosm::QuadrotorParameters<double> p;
  p.inertia_y = 6.5e-3;  // three distinct inertias: the full Euler equations
  const Quad quad(p);
  QuadX x = QuadX::Zero();
  x[9] = 2.0;
  x[10] = -1.0;
  x[11] = 3.0;
  const auto momentum = [&](const QuadX& s) {
    return Eigen::Vector3d(p.inertia_x * s[9], p.inertia_y * s[10], p.inertia_z * s[11]).norm();
  };
  const double e0 = quad.rotational_energy(x), h0 = momentum(x);
  const QuadX x1 = rk4_run(quad, x, QuadU(quad.hover_thrust(), 0, 0, 0), 1.0, 1e-4);
  CHECK_THAT(quad.rotational_energy(x1), WithinRel(e0, 1e-9));
  CHECK_THAT(momentum(x1), WithinRel(h0, 1e-9));
  CHECK(std::fabs(x1[9] - 2.0) > 1e-3);  // the rates did change
}

TEST_CASE("Quadrotor: bad parameters are rejected naming the parameter and float works",
          "[plants][quadrotor]") {
  hosm::QuadrotorParameters<double> p;
  p.inertia_z = -1;
  const auto s = Quad::check(p);
  REQUIRE_FALSE(s.ok());
  CHECK(std::string(s.parameter) == "inertia_z");
  CHECK(s.value == -1);
  CHECK_THROWS_AS(Quad(p), std::invalid_argument);
  p = {};
  p.drag = -0.1;
  CHECK(std::string(Quad::check(p).parameter) == "drag");
  QuadX bad = QuadX::Zero();
  bad[7] = std::numeric_limits<double>::infinity();
  CHECK(std::string(Quad::check({}, bad).parameter) == "x0");
  QuadX x = QuadX::Zero();
  x << 1, 2, 3, 0.5, -0.5, 0.2, 0.1, -0.2, 0.3, 1.0, -2.0, 0.5;
  CHECK(float_relative_error<hosm::Quadrotor>(x, QuadU(5.0, 0.01, -0.02, 0.005)) < 1e-5);
}
