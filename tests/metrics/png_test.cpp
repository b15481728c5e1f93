// False-colour error maps and visibility PNGs: colours at the ends and the
// middle of the scale, background pixels, and files that really are PNGs.
#include "metrics/png.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace penumbra::metrics {
namespace {

TEST(ErrorColour, BlueWhiteRedAcrossTheScale) {
  EXPECT_EQ(error_colour(-0.5f, 0.5f), (Rgb8{0, 0, 255}));  // over-shadowing at -max
  EXPECT_EQ(error_colour(0.0f, 0.5f), (Rgb8{255, 255, 255}));
  EXPECT_EQ(error_colour(0.5f, 0.5f), (Rgb8{255, 0, 0}));  // light leak at +max
  // Halfway: 255 * 0.5 = 127.5 rounds to 128.
  EXPECT_EQ(error_colour(0.25f, 0.5f), (Rgb8{255, 128, 128}));
  EXPECT_EQ(error_colour(-0.25f, 0.5f), (Rgb8{128, 128, 255}));
}

TEST(ErrorColour, SaturatesBeyondTheMagnitude) {
  EXPECT_EQ(error_colour(3.0f, 0.5f), (Rgb8{255, 0, 0}));
  EXPECT_EQ(error_colour(-3.0f, 0.5f), (Rgb8{0, 0, 255}));
}

TEST(ErrorMap, ReceiversColouredBackgroundGray) {
  const VisibilityImage reference{3, 1, {0.5f, 0.5f, 0.0f}, {1, 1, 0}};
  const VisibilityImage test{3, 1, {1.0f, 0.0f, 1.0f}, {1, 1, 1}};
  const std::vector<uint8_t> rgb = error_map_rgb(test, reference, 0.5f);
  const std::vector<uint8_t> expected{255, 0, 0, 0, 0, 255, kErrorMapBackground[0], kErrorMapBackground[1],
                                      kErrorMapBackground[2]};
  EXPECT_EQ(rgb, expected);
}

TEST(VisibilityMap, GrayLevelsAndBackground) {
  const VisibilityImage image{3, 1, {0.0f, 1.0f, 0.5f}, {1, 1, 0}};
  const std::vector<uint8_t> expected{0, 0, 0, 255, 255, 255, kVisibilityBackground[0], kVisibilityBackground[1],
                                      kVisibilityBackground[2]};
  EXPECT_EQ(visibility_rgb(image), expected);
}

TEST(WritePng, WritesPngFilesAndNamesUnwritablePaths) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("penumbra_png_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const VisibilityImage image{2, 2, {0.0f, 0.25f, 0.75f, 1.0f}, {1, 1, 1, 0}};
  const std::string path = (dir / "vis.png").string();
  ASSERT_TRUE(write_visibility_png(path, image));
  ASSERT_TRUE(write_error_map_png((dir / "err.png").string(), image, image, 0.1f));
  std::ifstream file(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::filesystem::remove_all(dir);

  const Status failed = write_visibility_png("/nonexistent_dir_penumbra/vis.png", image);
  ASSERT_FALSE(failed);
  EXPECT_NE(failed.error().message.find("/nonexistent_dir_penumbra/vis.png"), std::string::npos);
}

}  // namespace
}  // namespace penumbra::metrics
