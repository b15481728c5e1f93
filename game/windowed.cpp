#include <GLFW/glfw3.h>

#include <chrono>
#include <vector>

#include "core/log.h"
#include "game/demo.h"
#include "game/demo_common.h"
#include "game/resident_memory.h"
#include "game/session.h"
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

// GLFW's key codes for the demo's keys (controls.h).
constexpr int kGlfwKeys[] = {
    GLFW_KEY_W,         GLFW_KEY_A,          GLFW_KEY_S,      GLFW_KEY_D,          GLFW_KEY_Q,
    GLFW_KEY_E,         GLFW_KEY_LEFT_SHIFT, GLFW_KEY_LEFT,   GLFW_KEY_RIGHT,      GLFW_KEY_UP,
    GLFW_KEY_DOWN,      GLFW_KEY_PAGE_UP,    GLFW_KEY_PAGE_DOWN, GLFW_KEY_COMMA,   GLFW_KEY_PERIOD,
    GLFW_KEY_SEMICOLON, GLFW_KEY_APOSTROPHE, GLFW_KEY_LEFT_BRACKET, GLFW_KEY_RIGHT_BRACKET, GLFW_KEY_1,
    GLFW_KEY_2,         GLFW_KEY_3,          GLFW_KEY_4,      GLFW_KEY_V,          GLFW_KEY_R,
    GLFW_KEY_L,         GLFW_KEY_P,          GLFW_KEY_MINUS,  GLFW_KEY_EQUAL,      GLFW_KEY_F1,
    GLFW_KEY_F2,        GLFW_KEY_F3,         GLFW_KEY_F4,     GLFW_KEY_F5,         GLFW_KEY_N,
    GLFW_KEY_F12,       GLFW_KEY_T,          GLFW_KEY_H,      GLFW_KEY_ESCAPE};
static_assert(std::size(kGlfwKeys) == static_cast<size_t>(Key::Count), "one GLFW key per demo key");

// Key presses arrive by callback (a press shorter than a frame still counts);
// held keys and the mouse are polled once per frame.
struct WindowInput {
  DemoSession* session = nullptr;
  glm::dvec2 last_cursor{0.0};
  bool cursor_known = false;
};

void on_key(GLFWwindow* window, int key, int, int action, int mods) {
  auto* input = static_cast<WindowInput*>(glfwGetWindowUserPointer(window));
  if (action != GLFW_PRESS || !input || !input->session) return;
  if (input->session->overlay() && input->session->overlay()->wants_keyboard()) return;  // typing into a widget
  for (size_t i = 0; i < std::size(kGlfwKeys); ++i) {
    if (kGlfwKeys[i] == key) press_key(input->session->controls(), static_cast<Key>(i), (mods & GLFW_MOD_SHIFT) != 0);
  }
}

InputState poll_input(GLFWwindow* window, WindowInput& state) {
  InputState input;
  for (size_t i = 0; i < std::size(kGlfwKeys); ++i) input.held[i] = glfwGetKey(window, kGlfwKeys[i]) == GLFW_PRESS;
  input.held[static_cast<size_t>(Key::Shift)] = input.held[static_cast<size_t>(Key::Shift)] ||
                                               glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  glm::dvec2 cursor;
  glfwGetCursorPos(window, &cursor.x, &cursor.y);
  input.look = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  if (state.cursor_known) input.mouse_delta = glm::vec2(cursor - state.last_cursor);
  state.last_cursor = cursor;
  state.cursor_known = true;
  return input;
}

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
  WindowInput window_input;
  glfwSetWindowUserPointer(window, &window_input);
  glfwSetKeyCallback(window, on_key);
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

    auto session_result = DemoSession::create(dev, options, kFramesInFlight, /*offscreen=*/false);
    if (!session_result) status = session_result.error();
    if (status && options.overlay) {
      status = session_result.value()->attach_overlay(window, swapchain.surface_format.format);
    }
    auto last = std::chrono::steady_clock::now();
    uint64_t frames = 0;
    // Growth over the second half of a run of known length, as headless (soak runs).
    MemoryWatch memory(options.frames ? *options.frames / 2 : 200);
    while (status && !glfwWindowShouldClose(window)) {
      DemoSession& session = *session_result.value();
      window_input.session = &session;
      if ((options.frames && frames >= *options.frames) || session.quit_requested()) break;
      glfwPollEvents();
      const auto now = std::chrono::steady_clock::now();
      const float dt = std::chrono::duration<float>(now - last).count();
      last = now;
      const InputState input = poll_input(window, window_input);
      recorder.frame_started();
      render::FrameLoop& loop = session.loop();
      // The slot's previous frame must be done before its semaphore is reused.
      const uint32_t slot = loop.backend().acquire_frame_slot(loop.frames_rendered());
      auto acquired = acquire_swapchain_image(dev, swapchain, image_available[slot]);
      if (!acquired) {
        status = acquired.error();
        break;
      }
      if (acquired.value().skip_frame) {  // minimized: nothing to draw into
        glfwWaitEventsTimeout(0.05);
        continue;
      }
      if (swapchain.generation != generation) {  // resized
        PENUMBRA_INFO("swapchain resized to %ux%u", swapchain.extent.width, swapchain.extent.height);
        targets = wrap_swapchain_images(swapchain);
        generation = swapchain.generation;
        if (session.overlay()) session.overlay()->forget_targets();
      }
      session.begin_frame(&input, dt);
      // A script's resize: the swapchain follows on a later frame, as for a user's.
      if (const auto size = session.take_resize_request()) glfwSetWindowSize(window, int(size->x), int(size->y));
      loop.set_size(swapchain.extent.width, swapchain.extent.height);
      const uint32_t index = acquired.value().index;
      status = loop.render_to(targets[index], {{image_available[slot], 0, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT}},
                              {{swapchain.render_finished[index], 0, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT}});
      if (status) status = present_swapchain_image(dev, swapchain, index);
      recorder.frame_finished(loop.graph(), loop.schedule());
      if (status) status = session.end_frame(loop.graph().last_timings());
      memory.frame_finished(++frames, device_local_heap_report(dev).used);
    }
    vkDeviceWaitIdle(dev.device);
    // --capture: the last frame's state, as the headless run writes it.
    if (status && session_result && !options.capture_path.empty())
      status = session_result.value()->capture(options.capture_path);
    if (status && session_result) status = recorder.finish(session_result.value()->loop());
    std::printf("%s\n", memory.line().c_str());
    window_input.session = nullptr;
    session_result = Error{"shut down"};  // the session's loop goes before the swapchain and device
    for (VkSemaphore s : image_available) vkDestroySemaphore(dev.device, s, nullptr);
    destroy_swapchain(dev, swapchain);
  }
  const int code = finish_run(recorder.stats(), dev, status);
  glfwDestroyWindow(window);
  return code;
}

}  // namespace penumbra::game
