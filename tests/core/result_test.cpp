#include <gtest/gtest.h>

#include <stdexcept>

#include "core/result.h"

namespace penumbra {
namespace {

Result<int> parse_positive(int v) {
  if (v <= 0) return Error{"value " + std::to_string(v) + " is not positive"};
  return v;
}

TEST(Result, HoldsValueOrError) {
  auto good = parse_positive(3);
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(good.value(), 3);
  auto bad = parse_positive(-1);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "value -1 is not positive");
}

TEST(Result, ValueOnErrorAsserts) {
  auto previous = set_assert_handler([](const std::string& m) { throw std::runtime_error(m); });
  auto bad = parse_positive(0);
  EXPECT_THROW((void)bad.value(), std::runtime_error);
  set_assert_handler(previous);
}

}  // namespace
}  // namespace penumbra
