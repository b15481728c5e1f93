#pragma once
// Shared by the ECS tests: small components, and a fixture that turns
// PENUMBRA_ASSERT into an exception so a test can check that a misuse is
// caught and what the message says.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "core/assert.h"
#include "support/assert_capture.h"

namespace penumbra::ecs::test_support {

struct Position {
  float x = 0, y = 0, z = 0;
};
struct Velocity {
  float x = 0, y = 0, z = 0;
};
struct Health {
  int value = 0;
};
struct Tag {};

using ::penumbra::test_support::AssertionFailure;
using EcsTest = ::penumbra::test_support::AssertCaptureTest;

inline std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += line + "\n";
  return out;
}

}  // namespace penumbra::ecs::test_support

// The message must mention `needle`; prints the whole message when it does not.
#define EXPECT_MESSAGE_HAS(message, needle) \
  EXPECT_NE((message).find(needle), std::string::npos) << "message: " << (message) << "\nmissing: " << (needle)
