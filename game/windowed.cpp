#include <GLFW/glfw3.h>

#include <vector>

#include "core/log.h"
#include "game/demo.h"
#include "game/demo_common.h"
#include "gpu/swapchain.h"

namespace penumbra::game {
namespace {

// The swapchain's images as gpu Images, so the frame graph can import them.
std::vector<Image> wrap_swapchain_images(const Swapchain& swapchain) {
  std::vector<Image> images;
  for (size_t i = 0; i < swapchain.images.size(); ++i) {
    Image image;
    image.image = swapchain.images[i];
    image.view = swapchain.views[i];
    image.format = swapchain.surface_format.format;
    image.extent = swapchain.extent;
    image.aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    images.push_back(image);
  }
  return images;
}

struct GlfwSession {
  bool ok = glfwInit() == GLFW_TRUE;
  ~GlfwSession() {
    if (ok) glfwTerminate();
  }
};

}  // namespace

int run_windowed(const DemoOptions& options) {
  GlfwSession glfw;
  if (!glfw.ok || !glfwVulkanSupported()) return -1;
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  GLFWwindow* window = glfwCreateWindow(static_cast<int>(options.width), static_cast<int>(options.height),
                                        "Penumbra", nullptr, nullptr);
  if (!window) return -1;

  DeviceOptions device_opts = device_options(options);
  device_opts.headless = false;
  device_opts.window = window;
  auto device = create_device(device_opts);
  if (!device) {
    PENUMBRA_ERROR("%s", device.error().message.c_str());
    glfwDestroyWindow(window);
    return 1;
  }
  Device& dev = *device.value();
  RunRecorder recorder(options);
  Status status = Ok{};
  {
    constexpr uint32_t kFramesInFlight = 2;
    auto swapchain_result = create_swapchain(dev, options.vsync, /*srgb=*/false);
    if (!swapchain_result) return finish_run(recorder.stats(), dev, swapchain_result.error());
    Swapchain swapchain = std::move(swapchain_result).value();
    std::vector<Image> targets = wrap_swapchain_images(swapchain);
    PENUMBRA_INFO("windowed swapchain %ux%u, %zu images, %s", swapchain.extent.width, swapchain.extent.height,
                  targets.size(), options.vsync ? "vsync" : "no vsync");
    uint32_t generation = swapchain.generation;
    std::vector<VkSemaphore> image_available;
    for (uint32_t i = 0; i < kFramesInFlight; ++i) image_available.push_back(create_binary_semaphore(dev));

    auto loop_result = render::FrameLoop::create(dev, loop_options(options, kFramesInFlight));
    if (!loop_result) status = loop_result.error();
    while (status && !glfwWindowShouldClose(window)) {
      render::FrameLoop& loop = *loop_result.value();
      if (options.frames && loop.frames_rendered() >= *options.frames) break;
      glfwPollEvents();
      recorder.frame_started();
      // The slot's previous frame must be done before its semaphore is reused.
      const uint32_t slot = loop.backend().acquire_frame_slot(loop.frames_rendered());
      auto acquired = acquire_swapchain_image(dev, swapchain, image_available[slot]);
      if (!acquired) {
        status = acquired.error();
        break;
      }
      if (acquired.value().skip_frame) {  // minimized
        glfwWaitEventsTimeout(0.05);
        continue;
      }
      if (swapchain.generation != generation) {  // resized
        targets = wrap_swapchain_images(swapchain);
        generation = swapchain.generation;
      }
      loop.set_size(swapchain.extent.width, swapchain.extent.height);
      const uint32_t index = acquired.value().index;
      status = loop.render_to(targets[index], {{image_available[slot], 0, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT}},
                              {{swapchain.render_finished[index], 0, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT}});
      if (status) status = present_swapchain_image(dev, swapchain, index);
      recorder.frame_finished(loop.graph());
    }
    vkDeviceWaitIdle(dev.device);
    if (status && loop_result) status = recorder.finish(*loop_result.value());
    loop_result = Error{"shut down"};  // the loop goes before the swapchain and device
    for (VkSemaphore s : image_available) vkDestroySemaphore(dev.device, s, nullptr);
    destroy_swapchain(dev, swapchain);
  }
  const int code = finish_run(recorder.stats(), dev, status);
  glfwDestroyWindow(window);
  return code;
}

}  // namespace penumbra::game
