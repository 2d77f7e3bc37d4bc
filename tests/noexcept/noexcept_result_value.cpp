// value() of an error Result, built without exceptions, is a checked failure: the program
// stops through HOSM_CONFIG_FAILURE_HANDLER and std::abort() instead of reading an empty
// optional. This program installs a SIGABRT handler that exits with status 0 only when the
// abort came from that path (the handler saw the expected status first); returning from
// value() is a failure (exit 1).
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace hosm {
struct ConfigStatus;
}
void record_failure(const hosm::ConfigStatus& status) noexcept;
#define HOSM_CONFIG_FAILURE_HANDLER(status) record_failure(status)

#include <hosm/controllers/smooth_pi.hpp>
#include <hosm/core/config_error.hpp>

#if HOSM_HAS_EXCEPTIONS
#error "tests/noexcept/noexcept_result_value.cpp must be compiled with exceptions disabled"
#endif

namespace {
volatile std::sig_atomic_t handler_saw_alpha1 = 0;

extern "C" void on_abort(int /*signal*/) {
  // Only async-signal-safe calls here.
  if (handler_saw_alpha1 != 0) {
    static const char ok[] = "noexcept_result_value: value() of an error Result aborted, as it must\n";
    std::fwrite(ok, 1, sizeof ok - 1, stdout);
    std::fflush(stdout);
    std::_Exit(0);
  }
  std::_Exit(2);
}
}  // namespace

void record_failure(const hosm::ConfigStatus& status) noexcept {
  handler_saw_alpha1 = (status.parameter != nullptr && std::strcmp(status.parameter, "alpha1") == 0) ? 1 : 0;
}

int main() {
  std::signal(SIGABRT, on_abort);
  auto made = hosm::try_make<hosm::SmoothPI<double>>(-1.0, 5.0);
  if (made.ok()) {
    std::puts("noexcept_result_value: FAILED, try_make accepted alpha1 = -1");
    return 1;
  }
  const double alpha1 = made.value().alpha1();  // must not return
  std::printf("noexcept_result_value: FAILED, value() of an error Result returned (alpha1 = %g)\n",
              alpha1);
  return 1;
}
