#include "core/assert.h"

#include <atomic>

namespace penumbra {
namespace {
std::atomic<AssertHandler> g_handler{nullptr};
}

AssertHandler set_assert_handler(AssertHandler handler) { return g_handler.exchange(handler); }

void assert_failed(const char* expr, const std::string& message, const char* file, int line) {
  std::string full = std::string(file) + ":" + std::to_string(line) + ": assertion '" + expr + "' failed: " + message;
  if (AssertHandler handler = g_handler.load()) {
    handler(full);  // may throw; if it returns, abort below
  }
  std::fprintf(stderr, "%s\n", full.c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace penumbra
