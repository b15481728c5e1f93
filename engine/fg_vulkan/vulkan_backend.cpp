#include "fg_vulkan/vulkan_backend.h"

#include <algorithm>
#include <chrono>
#include <set>

#include "core/log.h"
#include "fg_vulkan/vulkan_mapping.h"
#include "gpu/barrier.h"
#include "gpu/debug_label.h"
#include "gpu/vk_check.h"

namespace penumbra::fg_vulkan {
namespace {

double now_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void set_latest(std::vector<std::pair<std::string, double>>& table, const std::string& name, double value) {
  for (auto& [key, v] : table) {
    if (key == name) {
      v = value;
      return;
    }
  }
  table.emplace_back(name, value);
}

const double* find_latest(const std::vector<std::pair<std::string, double>>& table, const std::string& name) {
  for (const auto& [key, v] : table)
    if (key == name) return &v;
  return nullptr;
}

ImageCreateInfo image_create_info(const fg::ImageDesc& desc, fg::UseMask usage) {
  ImageCreateInfo info;
  info.format = to_vk_format(desc.format);
  info.extent = {desc.width, desc.height};
  info.layers = desc.layers;
  info.mip_levels = desc.mip_levels;
  info.usage = to_vk_image_usage(usage);
  if (desc.array_view) info.view_type = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
  return info;
}

}  // namespace

VulkanBackend::VulkanBackend(Device& device, BackendOptions options) : device_(device), options_(options) {
  PENUMBRA_ASSERT(options_.frames_in_flight >= 1, "VulkanBackend: frames_in_flight must be at least 1");
  timeline_ = create_timeline(device_);
  slots_.resize(options_.frames_in_flight);
  for (FrameSlot& slot : slots_) {
    slot.cmd = allocate_command_buffer(device_);
    slot.isolation_fence = create_fence(device_);
    slot.timer = create_gpu_timer(device_, options_.max_passes);
    slot.resources = std::make_unique<FrameResources>(device_);
  }
}

VulkanBackend::~VulkanBackend() {
  wait_all();
  release_finished_destroys();  // everything has finished, so this releases them all
  for (auto& image : images_) penumbra::destroy_image(device_, *image);
  for (auto& buffer : buffers_) penumbra::destroy_buffer(device_, *buffer);
  std::set<SharedMemory*> freed;  // a group's memory once, after all its objects
  for (auto& [physical, shared] : shared_of_)
    if (freed.insert(shared.get()).second) free_memory(device_, shared->memory);
  shared_of_.clear();
  for (FrameSlot& slot : slots_) {
    slot.resources.reset();
    destroy_gpu_timer(device_, slot.timer);
    vkDestroyFence(device_.device, slot.isolation_fence, nullptr);
    free_command_buffer(device_, slot.cmd);
  }
  destroy_timeline(device_, timeline_);
}

uint32_t VulkanBackend::acquire_frame_slot(uint64_t frame) {
  const auto slot = static_cast<uint32_t>(frame % options_.frames_in_flight);
  wait_timeline(device_, timeline_, slots_[slot].done_value);
  if (slots_[slot].acquired_frame != frame) {
    slots_[slot].resources->recycle();
    slots_[slot].acquired_frame = frame;
  }
  return slot;
}

void VulkanBackend::set_frame_semaphores(std::vector<SemaphoreSubmit> waits, std::vector<SemaphoreSubmit> signals) {
  waits_ = std::move(waits);
  signals_ = std::move(signals);
}

void VulkanBackend::wait_all() { wait_timeline(device_, timeline_, timeline_.value); }

std::vector<std::string> VulkanBackend::host_timed_passes() const {
  std::vector<std::string> names;
  for (const auto& [name, clock] : calibration_.clocks)
    if (clock == TimingClock::HostWaitPerPass) names.push_back(name);
  return names;
}

uint64_t VulkanBackend::create_image(const fg::ImageDesc& desc, fg::UseMask usage, std::string_view debug_name) {
  auto image = std::make_unique<Image>(penumbra::create_image(device_, image_create_info(desc, usage)));
  const std::string name(debug_name);
  name_object(device_, image->image, name.c_str());
  images_.push_back(std::move(image));
  return physical_handle(*images_.back());
}

uint64_t VulkanBackend::create_buffer(const fg::BufferDesc& desc, fg::UseMask usage, std::string_view debug_name) {
  auto buffer = std::make_unique<Buffer>(penumbra::create_buffer(device_, desc.size, to_vk_buffer_usage(usage), false));
  const std::string name(debug_name);
  name_object(device_, buffer->buffer, name.c_str());
  buffers_.push_back(std::move(buffer));
  return physical_handle(*buffers_.back());
}

// The pool calls these after the frame that last used the object was
// submitted; destruction waits until the timeline passes that submission.
void VulkanBackend::destroy_image(uint64_t physical) {
  auto it = std::find_if(images_.begin(), images_.end(), [&](auto& i) { return physical_handle(*i) == physical; });
  PENUMBRA_ASSERT(it != images_.end(), "VulkanBackend::destroy_image: not a transient of this backend");
  PendingDestroy pending{timeline_.value, std::move(*it), nullptr};
  leave_shared_memory(physical, pending);
  pending_destroys_.push_back(std::move(pending));
  images_.erase(it);
}

void VulkanBackend::destroy_buffer(uint64_t physical) {
  auto it = std::find_if(buffers_.begin(), buffers_.end(), [&](auto& b) { return physical_handle(*b) == physical; });
  PENUMBRA_ASSERT(it != buffers_.end(), "VulkanBackend::destroy_buffer: not a transient of this backend");
  PendingDestroy pending{timeline_.value, nullptr, std::move(*it)};
  leave_shared_memory(physical, pending);
  pending_destroys_.push_back(std::move(pending));
  buffers_.erase(it);
}

void VulkanBackend::leave_shared_memory(uint64_t physical, PendingDestroy& pending) {
  auto shared = shared_of_.find(physical);
  if (shared == shared_of_.end()) return;
  if (--shared->second->objects == 0) pending.shared_memory = shared->second->memory;
  shared_of_.erase(shared);
}

std::vector<uint64_t> VulkanBackend::create_sharing_memory(std::span<const fg::SharedMemoryObject> objects) {
  std::vector<uint64_t> physical;
  std::vector<Image*> images;  // by object; null for a buffer
  std::vector<Buffer*> buffers;
  VkMemoryRequirements needs{0, 1, ~0u};
  for (const fg::SharedMemoryObject& o : objects) {
    VkMemoryRequirements r{};
    if (o.is_image) {
      images_.push_back(std::make_unique<Image>(create_unbound_image(device_, image_create_info(o.image, o.usage))));
      vkGetImageMemoryRequirements(device_.device, images_.back()->image, &r);
      physical.push_back(physical_handle(*images_.back()));
      images.push_back(images_.back().get());
      buffers.push_back(nullptr);
    } else {
      buffers_.push_back(
          std::make_unique<Buffer>(create_unbound_buffer(device_, o.buffer.size, to_vk_buffer_usage(o.usage))));
      vkGetBufferMemoryRequirements(device_.device, buffers_.back()->buffer, &r);
      physical.push_back(physical_handle(*buffers_.back()));
      images.push_back(nullptr);
      buffers.push_back(buffers_.back().get());
    }
    needs.size = std::max(needs.size, r.size);
    needs.alignment = std::max(needs.alignment, r.alignment);
    needs.memoryTypeBits &= r.memoryTypeBits;
  }
  auto shared = std::make_shared<SharedMemory>();
  if (needs.memoryTypeBits != 0) shared->memory = allocate_memory(device_, needs, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  for (size_t i = 0; i < objects.size(); ++i) {
    const std::string name(objects[i].debug_name);
    if (objects[i].is_image) {
      Image& image = *images[i];
      if (!shared->memory.memory) {  // no type every member takes: memory of its own
        VkMemoryRequirements r;
        vkGetImageMemoryRequirements(device_.device, image.image, &r);
        image.memory = allocate_memory(device_, r, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
      }
      bind_image_memory(device_, image, shared->memory.memory ? shared->memory.memory : image.memory.memory, 0);
      name_object(device_, image.image, name.c_str());
    } else {
      Buffer& buffer = *buffers[i];
      if (!shared->memory.memory) {
        VkMemoryRequirements r;
        vkGetBufferMemoryRequirements(device_.device, buffer.buffer, &r);
        buffer.memory = allocate_memory(device_, r, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
      }
      VK_CHECK(vkBindBufferMemory(device_.device, buffer.buffer,
                                  shared->memory.memory ? shared->memory.memory : buffer.memory.memory, 0));
      name_object(device_, buffer.buffer, name.c_str());
    }
    if (shared->memory.memory) {
      ++shared->objects;
      shared_of_[physical[i]] = shared;
    }
  }
  return physical;
}

VkDeviceMemory VulkanBackend::memory_of(uint64_t physical) const {
  if (auto shared = shared_of_.find(physical); shared != shared_of_.end()) return shared->second->memory.memory;
  for (const auto& image : images_)
    if (physical_handle(*image) == physical) return image->memory.memory;
  for (const auto& buffer : buffers_)
    if (physical_handle(*buffer) == physical) return buffer->memory.memory;
  return VK_NULL_HANDLE;
}

void VulkanBackend::release_finished_destroys() {
  const uint64_t completed = timeline_completed_value(device_, timeline_);
  std::erase_if(pending_destroys_, [&](PendingDestroy& pending) {
    if (pending.after_value > completed) return false;
    if (pending.image) penumbra::destroy_image(device_, *pending.image);
    if (pending.buffer) penumbra::destroy_buffer(device_, *pending.buffer);
    free_memory(device_, pending.shared_memory);  // after its last object
    return true;
  });
}

void VulkanBackend::begin_frame(uint64_t frame_index) {
  frame_ = frame_index;
  slot_ = acquire_frame_slot(frame_index);
  FrameSlot& slot = slots_[slot_];
  resolve_slot(slot);  // the frame that used this slot before is done: keep its GPU times
  release_finished_destroys();
  slot.frame = frame_index;
  calibrating_ = wants_calibration();
  ++frames_begun_;
  slot.pass_names.assign(options_.max_passes, std::string());
  slot.host_ms.assign(options_.max_passes, -1.0);
  waits_consumed_ = false;
  VK_CHECK(vkResetCommandBuffer(slot.cmd, 0));
  begin_commands(slot.cmd);
  slot.timer.reset(slot.cmd);
}

// Calibrate once a pass has timestamp readings from ordinary frames but no
// verdict yet (a new pass, or the start). The calibration frame isolates every
// pass and times it on the host; end_frame() compares that with the pass's
// ordinary-frame timestamps. (An isolated pass's own timestamps may look
// right even where ordinary ones do not, so they are never the evidence.)
//
// Only passes that produced timestamps since the last calibration count: a
// pass that ran once and was then skipped (the kept static maps' splat) would
// otherwise make every later frame a calibration frame, every pass of it
// submitted alone (4 ms of the demo's 41 on lavapipe).
bool VulkanBackend::wants_calibration() const {
  return options_.timing == TimingMode::Auto && !uncalibrated_.empty();
}

bool VulkanBackend::calibrating() const { return calibrating_; }

bool VulkanBackend::isolates(const fg::CompiledPass& pass) const {
  if (options_.timing == TimingMode::HostWaitPerPass || calibrating()) return true;
  return options_.timing == TimingMode::Auto && calibration_.clock_for(pass.name) == TimingClock::HostWaitPerPass;
}

// Ends the current command buffer, submits it alone and waits, then begins
// recording again. Returns the host milliseconds from submit to completion.
void VulkanBackend::submit_isolated(bool timed, uint32_t pass_index) {
  FrameSlot& slot = slots_[slot_];
  VK_CHECK(vkEndCommandBuffer(slot.cmd));
  const double start = now_ms();
  submit(device_, slot.cmd, waits_consumed_ ? std::span<const SemaphoreSubmit>() : std::span(waits_), {},
         slot.isolation_fence);
  waits_consumed_ = true;
  VK_CHECK(vkWaitForFences(device_.device, 1, &slot.isolation_fence, VK_TRUE, UINT64_MAX));
  if (timed) slot.host_ms[pass_index] = now_ms() - start;
  VK_CHECK(vkResetFences(device_.device, 1, &slot.isolation_fence));
  VK_CHECK(vkResetCommandBuffer(slot.cmd, 0));
  begin_commands(slot.cmd);
}

// Called for every pass: the scratch vectors keep their capacity across
// passes and frames, so steady-state frames allocate nothing here.
void VulkanBackend::record_batch(std::span<const fg::Barrier> batch) {
  std::vector<VkImageMemoryBarrier2>& images = scratch_image_barriers_;
  std::vector<VkBufferMemoryBarrier2>& buffers = scratch_buffer_barriers_;
  images.clear();
  buffers.clear();
  for (const fg::Barrier& barrier : batch) {
    PENUMBRA_ASSERT(barrier.physical != 0, "barrier for '" + barrier.name + "' has no physical resource");
    if (barrier.is_image) {
      const Image& image = image_of(barrier.physical);
      images.push_back(to_vk_image_barrier(barrier, image.image, image.aspect));
    } else {
      buffers.push_back(to_vk_buffer_barrier(barrier, buffer_of(barrier.physical)));
    }
  }
  pipeline_barrier(command_buffer(), images, buffers);
}

void VulkanBackend::barriers(const fg::CompiledPass& pass, std::span<const fg::Barrier> batch) {
  // An isolated pass starts from an empty queue so its submission times it alone.
  if (isolates(pass)) submit_isolated(false, pass.index);
  record_batch(batch);
}

void VulkanBackend::begin_pass(const fg::CompiledPass& pass) {
  FrameSlot& slot = slots_[slot_];
  PENUMBRA_ASSERT(pass.index < options_.max_passes,
                  "frame has more passes than BackendOptions::max_passes (" + std::to_string(options_.max_passes) + ")");
  slot.pass_names[pass.index] = pass.name;
  begin_label(device_, slot.cmd, pass.name.c_str());
  slot.timer.begin(slot.cmd, pass.index);
}

void VulkanBackend::end_pass(const fg::CompiledPass& pass) {
  FrameSlot& slot = slots_[slot_];
  slot.timer.end(slot.cmd, pass.index);
  end_label(device_, slot.cmd);
  if (isolates(pass)) submit_isolated(true, pass.index);
}

void VulkanBackend::final_barriers(std::span<const fg::Barrier> batch) { record_batch(batch); }

void VulkanBackend::end_frame() {
  FrameSlot& slot = slots_[slot_];
  VK_CHECK(vkEndCommandBuffer(slot.cmd));
  slot.done_value = submit_signal_timeline(device_, slot.cmd, timeline_,
                                           waits_consumed_ ? std::span<const SemaphoreSubmit>() : std::span(waits_),
                                           signals_);
  slot.recorded = true;
  waits_.clear();
  signals_.clear();
  if (calibrating_) {
    const std::vector<std::string> before = host_timed_passes();
    for (uint32_t i = 0; i < options_.max_passes; ++i) {
      if (slot.pass_names[i].empty() || slot.host_ms[i] < 0.0) continue;
      if (const double* gpu = find_latest(latest_gpu_ms_, slot.pass_names[i]))
        calibration_.observe(slot.pass_names[i], *gpu, slot.host_ms[i]);
    }
    for (const std::string& name : host_timed_passes())
      if (std::find(before.begin(), before.end(), name) == before.end())
        PENUMBRA_INFO("timestamps of pass '%s' are implausible on this driver: its GPU time now comes from the "
                      "host clock (cpu-fallback)", name.c_str());
    calibrating_ = false;
    ++calibration_frames_;
    uncalibrated_.clear();  // those that did not run wait for their next timestamps
  }
  if (options_.frames_in_flight == 1) {
    wait_timeline(device_, timeline_, slot.done_value);
    resolve_slot(slot);
  }
}

void VulkanBackend::resolve_slot(FrameSlot& slot) {
  if (!slot.recorded) return;
  slot.recorded = false;
  const std::vector<PassTime>& times = slot.timer.resolve(device_);
  for (uint32_t i = 0; i < options_.max_passes && i < slot.pass_names.size(); ++i) {
    if (slot.pass_names[i].empty()) continue;
    // Isolated passes were timed on the host; their timestamps are no evidence.
    if (!times[i].available || slot.host_ms[i] >= 0.0) continue;
    const std::string& name = slot.pass_names[i];
    set_latest(latest_gpu_ms_, name, times[i].ms);
    const bool listed = std::find(uncalibrated_.begin(), uncalibrated_.end(), name) != uncalibrated_.end();
    if (!calibration_.clocks.contains(name) && !listed) uncalibrated_.push_back(name);
  }
}

void VulkanBackend::collect_timings(std::span<fg::PassTiming> timings) {
  const FrameSlot& slot = slots_[slot_];
  for (uint32_t i = 0; i < timings.size(); ++i) {
    fg::PassTiming& timing = timings[i];
    if (i < slot.host_ms.size() && slot.host_ms[i] >= 0.0) {
      timing.gpu_ms = slot.host_ms[i];  // this frame's own, exact
      timing.gpu_clock = fg::GpuClock::CpuFallback;
    } else if (const double* gpu = find_latest(latest_gpu_ms_, timing.name)) {
      timing.gpu_ms = *gpu;  // this frame's with one frame in flight, else the latest finished frame's
      timing.gpu_clock = fg::GpuClock::GpuTimestamp;
    }
  }
}

}  // namespace penumbra::fg_vulkan
