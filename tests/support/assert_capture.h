#pragma once
// For tests of misuse: a fixture that turns PENUMBRA_ASSERT into an exception
// for the lifetime of the test, so a test can check that a misuse is caught and
// what the message says. Shared by every test folder (target penumbra_test_support).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "core/assert.h"

namespace penumbra::test_support {

struct AssertionFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class AssertCaptureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    previous_ = set_assert_handler([](const std::string& message) { throw AssertionFailure(message); });
  }
  void TearDown() override { set_assert_handler(previous_); }

  // The assertion message `f` raised, or "" if it raised none.
  template <class F>
  static std::string assert_message(F&& f) {
    try {
      f();
    } catch (const AssertionFailure& failure) {
      return failure.what();
    }
    return {};
  }

 private:
  AssertHandler previous_ = nullptr;
};

}  // namespace penumbra::test_support
