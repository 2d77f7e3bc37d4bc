#pragma once
/// @file
/// Lanes: W adjacent channels of a vector signal held in one SIMD register, so that a
/// channel kernel (`output_channel`, `advance_channel` of the laws, observers and filters)
/// steps W channels at once. Every operation is, lane by lane, the IEEE operation the scalar
/// kernel performs: add, subtract, multiply and square root are correctly rounded in both,
/// negation, |x| and copysign are sign-bit operations in both, and the cube roots are the
/// same `std::cbrt` calls, one per lane. A kernel run on Lanes therefore gives, bit for bit,
/// what the scalar kernel gives on each channel (tests/core/test_lanes.cpp checks every
/// operation, and the law tests check whole controllers).
///
/// Lanes exist where SSE2 does (every x86-64 compiler): 2 doubles or 4 floats. Elsewhere,
/// or with HOSM_NO_SIMD defined, `lane_width<S>` is 1 and the kernels run channel by channel
/// (with the same results). Define HOSM_NO_SIMD for every translation unit of a program or
/// for none: the two settings give different definitions of the same inline entities.
/// Equations: the sign and sig of `docs/equations.md#notation`, lane by lane.

#include "hosm/core/math.hpp"
#include "hosm/core/signal.hpp"

#include <array>
#include <cmath>
#include <concepts>
#include <limits>
#include <type_traits>

#if !defined(HOSM_NO_SIMD) && (defined(__SSE2__) || defined(_M_X64))
#include <emmintrin.h>
/// 1 when the SSE2 lanes are compiled in (SSE2 available, HOSM_NO_SIMD not defined), else 0.
#define HOSM_SSE2_LANES 1
#else
/// 1 when the SSE2 lanes are compiled in (SSE2 available, HOSM_NO_SIMD not defined), else 0.
#define HOSM_SSE2_LANES 0
#endif

namespace hosm {

namespace detail {
template <std::floating_point S>
struct lane_isa {
  static constexpr int width = 1;
};

#if HOSM_SSE2_LANES
template <>
struct lane_isa<double> {
  static constexpr int width = 2;
  using reg = __m128d;
  static reg set1(double s) noexcept { return _mm_set1_pd(s); }
  static reg zero() noexcept { return _mm_setzero_pd(); }
  static reg loadu(const double* p) noexcept { return _mm_loadu_pd(p); }
  static void storeu(double* p, reg x) noexcept { _mm_storeu_pd(p, x); }
  static reg add(reg a, reg b) noexcept { return _mm_add_pd(a, b); }
  static reg sub(reg a, reg b) noexcept { return _mm_sub_pd(a, b); }
  static reg mul(reg a, reg b) noexcept { return _mm_mul_pd(a, b); }
  static reg sqrt(reg a) noexcept { return _mm_sqrt_pd(a); }
  static reg bit_and(reg a, reg b) noexcept { return _mm_and_pd(a, b); }
  static reg bit_or(reg a, reg b) noexcept { return _mm_or_pd(a, b); }
  static reg bit_xor(reg a, reg b) noexcept { return _mm_xor_pd(a, b); }
  static reg and_not(reg a, reg b) noexcept { return _mm_andnot_pd(a, b); }  // ~a & b
  static reg less(reg a, reg b) noexcept { return _mm_cmplt_pd(a, b); }
  static reg less_equal(reg a, reg b) noexcept { return _mm_cmple_pd(a, b); }
  static reg greater(reg a, reg b) noexcept { return _mm_cmpgt_pd(a, b); }
};

template <>
struct lane_isa<float> {
  static constexpr int width = 4;
  using reg = __m128;
  static reg set1(float s) noexcept { return _mm_set1_ps(s); }
  static reg zero() noexcept { return _mm_setzero_ps(); }
  static reg loadu(const float* p) noexcept { return _mm_loadu_ps(p); }
  static void storeu(float* p, reg x) noexcept { _mm_storeu_ps(p, x); }
  static reg add(reg a, reg b) noexcept { return _mm_add_ps(a, b); }
  static reg sub(reg a, reg b) noexcept { return _mm_sub_ps(a, b); }
  static reg mul(reg a, reg b) noexcept { return _mm_mul_ps(a, b); }
  static reg sqrt(reg a) noexcept { return _mm_sqrt_ps(a); }
  static reg bit_and(reg a, reg b) noexcept { return _mm_and_ps(a, b); }
  static reg bit_or(reg a, reg b) noexcept { return _mm_or_ps(a, b); }
  static reg bit_xor(reg a, reg b) noexcept { return _mm_xor_ps(a, b); }
  static reg and_not(reg a, reg b) noexcept { return _mm_andnot_ps(a, b); }  // ~a & b
  static reg less(reg a, reg b) noexcept { return _mm_cmplt_ps(a, b); }
  static reg less_equal(reg a, reg b) noexcept { return _mm_cmple_ps(a, b); }
  static reg greater(reg a, reg b) noexcept { return _mm_cmpgt_ps(a, b); }
};
#endif
}  // namespace detail

/// How many channels of scalar S one `Lanes<S>` holds (1: no SIMD lanes for S here).
template <std::floating_point S>
inline constexpr int lane_width = detail::lane_isa<S>::width;

/// `lane_width<S>` adjacent channels of scalar type S, operated on together. Only defined
/// where `lane_width<S> > 1`. Arithmetic: +, −, ×, unary −, +=, and a scalar broadcast
/// `Lanes<S>(s)`; the signed powers and sign below; `load`/`store` from/to W consecutive
/// scalars.
template <std::floating_point S>
  requires(lane_width<S> > 1)
struct Lanes {
  /// The SIMD instruction set wrapper for S.
  using isa = detail::lane_isa<S>;
  /// The scalar type of one lane.
  using scalar_type = S;
  /// W, the number of lanes.
  static constexpr int width = lane_width<S>;

  /// The SIMD register holding the W lanes.
  typename isa::reg r;

  /// Every lane +0.
  Lanes() noexcept : r(isa::zero()) {}
  /// Wraps a register.
  explicit Lanes(typename isa::reg x) noexcept : r(x) {}
  /// Every lane equal to s.
  explicit Lanes(S s) noexcept : r(isa::set1(s)) {}

  /// Loads W consecutive scalars from p (unaligned).
  [[nodiscard]] static Lanes load(const S* p) noexcept { return Lanes(isa::loadu(p)); }
  /// Stores the W lanes to W consecutive scalars at p (unaligned).
  void store(S* p) const noexcept { isa::storeu(p, r); }

  friend Lanes operator+(Lanes a, Lanes b) noexcept { return Lanes(isa::add(a.r, b.r)); }
  friend Lanes operator-(Lanes a, Lanes b) noexcept { return Lanes(isa::sub(a.r, b.r)); }
  friend Lanes operator*(Lanes a, Lanes b) noexcept { return Lanes(isa::mul(a.r, b.r)); }
  /// −x flips the sign bit, as the scalar negation does.
  friend Lanes operator-(Lanes a) noexcept { return Lanes(isa::bit_xor(a.r, sign_bits())); }
  /// Lane-wise addition.
  Lanes& operator+=(Lanes b) noexcept {
    r = isa::add(r, b.r);
    return *this;
  }

  /// The mask with only the sign bit set in every lane.
  [[nodiscard]] static typename isa::reg sign_bits() noexcept { return isa::set1(S(-0.0)); }
};

namespace detail {
template <class T>
struct is_lanes : std::false_type {};
template <class S>
struct is_lanes<Lanes<S>> : std::true_type {};
}  // namespace detail

/// True for the Lanes types.
template <class T>
concept LaneType = detail::is_lanes<T>::value;

/// A lane value: a scalar channel or a Lanes of channels; what a channel kernel steps.
template <class T>
concept ChannelValue = std::floating_point<T> || LaneType<T>;

namespace detail {
template <class L>
struct lane_scalar_impl {
  using type = L;
};
template <class S>
struct lane_scalar_impl<Lanes<S>> {
  using type = S;
};
}  // namespace detail

/// The scalar type of a lane value (S for S and for `Lanes<S>`).
template <ChannelValue L>
using lane_scalar = typename detail::lane_scalar_impl<L>::type;

/// The lane value with every lane equal to s (s itself for a scalar).
template <ChannelValue L>
[[nodiscard]] inline L broadcast(lane_scalar<L> s) noexcept {
  return L(s);
}

namespace detail {
template <class S, bool = (lane_width<S> > 1)>
struct widest_lane {
  using type = S;
};
template <class S>
struct widest_lane<S, true> {
  using type = Lanes<S>;
};
}  // namespace detail

/// `Lanes<S>` where lanes exist for S, else S itself.
template <std::floating_point S>
using widest_lane = typename detail::widest_lane<S>::type;

/// |x| lane by lane.
template <class S>
[[nodiscard]] inline Lanes<S> abs(Lanes<S> x) noexcept {
  return Lanes<S>(Lanes<S>::isa::and_not(Lanes<S>::sign_bits(), x.r));
}

/// flush_subnormal lane by lane: a lane with |x| below the smallest normal keeps only its
/// sign bit (±0), as the scalar flush_subnormal.
template <class S>
[[nodiscard]] inline Lanes<S> flush_subnormal(Lanes<S> x) noexcept {
  using isa = typename Lanes<S>::isa;
  const auto tiny = isa::less(abs(x).r, isa::set1(std::numeric_limits<S>::min()));
  const auto sign_only = isa::bit_and(x.r, Lanes<S>::sign_bits());
  return Lanes<S>(isa::bit_or(isa::and_not(tiny, x.r), isa::bit_and(tiny, sign_only)));
}

/// |x|^½ · sign(x) lane by lane: the correctly rounded square root of |x| with x's sign
/// bit, after flush_subnormal, as the scalar sig_half.
template <class S>
[[nodiscard]] inline Lanes<S> sig_half(Lanes<S> x) noexcept {
  using isa = typename Lanes<S>::isa;
  x = flush_subnormal(x);
  const auto root = isa::sqrt(isa::and_not(Lanes<S>::sign_bits(), x.r));
  return Lanes<S>(isa::bit_or(root, isa::bit_and(Lanes<S>::sign_bits(), x.r)));
}

/// sign(x) lane by lane: ±1 from x's sign bit where |x| > 0, +0 for ±0 and NaN, as the
/// scalar sign.
template <class S>
[[nodiscard]] inline Lanes<S> sign(Lanes<S> x) noexcept {
  using isa = typename Lanes<S>::isa;
  const auto nonzero = isa::greater(isa::and_not(Lanes<S>::sign_bits(), x.r), isa::zero());
  const auto unit = isa::bit_or(isa::bit_and(Lanes<S>::sign_bits(), x.r), isa::set1(S(1)));
  return Lanes<S>(isa::bit_and(nonzero, unit));
}

/// Applies a scalar function to each lane (for the cube roots, which have no SIMD form
/// here: one `std::cbrt` call per lane, as the scalar kernel makes).
template <class S, class F>
[[nodiscard]] inline Lanes<S> map_lanes(Lanes<S> x, F&& f) noexcept(noexcept(f(S{}))) {
  std::array<S, Lanes<S>::width> v;
  x.store(v.data());
  for (S& e : v) e = f(e);
  return Lanes<S>::load(v.data());
}

/// |x|^⅓ · sign(x) lane by lane (std::cbrt per lane, as the scalar sig_third).
template <class S>
[[nodiscard]] inline Lanes<S> sig_third(Lanes<S> x) noexcept {
  return map_lanes(x, [](S e) noexcept { return sig_third(e); });
}

/// |x|^⅔ · sign(x) lane by lane (as the scalar sig_two_thirds).
template <class S>
[[nodiscard]] inline Lanes<S> sig_two_thirds(Lanes<S> x) noexcept {
  return map_lanes(x, [](S e) noexcept { return sig_two_thirds(e); });
}

/// Lane by lane `x < lo ? lo : (x > hi ? hi : x)`, as the scalar clamp (NaN stays NaN).
template <class S>
[[nodiscard]] inline Lanes<S> clamp_lanes(Lanes<S> x, S lo, S hi) noexcept {
  using isa = typename Lanes<S>::isa;
  const auto l = isa::set1(lo);
  const auto h = isa::set1(hi);
  const auto above = isa::greater(x.r, h);
  auto out = isa::bit_or(isa::bit_and(above, h), isa::and_not(above, x.r));
  const auto below = isa::less(x.r, l);
  out = isa::bit_or(isa::bit_and(below, l), isa::and_not(below, out));
  return Lanes<S>(out);
}

/// Lane by lane `|x| <= width ? +0 : x`, as the scalar deadband.
template <class S>
[[nodiscard]] inline Lanes<S> deadband_lanes(Lanes<S> x, S width) noexcept {
  using isa = typename Lanes<S>::isa;
  const auto inside = isa::less_equal(abs(x).r, isa::set1(width));
  return Lanes<S>(isa::and_not(inside, x.r));
}

/// The lane value L of channels i … i + W − 1 of v (channel i itself when L is the scalar).
template <ChannelValue L, Signal V>
[[nodiscard]] inline L load_channels(const V& v, int i) noexcept {
  if constexpr (std::floating_point<L>) {
    return channel(v, i);
  } else {
    return L::load(v.data() + i);
  }
}

/// Writes the lane value x into channels i … i + W − 1 of v.
template <ChannelValue L, Signal V>
inline void store_channels(V& v, int i, const L& x) noexcept {
  if constexpr (std::floating_point<L>) {
    channel(v, i) = x;
  } else {
    x.store(v.data() + i);
  }
}

/// Calls `f.template operator()<L>(i)` over the channels of V: with L = Lanes for whole
/// blocks of W channels when `use_lanes` (and lanes exist for V's scalar), then with L =
/// the scalar for the channels left over (all of them otherwise).
template <Signal V, bool use_lanes, class F>
inline void for_each_lane_block(F&& f) {
  using S = scalar_of<V>;
  int i = 0;
  if constexpr (use_lanes && lane_width<S> > 1 && !std::floating_point<V>) {
    constexpr int W = lane_width<S>;
    for (; i + W <= channels_of<V>; i += W) f.template operator()<Lanes<S>>(i);
  }
  for (; i < channels_of<V>; ++i) f.template operator()<S>(i);
}

}  // namespace hosm
