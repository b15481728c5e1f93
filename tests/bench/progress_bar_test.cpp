#include "bench/progress_bar.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "support/assert_capture.h"

namespace penumbra::bench {
namespace {

// Everything written to a temporary stream.
std::string contents_of(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string text;
  for (int c = std::fgetc(file); c != EOF; c = std::fgetc(file)) text += static_cast<char>(c);
  return text;
}

size_t count_of(const std::string& text, char c) { return static_cast<size_t>(std::count(text.begin(), text.end(), c)); }

TEST(ProgressBar, TerminalRedrawsOneLineInPlace) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  ProgressBar bar(40, "configs", file, true);
  for (int i = 0; i < 12; ++i) bar.tick("mvr V32");
  const std::string text = contents_of(file);
  EXPECT_EQ(count_of(text, '\r'), 12u);
  EXPECT_EQ(count_of(text, '\n'), 0u);
  EXPECT_NE(text.find("\r[#########.....................] 12/40 configs mvr V32"), std::string::npos);
  for (int i = 12; i < 40; ++i) bar.tick();
  EXPECT_EQ(contents_of(file).back(), '\n');  // the finished bar ends its line
  std::fclose(file);
}

TEST(ProgressBar, LogsOneLinePerTenPercent) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  ProgressBar bar(200, "frames", file, false);
  for (int i = 0; i < 200; ++i) bar.tick("x");
  const std::string text = contents_of(file);
  EXPECT_EQ(count_of(text, '\n'), 10u);
  EXPECT_EQ(count_of(text, '\r'), 0u);
  EXPECT_NE(text.find("] 200/200 frames x\n"), std::string::npos);
  EXPECT_EQ(bar.done(), 200u);
  std::fclose(file);
}

class ProgressBarMisuse : public test_support::AssertCaptureTest {};

TEST_F(ProgressBarMisuse, TickingPastTheTotal) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  ProgressBar bar(1, "x", file, false);
  bar.tick();
  EXPECT_NE(assert_message([&] { bar.tick(); }).find("past the total"), std::string::npos);
  std::fclose(file);
}

}  // namespace
}  // namespace penumbra::bench
