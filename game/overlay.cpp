// The overlay's lifetime and its Vulkan side: the ImGui context and backends,
// the descriptor pool the Vulkan backend takes its font set from, the render
// pass, and the framebuffers of the images it draws into.
#include "game/overlay.h"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <algorithm>

#include "gpu/commands.h"
#include "gpu/debug_label.h"
#include "gpu/vk_check.h"
#include "game/overlay_windows.h"

namespace penumbra::game {
namespace {

// A target not drawn into for this many frames has probably gone (the frame
// graph drops an idle transient after a few frames); its framebuffer goes.
constexpr uint64_t kMaxIdleRecords = 64;

// The Vulkan backend reports every call's result here, VK_SUCCESS included.
void check_backend_result(VkResult result) {
  if (result != VK_SUCCESS) vk_check_failed("a Dear ImGui Vulkan backend call", result, __FILE__, __LINE__);
}

bool same_extent(VkExtent2D a, VkExtent2D b) { return a.width == b.width && a.height == b.height; }

}  // namespace

Overlay::Overlay(Device& device, const OverlayOptions& options) : device_(device), options_(options) {}

Result<std::unique_ptr<Overlay>> Overlay::create(Device& device, const OverlayOptions& options) {
  PENUMBRA_ASSERT(options.frames_in_flight >= 1, "Overlay: frames_in_flight must be at least 1");
  VkFormatProperties properties{};
  vkGetPhysicalDeviceFormatProperties(device.physical_device, options.color_format, &properties);
  if (!(properties.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT))
    return Error{"overlay: the device cannot blend into colour attachments of VkFormat " +
                 std::to_string(static_cast<int>(options.color_format))};
  std::unique_ptr<Overlay> overlay(new Overlay(device, options));
  if (Status made = overlay->create_render_pass(); !made) return made.error();
  if (Status started = overlay->start_imgui(); !started) return started.error();
  overlay->upload_fonts();
  return overlay;
}

Status Overlay::create_render_pass() {
  VkAttachmentDescription color{};
  color.format = options_.color_format;
  color.samples = VK_SAMPLE_COUNT_1_BIT;
  color.loadOp = options_.debug_clear_target ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  // The frame graph hands the image over in this layout and expects it back in it.
  color.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  const VkAttachmentReference reference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &reference;
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = 1;
  info.pAttachments = &color;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  VK_CHECK_RESULT(vkCreateRenderPass(device_.device, &info, nullptr, &render_pass_));
  set_object_name(device_, VK_OBJECT_TYPE_RENDER_PASS, reinterpret_cast<uint64_t>(render_pass_), "overlay");

  // One combined image sampler: the font atlas, the backend's only descriptor.
  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
  VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool.maxSets = 1;
  pool.poolSizeCount = 1;
  pool.pPoolSizes = &size;
  VK_CHECK_RESULT(vkCreateDescriptorPool(device_.device, &pool, nullptr, &descriptor_pool_));
  return Ok{};
}

Status Overlay::start_imgui() {
  IMGUI_CHECKVERSION();
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the working directory; the layout is the code's
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  if (options_.window) {
    // Installs GLFW callbacks that chain to those set before (set the game's first).
    if (!ImGui_ImplGlfw_InitForVulkan(options_.window, true)) return Error{"overlay: ImGui's GLFW backend did not start"};
    glfw_backend_ = true;
  }
  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = device_.instance;
  info.PhysicalDevice = device_.physical_device;
  info.Device = device_.device;
  info.QueueFamily = device_.queue_family;
  info.Queue = device_.queue;
  info.DescriptorPool = descriptor_pool_;
  // The backend rewrites one of ImageCount vertex buffers per frame; one more
  // than the frames in flight keeps it off every buffer the GPU may still read.
  info.MinImageCount = info.ImageCount = std::max(2u, options_.frames_in_flight + 1);
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = check_backend_result;
  if (!ImGui_ImplVulkan_Init(&info, render_pass_)) return Error{"overlay: ImGui's Vulkan backend did not start"};
  vulkan_backend_ = true;
  return Ok{};
}

void Overlay::upload_fonts() {
  VkCommandBuffer cmd = begin_one_time_commands(device_);
  ImGui_ImplVulkan_CreateFontsTexture(cmd);
  submit_and_wait(device_, cmd);
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Overlay::~Overlay() {
  PENUMBRA_ASSERT(device_.device != VK_NULL_HANDLE, "the Overlay must be destroyed before its device");
  VK_CHECK(vkDeviceWaitIdle(device_.device));  // frames in flight may still draw with its objects
  for (const CachedFramebuffer& cached : framebuffers_) vkDestroyFramebuffer(device_.device, cached.framebuffer, nullptr);
  if (context_) {
    ImGui::SetCurrentContext(context_);
    if (vulkan_backend_) ImGui_ImplVulkan_Shutdown();
    if (glfw_backend_) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(context_);
  }
  if (descriptor_pool_) vkDestroyDescriptorPool(device_.device, descriptor_pool_, nullptr);
  if (render_pass_) vkDestroyRenderPass(device_.device, render_pass_, nullptr);
}

void Overlay::build(const OverlayModel& model, DemoControls& controls) {
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  ImGui_ImplVulkan_NewFrame();
  if (glfw_backend_) {
    ImGui_ImplGlfw_NewFrame();  // display size, time step and input from the window
  } else {
    const auto now = std::chrono::steady_clock::now();
    const bool first = last_build_ == std::chrono::steady_clock::time_point{};
    const float seconds = first ? 0.0f : std::chrono::duration<float>(now - last_build_).count();
    io.DeltaTime = seconds > 0.0f ? seconds : 1.0f / 60.0f;  // ImGui asserts a positive step
    last_build_ = now;
    io.DisplaySize = ImVec2(static_cast<float>(options_.display_size.width),
                            static_cast<float>(options_.display_size.height));
  }
  ImGui::NewFrame();
  const WindowLayout layout{io.DisplaySize.x, io.DisplaySize.y,
                            io.DisplaySize.x != laid_out_width_ || io.DisplaySize.y != laid_out_height_};
  laid_out_width_ = io.DisplaySize.x;
  laid_out_height_ = io.DisplaySize.y;
  window_rects_.clear();
  if (controls.overlay_visible) {  // hidden: an empty frame, so record() draws nothing
    window_rects_.push_back(draw_stats_window(model, layout));
    window_rects_.push_back(draw_controls_window(controls, model.shadow_settings ? &*model.shadow_settings : nullptr, trace_frames_, layout));
  }
  ImGui::Render();
  wants_mouse_ = io.WantCaptureMouse;
  wants_keyboard_ = io.WantCaptureKeyboard;
}

void Overlay::record(VkCommandBuffer cmd, const Image& target) {
  PENUMBRA_ASSERT(target.format == options_.color_format,
                  "Overlay::record: the target's VkFormat " + std::to_string(static_cast<int>(target.format)) +
                      " is not the overlay's " + std::to_string(static_cast<int>(options_.color_format)) +
                      " (its render pass and pipeline are made for one format)");
  PENUMBRA_ASSERT(target.view != VK_NULL_HANDLE, "Overlay::record: the target has no image view");
  ImGui::SetCurrentContext(context_);
  // A new size means new images: the old ones' framebuffers must not be found again.
  if (!same_extent(target.extent, last_target_extent_)) forget_targets();
  last_target_extent_ = target.extent;
  if (!glfw_backend_) options_.display_size = target.extent;  // headless: the next build lays out for it
  ++records_;
  release_idle_framebuffers();

  VkClearValue clear{};
  clear.color = {{0.0f, 0.0f, 0.0f, 1.0f}};  // debug_clear_target only; LOAD ignores it
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = render_pass_;
  begin.framebuffer = framebuffer_for(target);
  begin.renderArea = {{0, 0}, target.extent};
  begin.clearValueCount = 1;
  begin.pClearValues = &clear;
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  if (ImDrawData* draw = ImGui::GetDrawData()) ImGui_ImplVulkan_RenderDrawData(draw, cmd);  // null before a build
  vkCmdEndRenderPass(cmd);
}

render::OverlayRecorder Overlay::recorder() {
  return [this](VkCommandBuffer cmd, const Image& target) { record(cmd, target); };
}

void Overlay::forget_targets() {
  for (CachedFramebuffer& cached : framebuffers_) cached.forgotten = true;
}

VkFramebuffer Overlay::framebuffer_for(const Image& target) {
  for (CachedFramebuffer& cached : framebuffers_) {
    if (cached.forgotten || cached.view != target.view) continue;
    if (cached.image == target.image && same_extent(cached.extent, target.extent)) {
      cached.last_record = records_;
      return cached.framebuffer;
    }
    cached.forgotten = true;  // the view's handle names another image now
  }
  VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  info.renderPass = render_pass_;
  info.attachmentCount = 1;
  info.pAttachments = &target.view;
  info.width = target.extent.width;
  info.height = target.extent.height;
  info.layers = 1;
  CachedFramebuffer cached{target.view, target.image, target.extent, VK_NULL_HANDLE, records_, false};
  VK_CHECK(vkCreateFramebuffer(device_.device, &info, nullptr, &cached.framebuffer));
  framebuffers_.push_back(cached);
  return cached.framebuffer;
}

void Overlay::release_idle_framebuffers() {
  std::erase_if(framebuffers_, [this](const CachedFramebuffer& cached) {
    const uint64_t idle = records_ - cached.last_record;
    // A frame's slot is waited for frames_in_flight frames later, so by then
    // the GPU is done with what that frame drew into.
    const bool finished = idle >= options_.frames_in_flight;
    if (!finished || !(cached.forgotten || idle > kMaxIdleRecords)) return false;
    vkDestroyFramebuffer(device_.device, cached.framebuffer, nullptr);
    return true;
  });
}

}  // namespace penumbra::game
