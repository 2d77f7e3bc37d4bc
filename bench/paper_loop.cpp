/// @file
/// paper_loop/<scenario>/<integrator>: one whole paper run with hosm::SampledDataLoop
/// (T = 10⁻³ s, 100 sub-steps, 10 s, σ(0) = 1, no recording), and
/// paper_loop_handwritten/smooth/euler, the same run as one plain loop. The ratio
/// paper_loop/smooth/euler / paper_loop_handwritten/smooth/euler is the zero-overhead figure
/// of the loop (bench/check_ratios.py). Each benchmark also reports the σ it ends at
/// (counter sigma_end): the library and the hand-written run must agree bit for bit.

#include "bench_common.hpp"
#include "handwritten.hpp"

#include "hosm/actuators/ideal.hpp"
#include "hosm/actuators/lag_cascade.hpp"
#include "hosm/paper/laws.hpp"
#include "hosm/plants/sliding_variable_plant.hpp"
#include "hosm/core/explicit_euler.hpp"
#include "hosm/sim/rk4.hpp"
#include "hosm/sim/sampled_data_loop.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>

namespace {

using namespace hosm_bench;

/// Figs. 1–3: eq. 14 controller, ideal actuator.
template <class Integ>
auto smooth_loop() {
  using V = double;
  using Controller = hosm::SampledController<hosm::paper::Eq14Law<V>>;
  return hosm::SampledDataLoop<hosm::SlidingVariablePlant<V>, Controller, hosm::IdealActuator<V>,
                               Integ>(
      hosm::SlidingVariablePlant<V>(paper_sigma0), hosm::paper::eq14<V>(paper_T),
      hosm::IdealActuator<V>{}, paper_substeps);
}

/// Figs. 8–9: eq. 19 super-twisting controller, the actuator of eq. 17.
template <class Integ>
auto super_twisting_actuator_loop() {
  using V = double;
  using Controller = hosm::SampledController<hosm::paper::Eq19Law<V>>;
  return hosm::SampledDataLoop<hosm::SlidingVariablePlant<V>, Controller, hosm::SecondOrderLag<V>,
                               Integ>(
      hosm::SlidingVariablePlant<V>(paper_sigma0), hosm::paper::eq19<V>(paper_T),
      hosm::SecondOrderLag<V>{}, paper_substeps);
}

template <class MakeLoop>
void run_paper_loop(benchmark::State& state, MakeLoop make_loop) {
  double sigma_end = 0.0;
  std::int64_t faults = 0;
  for (auto _ : state) {
    auto loop = make_loop();
    loop.run(paper_tf);
    sigma_end = loop.plant_state();
    faults += loop.controller().fault_count();
    keep(sigma_end);
  }
  if (faults != 0 || !std::isfinite(sigma_end)) state.SkipWithError("the paper run faulted");
  state.counters["sigma_end"] = sigma_end;
}

template <class Integ>
void smooth(benchmark::State& state) {
  run_paper_loop(state, smooth_loop<Integ>);
}
template <class Integ>
void super_twisting_actuator(benchmark::State& state) {
  run_paper_loop(state, super_twisting_actuator_loop<Integ>);
}

void smooth_euler_handwritten(benchmark::State& state) {
  const auto samples = static_cast<long long>(std::llround(paper_tf / paper_T));
  double sigma_end = 0.0;
  for (auto _ : state) {
    sigma_end =
        handwritten::paper_loop_smooth_euler(paper_sigma0, paper_T, paper_substeps, samples);
    keep(sigma_end);
  }
  if (!std::isfinite(sigma_end)) state.SkipWithError("the handwritten paper run diverged");
  state.counters["sigma_end"] = sigma_end;
}

/// The physical floor of one Euler run: the 10⁶ sub-steps' exp(σ) and sin(t) alone, on
/// the same arguments, chained through σ as in the real run.
void euler_floor(benchmark::State& state) {
  const auto samples = static_cast<long long>(std::llround(paper_tf / paper_T));
  double acc = 0.0;
  for (auto _ : state) {
    double sigma = 1e-6;
    for (long long k = 0; k < samples; ++k) {
      for (int j = 0; j < paper_substeps; ++j) {
        const double t = paper_T * (static_cast<double>(k) +
                                    static_cast<double>(j) / static_cast<double>(paper_substeps));
        sigma = 1e-6 * (std::exp(sigma) + std::sin(t));
      }
    }
    acc = sigma;
    keep(acc);
  }
}

auto* as_paper_run(benchmark::internal::Benchmark* b) {
  return with_statistics(b)->Unit(benchmark::kMillisecond);
}

[[maybe_unused]] const bool registered = [] {
  as_paper_run(benchmark::RegisterBenchmark("paper_loop/smooth/euler", smooth<hosm::ExplicitEuler>));
  as_paper_run(benchmark::RegisterBenchmark("paper_loop_handwritten/smooth/euler",
                                            smooth_euler_handwritten));
  as_paper_run(benchmark::RegisterBenchmark("paper_loop/smooth/rk4", smooth<hosm::RK4>));
  as_paper_run(benchmark::RegisterBenchmark("paper_loop/super_twisting_actuator/euler",
                                            super_twisting_actuator<hosm::ExplicitEuler>));
  as_paper_run(benchmark::RegisterBenchmark("paper_loop/super_twisting_actuator/rk4",
                                            super_twisting_actuator<hosm::RK4>));
  as_paper_run(benchmark::RegisterBenchmark("floor/paper_loop/euler", euler_floor));
  return true;
}();

}  // namespace
