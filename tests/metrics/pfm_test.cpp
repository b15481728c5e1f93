// PFM files: bit-exact round trips, the spec's bottom-to-top row order and
// byte order, and rejection of bad files with the path in the message.
#include "metrics/pfm.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

namespace penumbra::metrics {
namespace {

class PfmTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("penumbra_pfm_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string path(const char* name) const { return (dir_ / name).string(); }

  static std::string read_bytes(const std::string& file_path) {
    std::ifstream file(file_path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  }
  static void write_bytes(const std::string& file_path, const std::string& bytes) {
    std::ofstream(file_path, std::ios::binary) << bytes;
  }

  std::filesystem::path dir_;
};

TEST_F(PfmTest, RoundTripIsBitExact) {
  const std::vector<float> values{0.0f, -0.0f, 1.0f / 3.0f, std::numeric_limits<float>::denorm_min(),
                                  std::numeric_limits<float>::infinity(), std::bit_cast<float>(0x7fc01234u)};
  ASSERT_TRUE(write_pfm(path("a.pfm"), 3, 2, values));
  const Result<FloatImage> read = read_pfm(path("a.pfm"));
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ(read.value().width, 3u);
  EXPECT_EQ(read.value().height, 2u);
  ASSERT_EQ(read.value().values.size(), values.size());
  EXPECT_EQ(std::memcmp(read.value().values.data(), values.data(), values.size() * sizeof(float)), 0);
}

TEST_F(PfmTest, HeaderIsLittleEndianAndBottomRowComesFirst) {
  const std::vector<float> values{1.0f, 2.0f};  // 1 wide, 2 high: top = 1, bottom = 2
  ASSERT_TRUE(write_pfm(path("b.pfm"), 1, 2, values));
  const std::string bytes = read_bytes(path("b.pfm"));
  const std::string header = "Pf\n1 2\n-1.0\n";
  ASSERT_EQ(bytes.size(), header.size() + 8);
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  float first = 0.0f;
  std::memcpy(&first, bytes.data() + header.size(), 4);
  EXPECT_EQ(first, 2.0f);
}

TEST_F(PfmTest, ReadsBigEndianFiles) {
  // 0.5f is 0x3f000000; big-endian bytes 3f 00 00 00, positive scale.
  write_bytes(path("be.pfm"), std::string("Pf\n1 1\n1.0\n") + std::string("\x3f\x00\x00\x00", 4));
  const Result<FloatImage> read = read_pfm(path("be.pfm"));
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ(read.value().values.at(0), 0.5f);
}

TEST_F(PfmTest, TruncatedFileIsRejectedNamingIt) {
  ASSERT_TRUE(write_pfm(path("t.pfm"), 2, 2, std::vector<float>(4, 0.25f)));
  const std::string bytes = read_bytes(path("t.pfm"));
  write_bytes(path("t.pfm"), bytes.substr(0, bytes.size() - 3));
  const Result<FloatImage> read = read_pfm(path("t.pfm"));
  ASSERT_FALSE(read);
  EXPECT_NE(read.error().message.find(path("t.pfm")), std::string::npos) << read.error().message;
  EXPECT_NE(read.error().message.find("truncated"), std::string::npos) << read.error().message;
}

TEST_F(PfmTest, MalformedHeadersAreRejectedNamingTheFile) {
  const std::pair<const char*, std::string> cases[] = {
      {"empty.pfm", ""},
      {"ppm.pfm", "P6\n1 1\n255\nabc"},
      {"colour.pfm", std::string("PF\n1 1\n-1.0\n") + std::string(12, '\0')},
      {"zero.pfm", "Pf\n0 1\n-1.0\n"},
      {"letters.pfm", "Pf\nw h\n-1.0\n"},
      {"scale.pfm", std::string("Pf\n1 1\nzero\n") + std::string(4, '\0')},
      {"long.pfm", std::string("Pf\n1 1\n-1.0\n") + std::string(8, '\0')},
  };
  for (const auto& [name, bytes] : cases) {
    write_bytes(path(name), bytes);
    const Result<FloatImage> read = read_pfm(path(name));
    EXPECT_FALSE(read) << name;
    EXPECT_NE(read.error().message.find(path(name)), std::string::npos) << read.error().message;
  }
  const Result<FloatImage> missing = read_pfm(path("missing.pfm"));
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("missing.pfm"), std::string::npos);
}

TEST_F(PfmTest, VisibilityMaskTravelsAsNan) {
  const VisibilityImage image{2, 2, {0.25f, 0.0f, 1.0f, 0.5f}, {1, 0, 1, 1}};
  ASSERT_TRUE(write_visibility_pfm(path("v.pfm"), image));
  const Result<FloatImage> raw = read_pfm(path("v.pfm"));
  ASSERT_TRUE(raw);
  EXPECT_TRUE(std::isnan(raw.value().values[1]));
  const Result<VisibilityImage> read = read_visibility_pfm(path("v.pfm"));
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ(read.value().receiver_mask, image.receiver_mask);
  EXPECT_EQ(read.value().visibility, image.visibility);
}

}  // namespace
}  // namespace penumbra::metrics
