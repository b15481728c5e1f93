#pragma once
// Minimal levelled logging to stderr. printf-style so call sites stay short.
#include <cstdarg>

namespace penumbra {

enum class LogLevel { Debug, Info, Warn, Error };

void set_log_level(LogLevel level);
void log(LogLevel level, const char* format, ...) __attribute__((format(printf, 2, 3)));

}  // namespace penumbra

#define PENUMBRA_INFO(...) ::penumbra::log(::penumbra::LogLevel::Info, __VA_ARGS__)
#define PENUMBRA_WARN(...) ::penumbra::log(::penumbra::LogLevel::Warn, __VA_ARGS__)
#define PENUMBRA_ERROR(...) ::penumbra::log(::penumbra::LogLevel::Error, __VA_ARGS__)
#define PENUMBRA_DEBUG(...) ::penumbra::log(::penumbra::LogLevel::Debug, __VA_ARGS__)
