#pragma once
/// @file
/// Two filters in series, and the paper's cascade of eq. (16): f̂_smooth = z1.
/// Equations: `docs/equations.md#eq-13`, `docs/equations.md#eq-16`.

#include "hosm/core/concepts.hpp"
#include "hosm/core/convergence.hpp"
#include "hosm/core/hot_path.hpp"
#include "hosm/core/tuning.hpp"
#include "hosm/filters/nonlinear_manifold_filter.hpp"
#include "hosm/filters/super_twisting_filter.hpp"

#include <concepts>
#include <utility>

namespace hosm {

/// y = second(first(x)). One forward-Euler step of the joint system: both stages step from
/// their prior states, the second one fed with the first one's prior output
/// (`second.advance(first.output()); first.advance(x)`: the stages' states are independent,
/// so this is `mid = first.output(); first.advance(x); second.advance(mid)` without copying
/// mid). Models Filter.
template <Filter First, Filter Second>
  requires std::same_as<typename First::signal_type, typename Second::signal_type>
class FilterCascade {
 public:
  /// The signal type of both stages.
  using signal_type = typename First::signal_type;
  /// The scalar type of one channel.
  using scalar_type = scalar_of<signal_type>;

  /// The gains of both stages.
  struct Gains {
    /// The first stage's gains.
    typename First::Gains first;
    /// The second stage's gains.
    typename Second::Gains second;
    /// The first stage's check, then the second's.
    [[nodiscard]] ConfigStatus check() const noexcept {
      return config::first_error(first.check(), second.check());
    }
    /// Member-by-member comparison.
    bool operator==(const Gains&) const = default;
  };
  /// The states of both stages.
  struct State {
    /// The first stage's state.
    typename First::State first;
    /// The second stage's state.
    typename Second::State second;
    /// Member-by-member comparison.
    bool operator==(const State&) const = default;
  };

  /// `first`, then `second` fed with its output.
  FilterCascade(First first, Second second)
      : first_(std::move(first)), second_(std::move(second)) {}

  /// y_k, the second stage's output from its prior state.
  [[nodiscard]] decltype(auto) output() const noexcept { return second_.output(); }

  /// Steps both stages from their prior states: second with first's prior output, first with `input`.
  HOSM_HOT_PATH void advance(const signal_type& input, scalar_type T) noexcept {
    second_.advance(first_.output(), T);
    first_.advance(input, T);
  }

  /// Channel i of `output()` (ChannelwiseFilter, when both stages have channel kernels).
  [[nodiscard]] scalar_type output_channel(int i) const noexcept
    requires(ChannelwiseFilter<First> && ChannelwiseFilter<Second>)
  {
    return second_.output_channel(i);
  }
  /// Channel i of `advance`, in the same order.
  void advance_channel(scalar_type input, scalar_type T, int i) noexcept
    requires(ChannelwiseFilter<First> && ChannelwiseFilter<Second>)
  {
    second_.advance_channel(first_.output_channel(i), T, i);
    first_.advance_channel(input, T, i);
  }

  /// Resets both stages.
  void reset() noexcept {
    first_.reset();
    second_.reset();
  }

  /// The first stage.
  [[nodiscard]] const First& first() const noexcept { return first_; }
  /// The second stage.
  [[nodiscard]] const Second& second() const noexcept { return second_; }
  /// The first stage, mutable (to set its convergence rule, say).
  [[nodiscard]] First& first() noexcept { return first_; }
  /// The second stage, mutable.
  [[nodiscard]] Second& second() noexcept { return second_; }

  /// Both stages' gains now.
  [[nodiscard]] Gains gains() const noexcept
    requires(Tunable<First> && Tunable<Second>)
  {
    return {first_.gains(), second_.gains()};
  }
  /// Replaces both stages' gains when `g.check()` passes (both checked before either changes)
  /// and returns its status; otherwise changes nothing. Both stages' states are kept.
  ConfigStatus set_gains(const Gains& g) noexcept
    requires(Tunable<First> && Tunable<Second>)
  {
    const ConfigStatus status = g.check();
    if (status.ok()) {
      (void)first_.set_gains(g.first);
      (void)second_.set_gains(g.second);
    }
    return status;
  }
  /// A snapshot of both stages' states.
  [[nodiscard]] State state() const noexcept
    requires(Restorable<First> && Restorable<Second>)
  {
    return {first_.state(), second_.state()};
  }
  /// Puts a snapshot back: the run continues bit for bit as from where it was taken.
  void set_state(const State& s) noexcept
    requires(Restorable<First> && Restorable<Second>)
  {
    first_.set_state(s.first);
    second_.set_state(s.second);
  }

  /// Both stages' telemetry, and their convergence monitors in one (core/convergence.hpp):
  /// converged when each stage has; otherwise the telemetry of the first stage that has not.
  struct Telemetry {
    typename First::Telemetry first;    ///< the first stage's
    typename Second::Telemetry second;  ///< the second stage's
    /// worse_of(first.convergence, second.convergence).
    ConvergenceTelemetry<scalar_type> convergence;
  };
  /// The telemetry now (both stages must have one, with a convergence monitor).
  [[nodiscard]] Telemetry telemetry() const noexcept
    requires(requires(const First& a, const Second& b) {
      a.telemetry().convergence;
      b.telemetry().convergence;
    })
  {
    const auto a = first_.telemetry();
    const auto b = second_.telemetry();
    return Telemetry{a, b, worse_of(a.convergence, b.convergence)};
  }

 private:
  First first_;
  Second second_;
};

/// The cascade of eq. (16): a SuperTwistingFilter, then a NonlinearManifoldFilter. Its gains
/// come from design::filter, or the paper's from paper::paper_filter_cascade.
template <Signal V>
using PaperFilterCascade = FilterCascade<SuperTwistingFilter<V>, NonlinearManifoldFilter<V>>;

}  // namespace hosm
