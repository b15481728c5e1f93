#include <gtest/gtest.h>
#include <stb_image.h>

#include <cstdio>
#include <string>
#include <vector>

#include "gpu/barrier.h"
#include "gpu/commands.h"
#include "gpu/image.h"
#include "gpu/readback.h"
#include "gpu/testing/gpu_test_fixture.h"
#include "test_pipelines.h"

namespace penumbra {
namespace {

class ImageTest : public GpuTest {};

constexpr VkImageUsageFlags kTransfer = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

// Clears `layer` of `image` (in TRANSFER_DST, left in TRANSFER_DST) to `color`.
void clear_layer(VkCommandBuffer cmd, const Image& image, uint32_t layer, VkClearColorValue color) {
  const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, layer, 1};
  vkCmdClearColorImage(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &color, 1, &range);
}

const ImageState kAfterClear{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                             VK_ACCESS_2_TRANSFER_WRITE_BIT};

TEST_F(ImageTest, ClearReadBackAndPngRoundTrip) {
  ImageCreateInfo info;
  info.format = VK_FORMAT_R8G8B8A8_UNORM;
  info.extent = {32, 16};
  info.layers = 2;
  info.usage = kTransfer;
  Image image = create_image(device(), info);
  EXPECT_EQ(image.aspect, VK_IMAGE_ASPECT_COLOR_BIT);

  VkCommandBuffer cmd = begin_one_time_commands(device());
  VkImageMemoryBarrier2 to_clear =
      image_barrier(image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE,
                    VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  pipeline_barrier(cmd, {&to_clear, 1});
  VkClearColorValue red{};
  red.float32[0] = 1.0f;
  red.float32[3] = 1.0f;
  VkClearColorValue other{};
  other.float32[0] = 10.0f / 255.0f;
  other.float32[1] = 20.0f / 255.0f;
  other.float32[2] = 30.0f / 255.0f;
  other.float32[3] = 1.0f;
  clear_layer(cmd, image, 0, red);
  clear_layer(cmd, image, 1, other);
  submit_and_wait(device(), cmd);

  std::vector<uint8_t> layer0 = read_image_rgba8(device(), image, 0, kAfterClear);
  std::vector<uint8_t> layer1 = read_image_rgba8(device(), image, 1, kAfterClear);
  ASSERT_EQ(layer1.size(), 32u * 16u * 4u);
  EXPECT_EQ(layer0[0], 255);
  EXPECT_EQ(layer0[1], 0);
  for (size_t i = 0; i < layer1.size(); i += 4) {
    ASSERT_EQ(layer1[i + 0], 10) << "pixel " << i / 4;
    ASSERT_EQ(layer1[i + 1], 20);
    ASSERT_EQ(layer1[i + 2], 30);
    ASSERT_EQ(layer1[i + 3], 255);
  }

  const std::string path = ::testing::TempDir() + "penumbra_gpu_readback.png";
  ASSERT_TRUE(write_png(path, 32, 16, layer1).ok());
  int width = 0, height = 0, channels = 0;
  stbi_uc* loaded = stbi_load(path.c_str(), &width, &height, &channels, 4);
  ASSERT_NE(loaded, nullptr) << path;
  EXPECT_EQ(width, 32);
  EXPECT_EQ(height, 16);
  EXPECT_EQ(std::vector<uint8_t>(loaded, loaded + width * height * 4), layer1);
  stbi_image_free(loaded);
  std::remove(path.c_str());
  destroy_image(device(), image);
}

TEST_F(ImageTest, BgraIsSwizzledToRgba) {
  ImageCreateInfo info;
  info.format = VK_FORMAT_B8G8R8A8_UNORM;
  info.extent = {4, 4};
  info.usage = kTransfer;
  Image image = create_image(device(), info);
  VkCommandBuffer cmd = begin_one_time_commands(device());
  VkImageMemoryBarrier2 to_clear =
      image_barrier(image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE,
                    VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  pipeline_barrier(cmd, {&to_clear, 1});
  VkClearColorValue color{};
  color.float32[0] = 1.0f;  // red
  color.float32[3] = 1.0f;
  clear_layer(cmd, image, 0, color);
  submit_and_wait(device(), cmd);
  std::vector<uint8_t> rgba = read_image_rgba8(device(), image, 0, kAfterClear);
  EXPECT_EQ(rgba[0], 255);
  EXPECT_EQ(rgba[1], 0);
  EXPECT_EQ(rgba[2], 0);
  EXPECT_EQ(rgba[3], 255);
  destroy_image(device(), image);
}

TEST_F(ImageTest, WritePngReportsAnUnwritablePath) {
  std::vector<uint8_t> pixel{1, 2, 3, 4};
  Status written = write_png("/nonexistent-dir/x.png", 1, 1, pixel);
  ASSERT_FALSE(written.ok());
  EXPECT_NE(written.error().message.find("/nonexistent-dir/x.png"), std::string::npos);
}

// A triangle through create_graphics_pipeline with dynamic rendering, depth
// test and dynamic depth bias: colour in the middle, clear colour in the corner.
TEST_F(ImageTest, TriangleDrawsWithDynamicRendering) {
  const VkExtent2D extent{64, 64};
  ImageCreateInfo color_info;
  color_info.format = VK_FORMAT_R8G8B8A8_UNORM;
  color_info.extent = extent;
  color_info.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  Image color = create_image(device(), color_info);
  ImageCreateInfo depth_info = color_info;
  depth_info.format = VK_FORMAT_D32_SFLOAT;
  depth_info.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  Image depth = create_image(device(), depth_info);
  EXPECT_EQ(depth.aspect, VK_IMAGE_ASPECT_DEPTH_BIT);
  test::TrianglePipeline triangle = test::create_triangle_pipeline(device(), color.format, depth.format);
  ASSERT_NE(triangle.pipeline, VK_NULL_HANDLE);

  VkCommandBuffer cmd = begin_one_time_commands(device());
  test::record_triangle(cmd, triangle, color, depth);
  submit_and_wait(device(), cmd);

  const ImageState after_render{VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
  std::vector<uint8_t> rgba = read_image_rgba8(device(), color, 0, after_render);
  auto pixel = [&](uint32_t x, uint32_t y) { return &rgba[(y * extent.width + x) * 4]; };
  EXPECT_EQ(pixel(32, 32)[1], 255) << "centre should be the triangle's green";
  EXPECT_EQ(pixel(32, 32)[2], 0);
  EXPECT_EQ(pixel(1, 1)[2], 255) << "corner should be the clear blue";
  EXPECT_EQ(pixel(1, 1)[1], 0);

  test::destroy_triangle_pipeline(device(), triangle);
  destroy_image(device(), depth);
  destroy_image(device(), color);
}

}  // namespace
}  // namespace penumbra
