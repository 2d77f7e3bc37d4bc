#pragma once
// Shared pieces of the reliability tests (tests/reliability/test_*.cpp): a faulty sensor, a
// smooth bounded-derivative disturbance, the eq. 14 law with free gains, and a walk over
// every state of that law (to check finiteness and bit-identity).

#include <hosm/hosm.hpp>

#include <cmath>
#include <concepts>
#include <cstdint>
#include <cstring>
#include <vector>

namespace hosm::reliability {

/// A plant whose measured σ is replaced by `value` on the samples k ∈ [first, last)
/// (all channels, or only `only_channel` when it is ≥ 0). The dynamics are the wrapped
/// plant's: a sensor fault, not a plant fault. Models Plant.
template <Plant P>
struct FaultySensor {
  using scalar_type = typename P::scalar_type;
  using state_type = typename P::state_type;
  using input_type = typename P::input_type;
  using output_type = typename P::output_type;

  P plant;
  scalar_type sample_period;
  std::int64_t first;
  std::int64_t last;
  scalar_type value;
  int only_channel = -1;

  [[nodiscard]] state_type initial_state() const { return plant.initial_state(); }
  [[nodiscard]] state_type derivative(scalar_type t, const state_type& x,
                                      const input_type& u) const {
    return plant.derivative(t, x, u);
  }
  [[nodiscard]] output_type output(scalar_type t, const state_type& x) const {
    output_type y = plant.output(t, x);
    const auto k = static_cast<std::int64_t>(std::llround(t / sample_period));
    if (k >= first && k < last) {
      for (int i = 0; i < channels_of<output_type>; ++i)
        if (only_channel < 0 || only_channel == i) channel(y, i) = value;
    }
    return y;
  }
};

/// f(t) = bias + a1·sin(ω1·t + φ1) + a2·sin(ω2·t + φ2): smooth, |f| ≤ |bias| + a1 + a2,
/// |df/dt| ≤ a1·ω1 + a2·ω2 and |d²f/dt²| ≤ a1·ω1² + a2·ω2². Channel by channel, the same
/// signal on every channel.
template <std::floating_point S>
struct SmoothDisturbance {
  S bias{0};
  S a1{0}, w1{1}, p1{0};
  S a2{0}, w2{1}, p2{0};

  template <Signal V>
  [[nodiscard]] V operator()(const V&, scalar_of<V> t) const noexcept {
    using T = scalar_of<V>;
    const T f = T(bias) + T(a1) * std::sin(T(w1) * t + T(p1)) + T(a2) * std::sin(T(w2) * t + T(p2));
    return constant_signal<V>(f);
  }
  [[nodiscard]] S derivative_bound() const noexcept { return a1 * w1 + a2 * w2; }
  [[nodiscard]] S second_derivative_bound() const noexcept { return a1 * w1 * w1 + a2 * w2 * w2; }
};

/// Gains of the eq. 14 structure u = −k·σ − α1·sig(σ)^½ − α0·∫sig(σ)^⅓ − f̂_smooth, with the
/// observer of eq. 12 (ρ1, ρ0) and the paper's filter cascade (eq. 16).
template <std::floating_point S>
struct Eq14Gains {
  S k{10}, alpha1{0.05}, alpha0{5}, rho1{3}, rho0{4};
};

template <Signal V>
[[nodiscard]] auto eq14_law_with(const Eq14Gains<scalar_of<V>>& g) {
  return Linear<V>{g.k} + SmoothPI<V>{g.alpha1, g.alpha0} +
         DisturbanceCompensation{SuperTwistingObserver<V>{g.rho1, g.rho0},
                                 paper::paper_filter_cascade<V>()};
}

/// Calls `visit(name, value)` for every state of an eq. 14 law (paper::Eq14Law or
/// eq14_law_with): the PI integral, the observer's σ̂ and w, the filters' z3, w, z1, z2, q.
template <class Law, class Visit>
void for_each_eq14_state(const Law& law, Visit&& visit) {
  const auto& pi = law.template term<1>();
  const auto& comp = law.template term<2>();
  visit("pi.integral", pi.integral());
  visit("observer.sigma_hat", comp.observer().sigma_hat());
  visit("observer.w", comp.observer().integral());
  visit("filter1.z3", comp.filter().first().z3());
  visit("filter1.w", comp.filter().first().integral());
  visit("filter2.z1", comp.filter().second().z1());
  visit("filter2.z2", comp.filter().second().z2());
  visit("filter2.q", comp.filter().second().integral());
}

/// Every state of an eq. 14 law, in the order of for_each_eq14_state, as raw scalars.
template <class Law>
[[nodiscard]] auto eq14_states(const Law& law) {
  using V = typename Law::signal_type;
  std::vector<scalar_of<V>> out;
  for_each_eq14_state(law, [&out](const char*, const V& v) {
    for (int i = 0; i < channels_of<V>; ++i) out.push_back(channel(v, i));
  });
  return out;
}

/// True when every state of an eq. 14 law is finite.
template <class Law>
[[nodiscard]] bool eq14_states_finite(const Law& law) {
  bool finite = true;
  for_each_eq14_state(law, [&finite](const char*, const auto& v) { finite = finite && all_finite(v); });
  return finite;
}

/// Bitwise equality of two arrays of scalars (NaN-safe, −0 ≠ +0): "bit-identical".
template <std::floating_point S>
[[nodiscard]] bool bit_identical(const std::vector<S>& a, const std::vector<S>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(S)) == 0);
}

}  // namespace hosm::reliability
