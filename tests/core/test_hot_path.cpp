// Tests of include/hosm/core/hot_path.hpp: HOSM_HOT_PATH and HOSM_OUT_OF_LINE expand to GCC/Clang
// inlining attributes exactly when the build optimizes (the aarch64 -O3 suite), and to nothing
// otherwise (the Debug suite), and functions carrying them compute what they compute without.
// What the attributes buy is measured, not tested (bench/README.md, "Inlining the hot path").

#include <hosm/core/hot_path.hpp>

#include <catch2/catch_test_macros.hpp>

#include <string_view>

#define HOSM_TEST_STRINGIFY2(...) #__VA_ARGS__
#define HOSM_TEST_STRINGIFY(...) HOSM_TEST_STRINGIFY2(__VA_ARGS__)

namespace {

HOSM_OUT_OF_LINE int out_of_line_twice(int x) { return 2 * x; }
HOSM_HOT_PATH inline int hot_sum(int a, int b) { return a + out_of_line_twice(b); }

}  // namespace

TEST_CASE("HOSM_HOT_PATH and HOSM_OUT_OF_LINE follow the build's optimization", "[core][hot_path]") {
  constexpr std::string_view hot = HOSM_TEST_STRINGIFY(HOSM_HOT_PATH);
  constexpr std::string_view out_of_line = HOSM_TEST_STRINGIFY(HOSM_OUT_OF_LINE);
#if defined(__GNUC__) && defined(__OPTIMIZE__)
  CHECK(hot.find("always_inline") != std::string_view::npos);
  CHECK(hot.find("flatten") != std::string_view::npos);
  CHECK(out_of_line.find("noinline") != std::string_view::npos);
#else
  CHECK(hot.empty());
  CHECK(out_of_line.empty());
#endif
}

TEST_CASE("functions with the attributes compute as without them",
          "[core][hot_path]") {
  for (int a = -3; a <= 3; ++a) {
    for (int b = -3; b <= 3; ++b) CHECK(hot_sum(a, b) == a + 2 * b);
  }
}
