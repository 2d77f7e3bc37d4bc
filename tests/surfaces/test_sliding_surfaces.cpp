// TerminalSurface, NonsingularTerminalSurface, FastTerminalSurface, IntegralSlidingSurface,
// PIDSurface, GlobalSlidingSurface and SurfaceFeedback: include/hosm/surfaces/sliding_surfaces.hpp.
#include "support/conformance.hpp"

#include <hosm/controllers/discrete_lqr.hpp>
#include <hosm/controllers/linear.hpp>
#include <hosm/controllers/sampled_controller.hpp>
#include <hosm/controllers/sum.hpp>
#include <hosm/controllers/super_twisting.hpp>
#include <hosm/plants/double_integrator.hpp>
#include <hosm/sim/sampled_data_loop.hpp>
#include <hosm/surfaces/sliding_surfaces.hpp>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

// Counts the plain global operator new of this executable (the nothrow form calls it; Eigen's
// fixed-size types never allocate), for the hot-path test below.
// malloc and free stay behind calls GCC does not inline: inlined into the replaced operators,
// -O3 warns that memory from operator new is released by free (-Wmismatched-new-delete).
namespace {
std::atomic<long> g_news{0};
[[gnu::noinline]] void* counted_malloc(std::size_t n) noexcept {
  g_news.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n == 0 ? 1 : n);
}
[[gnu::noinline]] void plain_free(void* p) noexcept { std::free(p); }
}  // namespace
void* operator new(std::size_t n) {
  if (void* p = counted_malloc(n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { plain_free(p); }
void operator delete(void* p, std::size_t) noexcept { plain_free(p); }

using Catch::Matchers::ContainsSubstring;
using hosm::FastTerminalSurface;
using hosm::IntegralSlidingSurface;
using hosm::NonsingularTerminalSurface;
using hosm::PIDSurface;
using hosm::TerminalSurface;

namespace {

/// |a − b| ≤ n ulps of the scale.
template <class S>
bool near(S a, S b, S scale, S n = S(8)) {
  return std::abs(a - b) <= n * std::numeric_limits<S>::epsilon() * scale;
}

template <class S>
bool same_bits(S a, S b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

TEMPLATE_TEST_CASE("terminal surfaces: sigma at chosen points", "[surfaces]", float, double) {
  using S = TestType;
  // σ = ė + β·sig(e)^(q/p): β = 2, q/p = 1/3; sig(−8)^(1/3) = −2.
  const TerminalSurface<S> tsm(S(2), 1, 3);
  CHECK(near(tsm.sigma(S(-8), S(0.5)), S(0.5) - S(4), S(4)));
  CHECK(near(tsm.sigma(S(27), S(-1)), S(-1) + S(6), S(6)));
  // q/p = 3/5 through pow: 32^(3/5) = 8.
  const TerminalSurface<S> tsm35(S(0.5), 3, 5);
  CHECK(near(tsm35.sigma(S(32), S(1)), S(1) + S(4), S(5)));
  CHECK(near(tsm35.sigma(S(-32), S(0)), S(-4), S(4)));
  // At e = 0 (and a subnormal e, flushed) σ = ė.
  CHECK(tsm.sigma(S(0), S(0.25)) == S(0.25));
  CHECK(tsm.sigma(std::numeric_limits<S>::denorm_min(), S(0.25)) == S(0.25));

  // σ = e + (1/β)·sig(ė)^(p/q): β = 2, p/q = 5/3; sig(−8)^(5/3) = −32.
  const NonsingularTerminalSurface<S> ntsm(S(2), 5, 3);
  CHECK(near(ntsm.sigma(S(1), S(-8)), S(1) - S(16), S(16)));
  CHECK(near(ntsm.sigma(S(-0.5), S(27)), S(-0.5) + S(243) / S(2), S(122)));
  CHECK(ntsm.sigma(S(0.75), S(0)) == S(0.75));
  // On σ = 0 it is the terminal surface ė = −β^(q/p)·sig(e)^(q/p): e = −1 gives ė = β^(3/5).
  const S edot_on = std::pow(S(2), S(3) / S(5));
  CHECK(std::abs(ntsm.sigma(S(-1), edot_on)) < S(1e-5));

  // σ = ė + α·e + β·sig(e)^(q/p): α = 3, β = 2, q/p = 1/3.
  const FastTerminalSurface<S> ftsm(S(3), S(2), 1, 3);
  CHECK(near(ftsm.sigma(S(-8), S(1)), S(1) - S(24) - S(4), S(28)));
  CHECK(near(ftsm.sigma(S(0.125), S(0)), S(0.375) + S(1), S(2)));
  // Near e = 0 the fractional term dominates (σ(1e-6, 0) = 3e-6 + 2·0.01), far from it the
  // linear one (σ(1e3, 0) = 3000 + 2·10).
  CHECK(near(ftsm.sigma(S(1e-6), S(0)), S(3e-6) + S(0.02), S(0.02), S(16)));
  CHECK(ftsm.sigma(S(1e-6), S(0)) > S(100) * S(3e-6));
  CHECK(near(ftsm.sigma(S(1e3), S(0)), S(3020), S(3020), S(16)));
  CHECK(ftsm.sigma(S(1e3), S(0)) < S(1.01) * S(3000));
}

TEST_CASE("terminal surfaces: bad gains are rejected naming the parameter and its value",
          "[surfaces][config]") {
  REQUIRE_THROWS_WITH((TerminalSurface<double>(-1.0, 1, 3)),
                      ContainsSubstring("TerminalSurface: parameter 'beta'") &&
                          ContainsSubstring("-1"));
  REQUIRE_THROWS_WITH((TerminalSurface<double>(1.0, 2, 3)), ContainsSubstring("'q'"));
  REQUIRE_THROWS_WITH((TerminalSurface<float>(1.0f, 3, 3)), ContainsSubstring("'p'"));
  const hosm::ConfigStatus even_p = TerminalSurface<double>::check(1.0, 1, 4);
  REQUIRE_FALSE(even_p.ok());
  CHECK(std::string(even_p.parameter) == "p");
  CHECK(even_p.value == 4.0);
  CHECK(TerminalSurface<double>::check(1.0, 1, 3).ok());
  CHECK_FALSE(TerminalSurface<double>::check(std::nan(""), 1, 3).ok());

  // 1 < p/q < 2: 7/3 and 3/3 fail on 'p', 5/3 passes.
  const hosm::ConfigStatus wide = NonsingularTerminalSurface<double>::check(1.0, 7, 3);
  REQUIRE_FALSE(wide.ok());
  CHECK(std::string(wide.parameter) == "p");
  CHECK(wide.value == 7.0);
  CHECK_THAT(wide.message(), ContainsSubstring("p/q < 2"));
  CHECK_FALSE(NonsingularTerminalSurface<double>::check(1.0, 3, 3).ok());
  CHECK(std::string(NonsingularTerminalSurface<double>::check(1.0, 5, -3).parameter) == "q");
  CHECK(NonsingularTerminalSurface<double>::check(1.0, 5, 3).ok());
  CHECK(NonsingularTerminalSurface<double>::check(1.0, 9, 7).ok());
  REQUIRE_THROWS_WITH((NonsingularTerminalSurface<double>(0.0, 5, 3)),
                      ContainsSubstring("NonsingularTerminalSurface: parameter 'beta'"));

  REQUIRE_THROWS_WITH((FastTerminalSurface<double>(0.0, 1.0, 1, 3)),
                      ContainsSubstring("FastTerminalSurface: parameter 'alpha'"));
  REQUIRE_THROWS_WITH((FastTerminalSurface<double>(1.0, -2.5, 1, 3)),
                      ContainsSubstring("'beta'") && ContainsSubstring("-2.5"));
  CHECK(std::string(FastTerminalSurface<double>::check(1.0, 1.0, 5, 3).parameter) == "p");

  REQUIRE_THROWS_WITH((IntegralSlidingSurface<double>(-1.0, 1.0)),
                      ContainsSubstring("IntegralSlidingSurface: parameter 'c'"));
  REQUIRE_THROWS_WITH((IntegralSlidingSurface<float>(1.0f, 0.0f)),
                      ContainsSubstring("'ki'") && ContainsSubstring("got 0"));
  REQUIRE_THROWS_WITH((PIDSurface<double>(1.0, 1.0, -3.0)),
                      ContainsSubstring("PIDSurface: parameter 'kd'") && ContainsSubstring("-3"));
  CHECK(std::string(PIDSurface<double>::check(0.0, 1.0, 1.0).parameter) == "kp");
  CHECK(std::string(PIDSurface<double>::check(1.0, std::numeric_limits<double>::infinity(), 1.0)
                        .parameter) == "ki");

  // The non-throwing path: try_make runs the same checks.
  const auto even_q = hosm::try_make<TerminalSurface<double>>(1.0, 2, 3);
  REQUIRE_FALSE(even_q.ok());
  CHECK(std::string(even_q.error().parameter) == "q");
  CHECK(hosm::try_make<PIDSurface<float>>(1.0f, 2.0f, 3.0f).ok());
  CHECK(std::string(hosm::try_make<IntegralSlidingSurface<double>>(1.0, -1.0).error().parameter) ==
        "ki");
  CHECK(std::string(
            hosm::try_make<NonsingularTerminalSurface<double>>(1.0, 11, 5).error().parameter) ==
        "p");
  CHECK(hosm::try_make<FastTerminalSurface<double>>(1.0, 1.0, 1, 3).ok());

  // set_gains(bad) changes nothing.
  TerminalSurface<double> tsm(2.0, 1, 3);
  CHECK_FALSE(tsm.set_gains({2.0, 1, 2}).ok());
  CHECK(tsm.gains() == TerminalSurface<double>::Gains{2.0, 1, 3});
  REQUIRE(tsm.set_gains({1.0, 3, 5}).ok());
  CHECK(std::abs(tsm.sigma(32.0, 0.0) - 8.0) < 1e-12);
}

TEMPLATE_TEST_CASE("integral surfaces: sigma against its definition, a running sum of T*e",
                   "[surfaces][integral]", float, double) {
  using S = TestType;
  const S T = S(1e-3);
  const S w = S(3);
  IntegralSlidingSurface<S> ism(S(4), S(3));
  PIDSurface<S> pid(S(2), S(5), S(0.5));
  S z_ref = S(0);     // the running sum T·Σ_{j<k} e_j, kept here
  double z64 = 0.0;   // the same in double
  bool sigma_ok = true;
  bool pid_ok = true;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const S t = static_cast<S>(k) * T;
    const S e = std::cos(w * t) + S(0.25);
    const S edot = -w * std::sin(w * t);
    const S s = ism.sigma(e, edot);
    const S scale = std::abs(edot) + S(4) * std::abs(e) + S(3) * std::abs(z_ref);
    sigma_ok = sigma_ok && near(s, edot + S(4) * e + S(3) * z_ref, scale);
    const S sp = pid.sigma(e, edot);
    const S pscale = S(2) * std::abs(e) + S(5) * std::abs(z_ref) + S(0.5) * std::abs(edot);
    pid_ok = pid_ok && near(sp, S(2) * e + S(5) * z_ref + S(0.5) * edot, pscale);
    ism.advance(e, T);
    pid.advance(e, T);
    z_ref += T * e;
    z64 += static_cast<double>(T) * static_cast<double>(e);
  }
  CHECK(sigma_ok);
  CHECK(pid_ok);
  CAPTURE(ism.integral(), z_ref, z64);
  // The two surfaces integrate the same sum, and it is the running sum of the test.
  CHECK(ism.integral() == pid.integral());
  CHECK(std::abs(ism.integral() - z_ref) <= S(64) * std::numeric_limits<S>::epsilon() * S(n) * T);
  // The left rectangle rule against the exact integral of e = cos(ωt) + 1/4 on [0, t_n]:
  // Σ_{j<n} T·e_j = ∫e + (T/2)·(e(0) − e(t_n)) + O(t_n·T²·ω²/12) (trapezoid error).
  const double tn = static_cast<double>(n) * 1e-3;
  const double exact = std::sin(3.0 * tn) / 3.0 + 0.25 * tn;
  const double endpoint = 0.5e-3 * ((1.0 + 0.25) - (std::cos(3.0 * tn) + 0.25));
  CHECK(std::abs(z64 - (exact + endpoint)) <= tn * 1e-6 * 9.0 / 12.0 + 1e-9);
  // The right rectangle rule (z including e_k) would be off by T·(e(t_n) − e(0)), > 1e-4 here.
  CHECK(std::abs(endpoint) > 1e-4);
  // reset: z = 0.
  ism.reset();
  CHECK(ism.integral() == S(0));
  CHECK(ism.sigma(S(1), S(2)) == S(2) + S(4));
}

TEMPLATE_TEST_CASE("integral surfaces: state and set_state continue bit for bit", "[surfaces]",
                   float, double) {
  using S = TestType;
  const S T = S(1e-3);
  const auto e_at = [](int k) { return std::sin(S(0.01) * static_cast<S>(k)) - S(0.3); };
  const auto edot_at = [](int k) { return std::cos(S(0.02) * static_cast<S>(k)); };
  PIDSurface<S> a(S(1), S(2), S(3));
  for (int k = 0; k < 500; ++k) a.advance(e_at(k), T);
  const auto snapshot = a.state();
  std::vector<S> uninterrupted;
  for (int k = 500; k < 1000; ++k) {
    uninterrupted.push_back(a.sigma(e_at(k), edot_at(k)));
    a.advance(e_at(k), T);
  }
  PIDSurface<S> b(S(1), S(2), S(3));
  for (int k = 0; k < 300; ++k) b.advance(S(5), T);  // another history
  b.set_state(snapshot);
  CHECK(b.state() == snapshot);
  bool same = true;
  for (int k = 500; k < 1000; ++k) {
    same = same && same_bits(b.sigma(e_at(k), edot_at(k)), uninterrupted[std::size_t(k - 500)]);
    b.advance(e_at(k), T);
  }
  CHECK(same);
  CHECK(b.state() == a.state());
  // Good gains keep the integral.
  REQUIRE(b.set_gains({S(2), S(2), S(2)}).ok());
  CHECK(b.state() == a.state());
  // The integral can start where σ(0) = 0 (no reaching phase).
  IntegralSlidingSurface<S> ism(S(4), S(2));
  ism.set_state({S(-(S(1) + S(4) * S(0.5)) / S(2))});
  CHECK(ism.sigma(S(0.5), S(1)) == S(0));
}

TEST_CASE("sliding surfaces: a Vector3d surface is its channels as scalar surfaces bit for bit",
          "[surfaces][vector]") {
  using V = Eigen::Vector3d;
  const double T = 1e-3;
  const TerminalSurface<V> tsm(2.0, 3, 5);
  const NonsingularTerminalSurface<V> ntsm(1.5, 5, 3);
  const FastTerminalSurface<V> ftsm(1.0, 2.0, 1, 3);
  IntegralSlidingSurface<V> ism(4.0, 3.0);
  PIDSurface<V> pid(2.0, 1.0, 0.5);
  std::vector<IntegralSlidingSurface<double>> ism1(3, IntegralSlidingSurface<double>(4.0, 3.0));
  std::vector<PIDSurface<double>> pid1(3, PIDSurface<double>(2.0, 1.0, 0.5));
  bool same = true;
  for (int k = 0; k < 400; ++k) {
    const double t = k * T;
    const V e(std::sin(5 * t) - 0.1, 1e-310, -2.0 * std::cos(3 * t));
    const V edot(0.3 - t, std::cos(7 * t), 0.0);
    const V s[] = {tsm.sigma(e, edot), ntsm.sigma(e, edot), ftsm.sigma(e, edot),
                   ism.sigma(e, edot), pid.sigma(e, edot)};
    for (int i = 0; i < 3; ++i) {
      const double one[] = {TerminalSurface<double>(2.0, 3, 5).sigma(e[i], edot[i]),
                            NonsingularTerminalSurface<double>(1.5, 5, 3).sigma(e[i], edot[i]),
                            FastTerminalSurface<double>(1.0, 2.0, 1, 3).sigma(e[i], edot[i]),
                            ism1[std::size_t(i)].sigma(e[i], edot[i]),
                            pid1[std::size_t(i)].sigma(e[i], edot[i])};
      for (int j = 0; j < 5; ++j) same = same && same_bits(s[j][i], one[j]);
      ism1[std::size_t(i)].advance(e[i], T);
      pid1[std::size_t(i)].advance(e[i], T);
    }
    ism.advance(e, T);
    pid.advance(e, T);
  }
  CHECK(same);
  CHECK(ism.integral()[1] == 0.0);  // the subnormal channel was flushed
  CHECK(std::abs(ism.integral()[0] - ism1[0].integral()) == 0.0);
}

// --- Closed loop on the double integrator ------------------------------------------------

namespace {

/// d(t) = 0.4 + 0.3·sin(2t): a constant load and a smooth part.
struct Push {
  template <class S>
  S operator()(S t) const noexcept {
    return S(0.4) + S(0.3) * std::sin(S(2) * t);
  }
};

struct Band {
  double max_abs_e = 0;      // max |e| over the last 2 s
  double max_abs_edot = 0;   // max |ė| over the last 2 s
  double max_abs_sigma = 0;  // max |σ| over the last 2 s
  double e0 = 0;             // |e(0)|
};

/// ÿ = u + d(t) from (1, 0), regulated to 0 through `surface` by −10·σ + super-twisting on σ,
/// T = 1 ms, 10 Euler sub-steps, 10 s.
template <class S, class Surface>
Band run_double_integrator(Surface surface, S rho1 = S(3), S rho0 = S(4)) {
  using X = Eigen::Matrix<S, 2, 1>;
  const S T = S(1e-3);
  auto law = hosm::Linear<S>(S(10)) + hosm::SuperTwisting<S>(rho1, rho0);
  auto controller = hosm::sampled(hosm::surface_feedback(surface, law), T);
  hosm::DoubleIntegrator<S, Push> plant(X(S(1), S(0)), Push{});
  auto loop = hosm::make_loop<hosm::ExplicitEuler>(plant, controller, hosm::StateFeedbackInput<S, 2, 1>{},
                                           10);
  Band b;
  b.e0 = double(std::abs(plant.initial_state()[0]));
  loop.run(S(10), [&](const auto& s) {
    if (s.time < S(8)) return;
    const hosm::Sample<X> sample{s.index, s.time, s.sigma, T};
    b.max_abs_e = std::max(b.max_abs_e, double(std::abs(s.plant_state[0])));
    b.max_abs_edot = std::max(b.max_abs_edot, double(std::abs(s.plant_state[1])));
    b.max_abs_sigma = std::max(
        b.max_abs_sigma, double(std::abs(s.controller.law().surface_value(sample))));
  });
  return b;
}

}  // namespace

TEST_CASE("closed loop: each surface drives the double integrator to e = 0", "[surfaces][loop]") {
  // The same law (−10·σ + super-twisting ρ1 = 3, ρ0 = 4) on every surface, e(0) = 1, the
  // band measured over t ∈ [8, 10] s (figures in the comments, x86-64 g++ 12 -O0; the bounds
  // leave a factor of about 5).
  const Band tsm = run_double_integrator<double>(TerminalSurface<double>(2.0, 3, 5));
  const Band ntsm = run_double_integrator<double>(NonsingularTerminalSurface<double>(1.0, 9, 7));
  const Band ftsm = run_double_integrator<double>(FastTerminalSurface<double>(2.0, 1.0, 3, 5));
  const Band ism = run_double_integrator<double>(IntegralSlidingSurface<double>(4.0, 4.0));
  const Band pid = run_double_integrator<double>(PIDSurface<double>(6.0, 8.0, 2.0));
  const Band ism_float = run_double_integrator<float>(IntegralSlidingSurface<float>(4.0f, 4.0f));
  CHECK(tsm.e0 == 1.0);
  CAPTURE(tsm.max_abs_e, tsm.max_abs_sigma, ntsm.max_abs_e, ntsm.max_abs_sigma, ftsm.max_abs_e,
          ftsm.max_abs_sigma, ism.max_abs_e, ism.max_abs_sigma, pid.max_abs_e, pid.max_abs_sigma,
          ism_float.max_abs_e, ism_float.max_abs_sigma);
  // Linear-type surfaces: super-twisting keeps |σ| ~ T² (measured 6.1e-6), e follows.
  CHECK(ism.max_abs_sigma < 3e-5);  // 6.13e-6
  CHECK(ism.max_abs_e < 1e-5);      // 1.94e-6
  CHECK(pid.max_abs_sigma < 6e-5);  // 1.20e-5
  CHECK(pid.max_abs_e < 2.5e-5);    // 4.74e-6
  CHECK(ism_float.max_abs_sigma < 3e-5);  // 6.11e-6
  CHECK(ism_float.max_abs_e < 1e-5);      // 1.92e-6
  // Terminal surfaces: σ̇ carries β·(q/p)·|e|^(q/p−1)·ė, whose derivative is unbounded at
  // e = 0, beyond super-twisting's assumption: σ's band is wider, e's still small.
  CHECK(tsm.max_abs_sigma < 2e-3);  // 3.81e-4
  CHECK(tsm.max_abs_e < 2.5e-6);    // 4.97e-7
  CHECK(ftsm.max_abs_sigma < 5e-4); // 8.72e-5
  CHECK(ftsm.max_abs_e < 1e-6);     // 1.06e-7
  // Nonsingular: u enters σ̇ with the factor (p/(q·β))·|ė|^(p/q−1), small near ė = 0.
  CHECK(ntsm.max_abs_sigma < 5e-5);  // 8.56e-6
  CHECK(ntsm.max_abs_e < 1e-5);      // 1.18e-6
}

// --- The conformance properties, through SurfaceFeedback -----------------------------------

namespace {

/// SurfaceFeedback<Sf, SuperTwisting<V>>, built from its gains.
template <class V, class Sf>
struct FeedbackCase {
  using S = hosm::scalar_of<V>;
  using type = hosm::SurfaceFeedback<Sf, hosm::SuperTwisting<V>>;
  using Gains = typename type::Gains;
  static type make(const Gains& g) {
    return hosm::surface_feedback(Sf(g.surface), hosm::SuperTwisting<V>(g.law.rho1, g.law.rho0));
  }
};

template <class V>
struct TerminalCase : FeedbackCase<V, TerminalSurface<V>> {
  using S = hosm::scalar_of<V>;
  using Gains = typename FeedbackCase<V, TerminalSurface<V>>::Gains;
  static Gains gains() { return {{S(1.05), S(1.4)}, {S(2), 3, 5}}; }
  static Gains other_gains() { return {{S(1.05), S(1.4)}, {S(1), 1, 3}}; }
  static Gains bad_gains() { return {{S(1.05), S(1.4)}, {S(2), 3, 4}}; }
  static constexpr const char* bad_parameter = "p";
};

template <class V>
struct NonsingularTerminalCase : FeedbackCase<V, NonsingularTerminalSurface<V>> {
  using S = hosm::scalar_of<V>;
  using Gains = typename FeedbackCase<V, NonsingularTerminalSurface<V>>::Gains;
  static Gains gains() { return {{S(1.05), S(1.4)}, {S(2), 5, 3}}; }
  static Gains other_gains() { return {{S(2), S(1)}, {S(1), 7, 5}}; }
  static Gains bad_gains() { return {{S(1.05), S(1.4)}, {S(-2), 5, 3}}; }
  static constexpr const char* bad_parameter = "beta";
};

template <class V>
struct FastTerminalCase : FeedbackCase<V, FastTerminalSurface<V>> {
  using S = hosm::scalar_of<V>;
  using Gains = typename FeedbackCase<V, FastTerminalSurface<V>>::Gains;
  static Gains gains() { return {{S(1.05), S(1.4)}, {S(2), S(1), 3, 5}}; }
  static Gains other_gains() { return {{S(1.05), S(1.4)}, {S(3), S(0.5), 1, 3}}; }
  static Gains bad_gains() { return {{S(1.05), S(1.4)}, {S(0), S(1), 3, 5}}; }
  static constexpr const char* bad_parameter = "alpha";
};

template <class V>
struct IntegralSlidingCase : FeedbackCase<V, IntegralSlidingSurface<V>> {
  using S = hosm::scalar_of<V>;
  using Gains = typename FeedbackCase<V, IntegralSlidingSurface<V>>::Gains;
  static Gains gains() { return {{S(1.05), S(1.4)}, {S(4), S(3)}}; }
  static Gains other_gains() { return {{S(1.05), S(1.4)}, {S(2), S(8)}}; }
  static Gains bad_gains() { return {{S(1.05), S(1.4)}, {S(4), S(-3)}}; }
  static constexpr const char* bad_parameter = "ki";
};

template <class V>
struct PIDSurfaceCase : FeedbackCase<V, PIDSurface<V>> {
  using S = hosm::scalar_of<V>;
  using Gains = typename FeedbackCase<V, PIDSurface<V>>::Gains;
  static Gains gains() { return {{S(1.05), S(1.4)}, {S(2), S(5), S(0.5)}}; }
  static Gains other_gains() { return {{S(1.05), S(1.4)}, {S(3), S(1), S(1)}}; }
  static Gains bad_gains() { return {{S(1.05), S(1.4)}, {S(2), S(5), S(0)}}; }
  static constexpr const char* bad_parameter = "kd";
};

template <class V>
struct GlobalSlidingCase : FeedbackCase<V, hosm::GlobalSlidingSurface<V>> {
  using S = hosm::scalar_of<V>;
  using Gains = typename FeedbackCase<V, hosm::GlobalSlidingSurface<V>>::Gains;
  static Gains gains() { return {{S(1.05), S(1.4)}, {S(2), S(3)}}; }
  static Gains other_gains() { return {{S(1.05), S(1.4)}, {S(1), S(0.5)}}; }
  static Gains bad_gains() { return {{S(1.05), S(1.4)}, {S(2), S(0)}}; }
  static constexpr const char* bad_parameter = "beta";
};

template <class V>
struct PredefinedTimeCase : FeedbackCase<V, hosm::PredefinedTimeSurface<V>> {
  using S = hosm::scalar_of<V>;
  using Gains = typename FeedbackCase<V, hosm::PredefinedTimeSurface<V>>::Gains;
  static Gains gains() { return {{S(1.05), S(1.4)}, {S(2), S(0.5)}}; }
  static Gains other_gains() { return {{S(1.05), S(1.4)}, {S(1), S(0.75)}}; }
  static Gains bad_gains() { return {{S(1.05), S(1.4)}, {S(2), S(1.5)}}; }
  static constexpr const char* bad_parameter = "p";
};

}  // namespace

namespace conf = hosm::test::conformance;

// Every property of tests/support/conformance.hpp that applies to a control law (the
// channel-independence one compares against Case<scalar>, which a stacked (e, ė) signal has
// not: the Vector3d test above covers it for the surfaces).
TEMPLATE_PRODUCT_TEST_CASE("conformance: SurfaceFeedback on each surface", "[surfaces][conformance]",
                           (TerminalCase, NonsingularTerminalCase, FastTerminalCase,
                            IntegralSlidingCase, PIDSurfaceCase, GlobalSlidingCase,
                            PredefinedTimeCase),
                           (float, double)) {
  conf::check_api<TestType>();
  conf::check_gains_validation<TestType>();
  conf::check_reset<TestType>();
  conf::check_determinism<TestType>();
  conf::check_bad_gains_change_nothing<TestType>();
  conf::check_good_gains_keep_state<TestType>();
  conf::check_state_round_trip<TestType>();
  conf::check_sampled_controller<TestType>();
}

TEST_CASE("conformance: SurfaceFeedback on a Vector3d integral surface", "[surfaces][conformance]") {
  using Case = IntegralSlidingCase<Eigen::Vector3d>;
  conf::check_state_round_trip<Case>();
  conf::check_good_gains_keep_state<Case>();
  conf::check_sampled_controller<Case>();
  // The law's channel i runs on rows i (e) and 3 + i (ė): against three scalar feedbacks.
  auto vec = Case::make(Case::gains());
  std::vector<IntegralSlidingCase<double>::type> one(
      3, IntegralSlidingCase<double>::make(IntegralSlidingCase<double>::gains()));
  bool same = true;
  for (int k = 0; k < 300; ++k) {
    using X6 = Eigen::Matrix<double, 6, 1>;
    const X6 x = conf::signal_at<X6>(k);
    const hosm::Sample<X6> s{k, k * 1e-3, x, 1e-3};
    const X6 u = vec.output(s);
    vec.advance(s, u);
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector2d xi(x[i], x[3 + i]);
      const hosm::Sample<Eigen::Vector2d> si{k, k * 1e-3, xi, 1e-3};
      const Eigen::Vector2d ui = one[std::size_t(i)].output(si);
      one[std::size_t(i)].advance(si, ui);
      same = same && same_bits(u[i], ui[0]) && u[3 + i] == 0.0;
    }
  }
  CHECK(same);
}

TEST_CASE("sliding surfaces: the closed-loop hot path allocates nothing", "[surfaces][allocation]") {
  using S = double;
  using X = Eigen::Matrix<S, 2, 1>;
  const S T = S(1e-3);
  auto law = hosm::Linear<S>(S(10)) + hosm::SuperTwisting<S>(S(3), S(4));
  auto controller =
      hosm::sampled(hosm::surface_feedback(PIDSurface<S>(S(6), S(8), S(2)), law), T);
  hosm::DoubleIntegrator<S, Push> plant(X(S(1), S(0)), Push{});
  auto loop = hosm::make_loop<hosm::ExplicitEuler>(plant, controller, hosm::StateFeedbackInput<S, 2, 1>{},
                                           10);
  auto vector_feedback =
      IntegralSlidingCase<Eigen::Vector3d>::make(IntegralSlidingCase<Eigen::Vector3d>::gains());
  const long before = g_news.load();
  for (int k = 0; k < 2000; ++k) loop.step();
  double sum = 0.0;
  for (int k = 0; k < 2000; ++k) {
    using X6 = Eigen::Matrix<double, 6, 1>;
    const hosm::Sample<X6> s{k, k * 1e-3, X6::Constant(std::sin(k * 1e-2)), 1e-3};
    const X6 u = vector_feedback.output(s);
    vector_feedback.advance(s, u);
    sum += u[0];
  }
  const long after = g_news.load();
  CHECK(after - before == 0);
  CHECK(std::isfinite(sum));
  CHECK(std::abs(loop.plant_state()[0]) < 1.0);  // it ran: e(0) = 1, decaying
  CHECK(g_news.load() > 0);                     // the counter counts (Catch2 allocates)
}

// --- GlobalSlidingSurface: σ_k = s(e_k, ė_k) − s_0·exp(−β·(t_k − t_0)), s = ė + c·e ----------

TEMPLATE_TEST_CASE("global surface: sigma_0 is zero exactly and the offset is its closed form at t_k = k T",
                   "[surfaces][global]", float, double) {
  using S = TestType;
  using Global = hosm::GlobalSlidingSurface<S>;
  const S c = S(2), beta = S(3), T = S(1e-3);
  for (const S t0 : {S(0), S(0.5)}) {
    for (const auto& [e0, ed0] : {std::pair<S, S>{S(1), S(0)}, {S(-0.37), S(4.5)}, {S(1e3), S(-7)}}) {
      Global g(c, beta);
      // Before the first advance the surface runs through (e, ė): σ = 0 exactly.
      CHECK(g.sigma(e0, ed0, t0) == S(0));
      CHECK(g.offset(t0) == S(0));
      g.advance(e0, ed0, t0);
      CHECK(g.state().started);
      CHECK(g.state().s0 == ed0 + c * e0);
      CHECK(g.sigma(e0, ed0, t0) == S(0));  // exp(0) = 1: s − s_0 = 0 exactly
      const S s0 = ed0 + c * e0;
      // Later samples: the offset is s_0·exp(−β·(t_k − t_0)) at the sample's own time t_k,
      // whatever (e, ė) the surface was advanced with in between (it keeps only s_0, t_0).
      for (const int k : {1, 10, 250, 1000, 5000}) {
        const S tk = t0 + static_cast<S>(k) * T;
        g.advance(S(k), S(-k), tk);
        const long double expected_offset =
            static_cast<long double>(s0) *
            std::exp(-static_cast<long double>(beta) * static_cast<long double>(tk - t0));
        CAPTURE(k, e0, ed0, t0);
        CHECK(std::abs(static_cast<long double>(g.offset(tk)) - expected_offset) <=
              4 * static_cast<long double>(std::numeric_limits<S>::epsilon()) * std::abs(s0));
        const S e = S(0.25), ed = S(-0.5);
        CHECK(g.sigma(e, ed, tk) == ed + c * e - g.offset(tk));
      }
      g.reset();
      CHECK_FALSE(g.state().started);
      CHECK(g.sigma(S(3), S(1), S(9)) == S(0));  // starts again
    }
  }
  // A Vector3d surface is its channels as scalar surfaces, bit for bit.
  hosm::GlobalSlidingSurface<Eigen::Vector3d> vec(2.0, 3.0);
  const Eigen::Vector3d e0(1.0, -2.0, 1e-3), ed0(0.5, 0.0, -8.0);
  vec.advance(e0, ed0, 0.0);
  const Eigen::Vector3d sv = vec.sigma(Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(-1, 0, 1), 0.125);
  for (int i = 0; i < 3; ++i) {
    hosm::GlobalSlidingSurface<double> one(2.0, 3.0);
    one.advance(e0[i], ed0[i], 0.0);
    CHECK(same_bits(sv[i], one.sigma(0.1 * (i + 1), double(i - 1), 0.125)));
  }
}

TEST_CASE("global surface: bad gains are rejected naming the parameter and its value", "[surfaces][global]") {
  const auto bad_beta = hosm::try_make<hosm::GlobalSlidingSurface<double>>(2.0, -1.0);
  REQUIRE_FALSE(bad_beta.ok());
  CHECK(std::string(bad_beta.error().parameter) == "beta");
  CHECK(bad_beta.error().value == -1.0);
  CHECK_THAT(bad_beta.error().message(), ContainsSubstring("GlobalSlidingSurface"));
  CHECK(std::string(hosm::GlobalSlidingSurface<float>::check(0.0f, 1.0f).parameter) == "c");
  CHECK_THROWS_AS(hosm::GlobalSlidingSurface<double>(std::nan(""), 1.0), std::invalid_argument);
  hosm::GlobalSlidingSurface<double> g(2.0, 3.0);
  g.advance(1.0, 0.0, 0.0);
  const auto before = g.state();
  CHECK_FALSE(g.set_gains({2.0, 0.0}).ok());
  CHECK(g.gains() == hosm::GlobalSlidingSurface<double>::Gains{2.0, 3.0});
  REQUIRE(g.set_gains({1.0, 0.5}).ok());
  CHECK(g.state() == before);  // s_0, t_0 kept
}

namespace {

struct GlobalRun {
  double max_abs_sigma_all = 0;  // max |σ_k| over every sample from k = 0
  double max_abs_sigma = 0;      // max |σ_k| over the last 2 s
  double max_abs_e = 0;          // max |e| over the last 2 s
  double s0 = 0;                 // the nominal surface's value at k = 0
};

/// As run_double_integrator: ÿ = u + d(t) from (1, 0), −10·σ + super-twisting (ρ1 = 3,
/// ρ0 = 4) on σ of the global surface, T = 1 ms, 10 Euler sub-steps, 10 s; σ recorded from k = 0.
/// `nominal`: the surface started with s_0 = 0, i.e. the plain ė + c·e (for comparison).
template <class S>
GlobalRun run_global(S c, S beta, bool nominal = false) {
  using X = Eigen::Matrix<S, 2, 1>;
  const S T = S(1e-3);
  auto law = hosm::Linear<S>(S(10)) + hosm::SuperTwisting<S>(S(3), S(4));
  hosm::GlobalSlidingSurface<S> surface(c, beta);
  if (nominal) surface.set_state({S(0), S(0), true});
  auto controller = hosm::sampled(hosm::surface_feedback(surface, law), T);
  hosm::DoubleIntegrator<S, Push> plant(X(S(1), S(0)), Push{});
  auto loop = hosm::make_loop<hosm::ExplicitEuler>(plant, controller, hosm::StateFeedbackInput<S, 2, 1>{}, 10);
  GlobalRun r;
  loop.run(S(10), [&](const auto& s) {
    const hosm::Sample<X> sample{s.index, s.time, s.sigma, T};
    const double sigma = double(std::abs(s.controller.law().surface_value(sample)));
    if (s.index == 0) r.s0 = double(s.controller.law().surface().nominal(s.sigma[0], s.sigma[1]));
    r.max_abs_sigma_all = std::max(r.max_abs_sigma_all, sigma);
    if (s.time < S(8)) return;
    r.max_abs_sigma = std::max(r.max_abs_sigma, sigma);
    r.max_abs_e = std::max(r.max_abs_e, double(std::abs(s.plant_state[0])));
  });
  return r;
}


}  // namespace

TEST_CASE("closed loop: the global surface has no reaching phase on the double integrator",
          "[surfaces][global][loop]") {
  // The nominal surface ė + c·e starts at s_0 = c·e(0) = 2: the reaching phase a law on it
  // must cross. The global surface starts at σ_0 = 0; the same law (which has no equivalent
  // control: super-twisting's integral starts at 0 while σ̇(0) = d(0) + β·s_0) lets |σ| grow
  // only to a few per cent of s_0 before it holds it (figures in the comments, x86-64 g++ 12 -O0).
  const GlobalRun nominal = run_global<double>(2.0, 1.0, true);
  const GlobalRun slow = run_global<double>(2.0, 1.0);
  const GlobalRun fast = run_global<double>(2.0, 3.0);
  const GlobalRun slow_float = run_global<float>(2.0f, 1.0f);
  CAPTURE(nominal.max_abs_sigma_all, slow.max_abs_sigma_all, slow.max_abs_sigma, slow.max_abs_e,
          fast.max_abs_sigma_all, fast.max_abs_sigma, fast.max_abs_e, slow_float.max_abs_sigma_all,
          slow_float.max_abs_sigma, slow_float.max_abs_e);
  CHECK(slow.s0 == 2.0);
  CHECK(nominal.max_abs_sigma_all == 2.0);               // σ_0 = s_0 on the nominal surface
  CHECK(slow.max_abs_sigma_all < 0.1 * slow.s0);         // 0.0803 (β = 1)
  CHECK(fast.max_abs_sigma_all < 0.25 * fast.s0);        // 0.239 (β = 3)
  CHECK(slow_float.max_abs_sigma_all < 0.1 * slow_float.s0);  // 0.0803
  // On σ = 0, ė + c·e = s_0·exp(−β·t): e(t) = s_0/(c − β)·exp(−β·t) + (e_0 − s_0/(c − β))·exp(−c·t),
  // 2·e^(−8) − e^(−16) = 6.708e-4 at t = 8 s for c = 2, β = 1 (measured max over [8, 10] s: 6.704e-4).
  const double e8 = 2.0 * std::exp(-8.0) - std::exp(-16.0);
  CHECK(std::abs(slow.max_abs_e - e8) < 2e-3 * e8);
  CHECK(std::abs(slow_float.max_abs_e - e8) < 2e-3 * e8);
  // With β = 3 the offset is 2·e^(−24) by t = 8 s: the band is super-twisting's, as on the
  // integral surface above.
  CHECK(fast.max_abs_sigma < 3e-5);  // 6.09e-6
  CHECK(fast.max_abs_e < 2.5e-6);    // 4.62e-7
}

// --- PredefinedTimeSurface: σ = ė + (1/(p·T_c))·exp(|e|^p)·sig(e)^(1−p) -----------------------

TEMPLATE_TEST_CASE("predefined-time surface: sigma and the settling time at chosen points",
                   "[surfaces][predefined]", float, double) {
  using S = TestType;
  using hosm::PredefinedTimeSurface;
  // T_c = 2, p = ½: at e = 4, |e|^p = 2 and sig(4)^½ = 2, so Φ = e²·2/(½·2) = 2e² = 14.7781.
  const PredefinedTimeSurface<S> half(S(2), S(0.5));
  const S phi4 = S(2) * std::exp(S(2));
  CHECK(near(half.sigma(S(4), S(-1)), phi4 - S(1), phi4));
  CHECK(near(half.sigma(S(-4), S(0)), -phi4, phi4));
  // At e = 0 (and a subnormal e, flushed) σ = ė; near 0, Φ ≈ (1/(p·T_c))·|e|^(1−p) (continuous).
  CHECK(half.sigma(S(0), S(0.25)) == S(0.25));
  CHECK(half.sigma(std::numeric_limits<S>::denorm_min(), S(0.25)) == S(0.25));
  CHECK(near(half.sigma(S(1e-6), S(0)), S(1e-3) * std::exp(S(1e-3)), S(1e-3)));
  // p = 1: Φ = exp(|e|)·sign(e)/T_c, a jump of 2/T_c at e = 0.
  const PredefinedTimeSurface<S> one(S(0.5), S(1));
  CHECK(near(one.sigma(S(-1), S(0.25)), S(0.25) - S(2) * std::exp(S(1)), S(6)));
  CHECK(near(one.sigma(S(1e-6), S(0)), S(2) * std::exp(S(1e-6)), S(2)));
  // p = ¼ through pow: e = 16, |e|^p = 2, |e|^(1−p) = 8: Φ = e²·8/(¼·1) = 32e².
  const PredefinedTimeSurface<S> quarter(S(1), S(0.25));
  const S phi16 = S(32) * std::exp(S(2));
  CHECK(near(quarter.sigma(S(16), S(3)), phi16 + S(3), phi16, S(16)));
  // T(e_0) = T_c·(1 − exp(−|e_0|^p)): 2·(1 − e^(−2)) = 1.72933 at e_0 = ±4, 0 at e_0 = 0, < T_c.
  CHECK(near(half.settling_time(S(4)), S(2) * (S(1) - std::exp(S(-2))), S(2)));
  CHECK(half.settling_time(S(-4)) == half.settling_time(S(4)));
  CHECK(half.settling_time(S(0)) == S(0));
  CHECK(half.settling_time(S(100)) < S(2));  // 2·(1 − e^(−10))
  CHECK(one.settling_time(S(3)) < S(0.5));
  // Vector channels are the scalar surfaces bit for bit.
  using V = Eigen::Matrix<S, 3, 1>;
  const PredefinedTimeSurface<V> vec(S(2), S(0.5));
  const V e(S(4), S(-0.3), std::numeric_limits<S>::denorm_min());
  const V edot(S(-1), S(2), S(0.5));
  const V sv = vec.sigma(e, edot);
  const V tv = vec.settling_time(e);
  for (int i = 0; i < 3; ++i) {  // equal values, none NaN
    CHECK(sv[i] == half.sigma(e[i], edot[i]));
    CHECK(tv[i] == half.settling_time(e[i]));
  }
}

TEST_CASE("predefined-time surface: bad gains are rejected naming the parameter and its value",
          "[surfaces][predefined][config]") {
  using hosm::PredefinedTimeSurface;
  REQUIRE_THROWS_WITH((PredefinedTimeSurface<double>(0.0, 0.5)),
                      ContainsSubstring("PredefinedTimeSurface: parameter 'tc'") &&
                          ContainsSubstring("got 0"));
  REQUIRE_THROWS_WITH((PredefinedTimeSurface<float>(1.0f, 1.5f)),
                      ContainsSubstring("parameter 'p'") && ContainsSubstring("(0, 1]") &&
                          ContainsSubstring("1.5"));
  CHECK(std::string(PredefinedTimeSurface<double>::check(-2.0, 0.5).parameter) == "tc");
  CHECK(std::string(PredefinedTimeSurface<double>::check(std::nan(""), 0.5).parameter) == "tc");
  CHECK(std::string(PredefinedTimeSurface<double>::check(1.0, 0.0).parameter) == "p");
  CHECK(std::string(PredefinedTimeSurface<double>::check(1.0, std::nan("")).parameter) == "p");
  CHECK(PredefinedTimeSurface<double>::check(1.0, 1.0).ok());
  CHECK(std::string(hosm::try_make<PredefinedTimeSurface<double>>(1.0, -0.5).error().parameter) ==
        "p");
  PredefinedTimeSurface<double> pts(2.0, 0.5);
  CHECK_FALSE(pts.set_gains({2.0, 2.0}).ok());
  CHECK(pts.gains() == PredefinedTimeSurface<double>::Gains{2.0, 0.5});
  REQUIRE(pts.set_gains({1.0, 1.0}).ok());
  CHECK(std::abs(pts.sigma(1.0, 0.0) - std::exp(1.0)) < 1e-12);
}

namespace {

struct Reach {
  double hit = -1;     // the first t_k with |e_k| <= tol (−1: never)
  double max_after = 0;  // max |e_k| from the hit to 1.5·T_c
};

/// The motion on σ = 0 as a sampled loop: ė = v with v held over each period T (so e_{k+1} =
/// e_k + T·v_k exactly), v_k the rate that puts σ_k = 0, v_k = −Φ(e_k) = −σ(e_k, 0).
template <class S>
Reach reach(const hosm::PredefinedTimeSurface<S>& surface, S e0, S T, S tol) {
  const S tc = surface.gains().tc;
  const long n = long(S(1.5) * tc / T);
  Reach r;
  S e = e0;
  for (long k = 0; k <= n; ++k) {
    if (r.hit < 0 && std::abs(e) <= tol) r.hit = double(S(k) * T);
    if (r.hit >= 0) r.max_after = std::max(r.max_after, double(std::abs(e)));
    e += T * -surface.sigma(e, S(0));
  }
  return r;
}

}  // namespace

TEST_CASE("predefined-time surface: on sigma = 0 e reaches 0 before T_c from every initial condition",
          "[surfaces][predefined][loop]") {
  // T = 10 µs; |e| <= 1e-6 counts as reached for p < 1 (the sampled loop's band near 0 is about
  // (T/(p·T_c))^(1/p), 4e-10 for p = ½), 2·T/T_c for p = 1 (there Φ(0+) = 1/T_c: the loop
  // chatters by T·Φ). The hit must come before T_c, and at the closed form T_c·(1 − exp(−|e_0|^p))
  // to within 1e-3·T_c (figures in the comments, x86-64 g++ 12 -O0). The sampled loop needs
  // T·Φ(e_0) < 2·|e_0| (else the first step overshoots further than e_0): the initial
  // conditions are chosen inside that range. |e| = tol is itself reached at the closed form
  // T_c·(exp(−tol^p) − exp(−|e_0|^p)) (from exp(−|e|^p) growing at the rate 1/T_c), which is what
  // the hit is compared with; the gap tol → 0 takes T_c·(1 − exp(−tol^p)) more, still < T_c.
  const double T = 1e-5;
  struct Case {
    double tc, p;
    std::vector<double> e0;
  };
  const Case cases[] = {{1.0, 0.5, {1e-3, 0.5, 3.0, 20.0, -60.0}},
                        {2.0, 0.25, {-1e-2, 1.0, 50.0, 1e4}},
                        {0.5, 1.0, {0.1, -1.0, 5.0}}};
  double worst_gap = 0;  // max |hit − T(e_0)| / T_c
  double worst_hit = 0;  // max hit / T_c
  for (const Case& c : cases) {
    const hosm::PredefinedTimeSurface<double> surface(c.tc, c.p);
    const double tol = c.p < 1.0 ? 1e-6 : 2.0 * T / c.tc;
    for (const double e0 : c.e0) {
      const Reach r = reach(surface, e0, T, tol);
      const double predicted =
          c.tc * (std::exp(-std::pow(tol, c.p)) - std::exp(-std::pow(std::abs(e0), c.p)));
      CAPTURE(c.tc, c.p, e0, r.hit, predicted, r.max_after);
      REQUIRE(r.hit >= 0);
      CHECK(r.hit < c.tc);
      CHECK(surface.settling_time(e0) < c.tc);
      CHECK(std::abs(r.hit - predicted) < 1e-3 * c.tc);  // worst 7.8e-5·T_c
      CHECK(r.max_after <= tol);
      worst_gap = std::max(worst_gap, std::abs(r.hit - predicted) / c.tc);
      worst_hit = std::max(worst_hit, r.hit / c.tc);
    }
  }
  CAPTURE(worst_gap, worst_hit);
  CHECK(worst_hit < 1.0);  // 0.99849 (T_c = 1, p = ½, e_0 = −60: T(e_0) = 1 − e^(−7.75))
  // float: the same property at one point (T_c = 1, p = ½, e_0 = 3, tol = 1e-5: |e| = tol at
  // exp(−√1e-5) − exp(−√3) = 0.8199).
  const Reach rf = reach(hosm::PredefinedTimeSurface<float>(1.0f, 0.5f), 3.0f, 1e-5f, 1e-5f);
  CAPTURE(rf.hit);
  CHECK(rf.hit > 0.0);
  CHECK(rf.hit < 1.0);
  CHECK(std::abs(rf.hit - (std::exp(-std::sqrt(1e-5)) - std::exp(-std::sqrt(3.0)))) < 1e-3);
}

TEST_CASE("closed loop: the predefined-time surface drives the double integrator to e = 0",
          "[surfaces][predefined][loop]") {
  // The law of the other surfaces' closed-loop test (−10·σ + super-twisting ρ1 = 3, ρ0 = 4),
  // e(0) = 1, band over t ∈ [8, 10] s (figures in the comments, x86-64 g++ 12 -O0).
  const Band pts = run_double_integrator<double>(hosm::PredefinedTimeSurface<double>(2.0, 0.5));
  CAPTURE(pts.max_abs_e, pts.max_abs_edot, pts.max_abs_sigma);
  CHECK(pts.e0 == 1.0);
  // Like the terminal surfaces, σ̇ carries Φ'(e)·ė, unbounded at e = 0 for p < 1: σ's band is
  // wider than on the linear-type surfaces, e's still small.
  CHECK(pts.max_abs_sigma < 1e-2);   // 1.73e-3
  CHECK(pts.max_abs_e < 1.25e-5);    // 2.46e-6
}
