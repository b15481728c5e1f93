// Needs an X display: run under xvfb-run (skips without DISPLAY).
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "gpu/barrier.h"
#include "gpu/commands.h"
#include "gpu/device.h"
#include "gpu/swapchain.h"
#include "gpu/testing/gpu_test_fixture.h"
#include "gpu/vk_check.h"

namespace penumbra {
namespace {

// Acquires, clears the image to `shade` grey and presents it; one frame in flight.
void clear_and_present(Device& device, Swapchain& swapchain, VkSemaphore image_available, VkFence fence, float shade) {
  auto acquired = acquire_swapchain_image(device, swapchain, image_available);
  ASSERT_TRUE(acquired.ok()) << acquired.error().message;
  ASSERT_FALSE(acquired.value().skip_frame);
  const uint32_t index = acquired.value().index;
  const VkImage image = swapchain.images[index];

  VkCommandBuffer cmd = begin_one_time_commands(device);
  VkImageMemoryBarrier2 to_clear =
      image_barrier(image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                    VK_ACCESS_2_TRANSFER_WRITE_BIT);
  pipeline_barrier(cmd, {&to_clear, 1});
  const VkClearColorValue color{{shade, shade, shade, 1.0f}};
  const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdClearColorImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &color, 1, &range);
  VkImageMemoryBarrier2 to_present =
      image_barrier(image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE);
  pipeline_barrier(cmd, {&to_present, 1});
  VK_CHECK(vkEndCommandBuffer(cmd));

  // The clear waits for the acquire; the barrier above chains off the same stage.
  const SemaphoreSubmit wait{image_available, 0, VK_PIPELINE_STAGE_2_CLEAR_BIT};
  const SemaphoreSubmit signal{swapchain.render_finished[index], 0, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT};
  submit(device, cmd, {&wait, 1}, {&signal, 1}, fence);
  ASSERT_TRUE(present_swapchain_image(device, swapchain, index).ok());
  VK_CHECK(vkWaitForFences(device.device, 1, &fence, VK_TRUE, UINT64_MAX));
  VK_CHECK(vkResetFences(device.device, 1, &fence));
  free_command_buffer(device, cmd);
}

// X11 applies a resize asynchronously; poll until GLFW sees it.
bool wait_for_framebuffer(GLFWwindow* window, int width, int height) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (std::chrono::steady_clock::now() < deadline) {
    glfwPollEvents();
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    if (w == width && h == height) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

TEST(WindowSwapchain, PresentResizeAndRecreate) {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) GTEST_SKIP() << "no X display; run under xvfb-run";
  ASSERT_TRUE(glfwInit()) << "glfwInit failed with DISPLAY=" << display;
  ASSERT_TRUE(glfwVulkanSupported());
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  GLFWwindow* window = glfwCreateWindow(320, 240, "penumbra gpu_tests", nullptr, nullptr);
  ASSERT_NE(window, nullptr);

  DeviceOptions options;
  options.validate = true;
  options.sync_validation = sync_validation_requested();
  options.headless = false;
  options.window = window;
  auto created = create_device(options);
  ASSERT_TRUE(created.ok()) << created.error().message;
  Device& device = *created.value();
  EXPECT_TRUE(device.extensions.swapchain);

  auto made = create_swapchain(device, /*vsync=*/true);
  ASSERT_TRUE(made.ok()) << made.error().message;
  Swapchain swapchain = std::move(made).value();
  EXPECT_EQ(swapchain.present_mode, VK_PRESENT_MODE_FIFO_KHR);
  EXPECT_EQ(swapchain.extent.width, 320u);
  EXPECT_EQ(swapchain.extent.height, 240u);
  EXPECT_FALSE(swapchain.views.empty());

  VkSemaphore image_available = create_binary_semaphore(device);
  VkFence fence = create_fence(device);
  for (int frame = 0; frame < 3; ++frame) clear_and_present(device, swapchain, image_available, fence, 0.2f);

  glfwSetWindowSize(window, 400, 300);
  ASSERT_TRUE(wait_for_framebuffer(window, 400, 300));
  const uint32_t generation = swapchain.generation;
  for (int frame = 0; frame < 3; ++frame) clear_and_present(device, swapchain, image_available, fence, 0.6f);
  EXPECT_GT(swapchain.generation, generation) << "the resize should have recreated the swapchain";
  EXPECT_EQ(swapchain.extent.width, 400u);
  EXPECT_EQ(swapchain.extent.height, 300u);

  // An explicit recreate (what VK_ERROR_OUT_OF_DATE_KHR triggers) keeps working.
  ASSERT_TRUE(recreate_swapchain(device, swapchain).ok());
  clear_and_present(device, swapchain, image_available, fence, 1.0f);

  vkDestroyFence(device.device, fence, nullptr);
  vkDestroySemaphore(device.device, image_available, nullptr);
  destroy_swapchain(device, swapchain);
  destroy_device(device);
  EXPECT_EQ(device.validation_error_count(), 0u);
  glfwDestroyWindow(window);
  glfwTerminate();
}

}  // namespace
}  // namespace penumbra
