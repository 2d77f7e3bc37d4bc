/// @file
/// batch_row/<scenario>: one row of hosm::paper::run_batch_row (the work of one run of
/// `hosm.simulate_batch`): a paper scenario with its default parameters over tf = 2 s
/// (T = 10⁻³ s, 100 Euler sub-steps: 2 000 samples, 2·10⁵ sub-steps), recorded and measured.
/// The C++ reference of bench/python_batch.py, which times the same rows through Python.

#include "bench_common.hpp"

#include "hosm/paper/batch.hpp"

#include <benchmark/benchmark.h>

#include <vector>

namespace {

namespace hp = hosm::paper;

/// The run length of the batch benchmarks [s] (bench/python_batch.py uses the same).
constexpr double batch_tf = 2.0;

template <hp::Scenario S>
void batch_row(benchmark::State& state) {
  const hp::BatchLayout layout = hp::batch_layout(S);
  std::vector<double> row(layout.defaults.begin(), layout.defaults.end());
  row[layout.index("tf")] = batch_tf;
  double sigma = 0.0;
  for (auto _ : state) {
    sigma = hp::run_batch_row(S, row, hosm_bench::paper_substeps).max_abs_sigma;
    hosm_bench::keep(sigma);
  }
  state.counters["max_abs_sigma"] = sigma;
}

}  // namespace

BENCHMARK(batch_row<hp::Scenario::smooth>)
    ->Name("batch_row/smooth")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(batch_row<hp::Scenario::super_twisting>)
    ->Name("batch_row/super_twisting")
    ->Unit(benchmark::kMillisecond);
