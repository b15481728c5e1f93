#pragma once
// Shared by the frame-graph tests: a throwing assert handler (so misuse can be
// checked with its message), golden-file comparison, and the small
// first-frame-like graph the golden dumps are made of.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "core/assert.h"
#include "support/assert_capture.h"
#include "fg/frame_graph.h"

namespace penumbra::fg::testing {

using AssertFailure = ::penumbra::test_support::AssertionFailure;
// Installs a handler that throws AssertFailure for the lifetime of the test.
using FgTest = ::penumbra::test_support::AssertCaptureTest;

// Runs `body`, expecting an assertion whose message contains every one of `needles`.
template <class Body>
void expect_assert(Body&& body, std::initializer_list<std::string> needles) {
  try {
    body();
  } catch (const AssertFailure& failure) {
    const std::string message = failure.what();
    for (const std::string& needle : needles) {
      EXPECT_NE(message.find(needle), std::string::npos) << "'" << needle << "' missing from: " << message;
    }
    return;
  }
  ADD_FAILURE() << "expected an assertion";
}

// Compares `actual` with tests/fg/golden/<name> (support/golden.h:
// PENUMBRA_UPDATE_GOLDEN=1 rewrites the file and fails the test).
void expect_golden(const std::string& name, const std::string& actual);

// Pass that does nothing when executed.
inline constexpr auto kNoExecute = [](const auto&, PassContext&) {};

// depth prepass -> shadow map -> shading -> present, a constants upload
// every pass reads, and a debug view nothing reads. With shadows off the
// shading pass does not read the shadow map, so the shadow pass is culled.
void build_first_frame(FrameGraph& graph, bool shadows);

}  // namespace penumbra::fg::testing
