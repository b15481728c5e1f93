#include "core/log.h"

#include <atomic>
#include <cstdio>

namespace penumbra {
namespace {
std::atomic<LogLevel> g_level{LogLevel::Info};
const char* level_name(LogLevel level) {
  switch (level) {
    case LogLevel::Debug: return "debug";
    case LogLevel::Info: return "info";
    case LogLevel::Warn: return "warning";
    case LogLevel::Error: return "error";
  }
  return "?";
}
}  // namespace

void set_log_level(LogLevel level) { g_level = level; }

void log(LogLevel level, const char* format, ...) {
  if (level < g_level.load()) return;
  std::fprintf(stderr, "penumbra %s: ", level_name(level));
  va_list args;
  va_start(args, format);
  std::vfprintf(stderr, format, args);
  va_end(args);
  std::fputc('\n', stderr);
}

}  // namespace penumbra
