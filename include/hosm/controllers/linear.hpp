#pragma once
/// @file
/// The linear term −k·σ of eqs. (14), (18), (19), "to compensate mostly for the initial
/// condition" (paper, Section VII).
/// Equations: docs/equations.md#linear-term.

#include "hosm/core/config_error.hpp"
#include "hosm/core/sample.hpp"
#include "hosm/core/signal.hpp"

#include <concepts>

namespace hosm {

/// u = −k·σ. Stateless. Precondition: k finite and > 0. Models ControlLaw.
template <Signal V>
class Linear {
 public:
  using signal_type = V;
  using scalar_type = scalar_of<V>;

  explicit Linear(scalar_type k) : k_(k) { enforce(check(k)); }
  [[nodiscard]] static ConfigStatus check(scalar_type k) noexcept {
    return config::positive("Linear", "k", k);
  }

  [[nodiscard]] V output(const Sample<V>& s) const noexcept {
    return output_by_channel(*this, s);
  }
  void advance(const Sample<V>&, const V&) noexcept {}

  /// Channels i… of `output` (ChannelwiseLaw; L a scalar channel or Lanes).
  template <ChannelValue L>
  [[nodiscard]] L output_channel(const Sample<L>& s, int) const noexcept {
    return L(-k_) * s.sigma;
  }
  template <ChannelValue L>
  void advance_channel(const Sample<L>&, L, int) noexcept {}
  void reset() noexcept {}

  [[nodiscard]] scalar_type gain() const noexcept { return k_; }

 private:
  scalar_type k_;
};

template <std::floating_point S>
Linear(S) -> Linear<S>;

}  // namespace hosm
