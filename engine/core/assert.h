#pragma once
// Programmer mistakes (the first of the three error tiers in DESIGN.md): a
// failed PENUMBRA_ASSERT prints what was misused and aborts, in every build
// type, because a silently wrong frame is worse than a crash in a renderer.
#include <cstdio>
#include <cstdlib>
#include <string>

namespace penumbra {

[[noreturn]] void assert_failed(const char* expr, const std::string& message, const char* file, int line);

// Tests replace the abort with a throw so they can check that a misuse is
// caught and what the message says. Returns the previous handler.
using AssertHandler = void (*)(const std::string& full_message);
AssertHandler set_assert_handler(AssertHandler handler);

}  // namespace penumbra

#define PENUMBRA_ASSERT(expr, message)                                          \
  do {                                                                          \
    if (!(expr)) ::penumbra::assert_failed(#expr, (message), __FILE__, __LINE__); \
  } while (false)
