// filter_study: which low-pass filter on the observer's estimate keeps the smooth law's T²?
// (issue 18, item 4). A study program, not part of paper_run.
//
//   filter_study [--tf SECONDS] [--substeps N] [--quick]
//
// Every candidate replaces the paper's cascade (16) in eq. (14): u = −10σ − 0.05·sig(σ)^½
// − 5·∫sig(σ)^⅓ − F(f̂), with the observer (15) unchanged. For each it prints
//  - the asymptotic order: the slope of max|σ| over T = 2.5e-4 … 3.9e-6 s (RK4, N sub-steps,
//    runs of tf seconds, the measure over the second half; hosm/paper/accuracy_chain.hpp);
//  - at the paper's T = 1e-3 s (Euler, 100 sub-steps, 10 s): max|σ| and hf_fraction of u̇;
//  - with the actuator of eq. (17) (Euler, 100 sub-steps, 20 s): max|σ| and hf_fraction.
// --quick: the asymptotic sweep stops at 1.5625e-5 s.
//
// Candidates: the paper's cascade; none (the raw f̂, scenario smooth_no_filter); a linear
// critically damped second-order low-pass (ω = 50 and 200 rad/s); a moving average of f̂
// over the last m samples (m = 8, 32, applied twice); Levant's differentiator of order 1 and
// 2 (L = 2) used as a filter (its z_0).

#include "cli.hpp"

#include "hosm/actuators/ideal.hpp"
#include "hosm/actuators/lag_cascade.hpp"
#include "hosm/controllers/disturbance_compensation.hpp"
#include "hosm/controllers/linear.hpp"
#include "hosm/controllers/sampled_controller.hpp"
#include "hosm/controllers/smooth_pi.hpp"
#include "hosm/differentiators/levant_differentiator.hpp"
#include "hosm/filters/filter_cascade.hpp"
#include "hosm/observers/super_twisting_observer.hpp"
#include "hosm/paper/accuracy_chain.hpp"
#include "hosm/paper/laws.hpp"
#include "hosm/paper/scenarios.hpp"
#include "hosm/core/explicit_euler.hpp"
#include "hosm/sim/rk4.hpp"

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <future>
#include <string>
#include <vector>

namespace {

namespace hp = hosm::paper;
namespace ex = hosm::examples;
using S = double;

/// Critically damped linear low-pass, y'' + 2ω·y' + ω²·y = ω²·x, forward Euler at T (the
/// baseline: linear, so it cannot rectify the observer's chattering). Models Filter.
class LinearSecondOrderFilter {
 public:
  using signal_type = S;
  using scalar_type = S;
  explicit LinearSecondOrderFilter(S omega) : omega_(omega) {}
  [[nodiscard]] S output() const noexcept { return y_; }
  void advance(S x, S T) noexcept {
    const S a = omega_ * omega_ * (x - y_) - 2 * omega_ * v_;
    y_ += T * v_;
    v_ += T * a;
  }
  void reset() noexcept { y_ = v_ = 0; }

 private:
  S omega_;
  S y_ = 0, v_ = 0;
};

/// The mean of the last M inputs (a linear FIR filter; 0 until the first input). Models Filter.
template <std::size_t M>
class MovingAverage {
 public:
  using signal_type = S;
  using scalar_type = S;
  [[nodiscard]] S output() const noexcept { return count_ == 0 ? S(0) : sum_ / static_cast<S>(count_); }
  void advance(S x, S) noexcept {
    if (count_ == M) sum_ -= window_[next_];
    else ++count_;
    window_[next_] = x;
    sum_ += x;
    next_ = (next_ + 1) % M;
  }
  void reset() noexcept { *this = MovingAverage{}; }

 private:
  std::array<S, M> window_{};
  S sum_ = 0;
  std::size_t count_ = 0, next_ = 0;
};

template <class F>
[[nodiscard]] auto law_with(F filter) {
  return hosm::Linear<S>{S(10)} + hosm::SmoothPI<S>{S(0.05), S(5)} +
         hosm::DisturbanceCompensation{hosm::SuperTwistingObserver<S>{S(3), S(4)}, std::move(filter)};
}
template <class F>
[[nodiscard]] auto law18_with(F filter) {  // eq. (18)'s gains and deadband with the candidate
  return hosm::Linear<S>{S(10)} +
         hosm::Deadbanded{hosm::SmoothPI<S>{S(0.01), S(1)}, hosm::Deadband<S>{S(2.5e-6)}} +
         hosm::DisturbanceCompensation{hosm::SuperTwistingObserver<S>{S(3), S(4)}, std::move(filter)};
}

struct Row {
  std::string name;
  std::vector<S> periods, sigma;
  S order = 0;
  hp::ScenarioMetrics<S> paper_T{}, actuator{};
  double seconds = 0;
};

template <class MakeLaw, class MakeLaw18>
Row study(std::string name, MakeLaw make, MakeLaw18 make18, const std::vector<S>& periods,
          const hp::AsymptoticSettings& a) {
  const auto start = std::chrono::steady_clock::now();
  Row r;
  r.name = std::move(name);
  r.periods = periods;
  r.sigma.reserve(periods.size());
  for (const S T : periods) {
    hp::RunSettings<S> s;
    s.sample_period = T;
    s.substeps = a.substeps;
    s.tf = a.tf;
    const auto m = hp::detail::chain_run<hosm::RK4>(s, hosm::SampledController(make(), T));
    r.sigma.push_back(*m[hp::ChainQuantity::sigma]);
  }
  r.order = hosm::analysis::accuracy_order(r.periods, r.sigma);
  hp::RunSettings<S> p = hp::paper_settings(hp::Scenario::smooth);
  r.paper_T = hp::measure(hp::detail::record_run<hosm::ExplicitEuler>(
      hp::Scenario::smooth, p, hosm::SampledController(make(), p.sample_period),
      hosm::IdealActuator<S>{}));
  hp::RunSettings<S> q = hp::paper_settings(hp::Scenario::smooth_actuator);
  r.actuator = hp::measure(hp::detail::record_run<hosm::ExplicitEuler>(
      hp::Scenario::smooth_actuator, q, hosm::SampledController(make18(), q.sample_period),
      hosm::SecondOrderLag<S>{}));
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  return ex::run_main("filter_study", [&] {
    const ex::CommandLine cl(argc, argv, {"tf", "substeps"}, {"quick", "help"});
    if (cl.has("help")) {
      std::printf("Usage: filter_study [--tf SECONDS] [--substeps N] [--quick]\n");
      return 0;
    }
    hp::AsymptoticSettings a;
    if (const auto v = cl.last("tf")) a.tf = ex::parse_positive("tf", *v);
    if (const auto v = cl.last("substeps")) a.substeps = ex::parse_count("substeps", *v, 1000);
    std::vector<S> periods{0.25e-3, 6.25e-5, 1.5625e-5};
    if (!cl.has("quick")) periods.push_back(3.90625e-6);

    using Ma8 = MovingAverage<8>;
    using Ma32 = MovingAverage<32>;
    std::vector<std::future<Row>> tasks;
    const auto launch = [&](std::string name, auto make, auto make18) {
      tasks.push_back(std::async(std::launch::async, [=, &periods, &a] {
        return study(name, make, make18, periods, a);
      }));
    };
    launch("paper cascade (16)", [] { return law_with(hosm::paper::paper_filter_cascade<S>()); },
           [] { return law18_with(hosm::paper::paper_filter_cascade<S>()); });
    launch("none (raw f_hat)", [] { return hp::eq14_no_filter_law<S>(); },
           [] {
             return hosm::Linear<S>{S(10)} +
                    hosm::Deadbanded{hosm::SmoothPI<S>{S(0.01), S(1)}, hosm::Deadband<S>{S(2.5e-6)}} +
                    hp::ObserverCompensation{hosm::SuperTwistingObserver<S>{S(3), S(4)}};
           });
    launch("linear 2nd order, w = 50", [] { return law_with(LinearSecondOrderFilter(50)); },
           [] { return law18_with(LinearSecondOrderFilter(50)); });
    launch("linear 2nd order, w = 200", [] { return law_with(LinearSecondOrderFilter(200)); },
           [] { return law18_with(LinearSecondOrderFilter(200)); });
    launch("moving average m = 8, twice",
           [] { return law_with(hosm::FilterCascade{Ma8{}, Ma8{}}); },
           [] { return law18_with(hosm::FilterCascade{Ma8{}, Ma8{}}); });
    launch("moving average m = 32, twice",
           [] { return law_with(hosm::FilterCascade{Ma32{}, Ma32{}}); },
           [] { return law18_with(hosm::FilterCascade{Ma32{}, Ma32{}}); });
    launch("Levant n = 1, L = 2", [] { return law_with(hosm::LevantDifferentiator<S, 1>(2.0)); },
           [] { return law18_with(hosm::LevantDifferentiator<S, 1>(2.0)); });
    launch("Levant n = 2, L = 2", [] { return law_with(hosm::LevantDifferentiator<S, 2>(2.0)); },
           [] { return law18_with(hosm::LevantDifferentiator<S, 2>(2.0)); });

    std::printf("asymptotic order: RK4, tau = T/%d, tf = %s s, T = %s ... %s s\n", a.substeps,
                ex::to_text(a.tf).c_str(), ex::to_text(periods.front()).c_str(),
                ex::to_text(periods.back()).c_str());
    std::printf("| filter | order | max|sigma| per T | max|sigma| T=1e-3 | hf T=1e-3 | "
                "max|sigma| eq.17 | hf eq.17 | time |\n");
    for (auto& t : tasks) {
      const Row r = t.get();
      std::string per;
      for (const S v : r.sigma) per += (per.empty() ? "" : " ") + ex::to_text(v);
      std::printf("| %s | %.2f | %s | %.3g | %.3f | %.3g | %.3f | %.0f s |\n", r.name.c_str(),
                  r.order, per.c_str(), r.paper_T.max_abs_sigma, r.paper_T.hf_fraction,
                  r.actuator.max_abs_sigma, r.actuator.hf_fraction, r.seconds);
      std::fflush(stdout);
    }
    return 0;
  });
}
