#pragma once
// The frame graph's Vulkan backend: realizes transients as gpu Images and
// Buffers, records each pass's barrier batch with one vkCmdPipelineBarrier2,
// wraps passes in debug labels and timestamps, and submits the frame on a
// timeline semaphore with `frames_in_flight` frames in flight.
//
// Physical handles are pointers to gpu::Image / gpu::Buffer structs cast to
// uint64_t (physical_handle()); imported resources pass their own struct the
// same way. Passes do not cast: VkPass (below) hands them the command buffer
// and the Image or Buffer behind a declared handle.
//
// Per-pass GPU times. Timestamps are the normal clock, but some drivers'
// cannot be trusted (lavapipe: compute timestamps read ~0 once anything has
// been drawn). With TimingMode::Auto, once a pass has timestamps from an
// ordinary frame, the next frame is a calibration frame: every pass is
// submitted and waited for alone and timed on the host clock; a pass whose
// ordinary timestamps are implausible beside that (gpu_timer.h) is from then
// on isolated in its own submission and timed on the host clock
// (fg::GpuClock::CpuFallback). Each figure says which clock it came from.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "fg/backend.h"
#include "fg/pass_context.h"
#include "fg_vulkan/frame_resources.h"
#include "gpu/buffer.h"
#include "gpu/commands.h"
#include "gpu/device.h"
#include "gpu/gpu_timer.h"
#include "gpu/image.h"

namespace penumbra::fg_vulkan {

enum class TimingMode {
  Auto,             // calibrate on the second frame, then timestamps where they are plausible
  Timestamps,       // always timestamps
  HostWaitPerPass,  // always isolate and host-time every pass (profiling)
};

struct BackendOptions {
  uint32_t frames_in_flight = 2;
  uint32_t max_passes = 64;
  TimingMode timing = TimingMode::Auto;
};

inline uint64_t physical_handle(const Image& image) { return reinterpret_cast<uint64_t>(&image); }
inline uint64_t physical_handle(const Buffer& buffer) { return reinterpret_cast<uint64_t>(&buffer); }
inline const Image& image_of(uint64_t physical) { return *reinterpret_cast<const Image*>(physical); }
inline const Buffer& buffer_of(uint64_t physical) { return *reinterpret_cast<const Buffer*>(physical); }

class VulkanBackend final : public fg::Backend {
 public:
  VulkanBackend(Device& device, BackendOptions options = {});
  ~VulkanBackend() override;
  VulkanBackend(const VulkanBackend&) = delete;
  VulkanBackend& operator=(const VulkanBackend&) = delete;

  // Waits until the GPU is done with the slot frame `frame` will use and
  // returns that slot, so per-frame data (uniform buffers) can be written
  // before the graph executes; the first call for a frame recycles the
  // slot's FrameResources. begin_frame() calls it too.
  uint32_t acquire_frame_slot(uint64_t frame);
  // The upload ring and descriptor arena of `slot` (frame_resources.h).
  FrameResources& frame_resources(uint32_t slot) { return *slots_.at(slot).resources; }
  uint32_t frames_in_flight() const { return options_.frames_in_flight; }
  // Semaphores the next submitted frame waits for and signals (swapchain
  // acquire and present), consumed by end_frame().
  void set_frame_semaphores(std::vector<SemaphoreSubmit> waits, std::vector<SemaphoreSubmit> signals);
  // Host wait for every submitted frame (before readback or shutdown).
  void wait_all();

  Device& device() const { return device_; }
  VkCommandBuffer command_buffer() const { return slots_[slot_].cmd; }
  TimingMode timing_mode() const { return options_.timing; }
  // Passes whose GPU times come from the host clock after calibration.
  std::vector<std::string> host_timed_passes() const;
  // Calibration frames run so far (TimingMode::Auto): one per pass that
  // brings timestamps without a verdict, not one per frame.
  uint64_t calibration_frames() const { return calibration_frames_; }

  // fg::Backend
  uint64_t create_image(const fg::ImageDesc& desc, fg::UseMask usage, std::string_view debug_name) override;
  uint64_t create_buffer(const fg::BufferDesc& desc, fg::UseMask usage, std::string_view debug_name) override;
  void destroy_image(uint64_t physical) override;
  void destroy_buffer(uint64_t physical) override;
  // One allocation for a memory group: as large and as aligned as its largest
  // and strictest member, of a type every member takes (where there is none,
  // each gets its own, and the plan's saving is not made).
  std::vector<uint64_t> create_sharing_memory(std::span<const fg::SharedMemoryObject> objects) override;
  // The memory behind a live transient (its own or its group's); for tests.
  VkDeviceMemory memory_of(uint64_t physical) const;
  void begin_frame(uint64_t frame_index) override;
  void barriers(const fg::CompiledPass& pass, std::span<const fg::Barrier> batch) override;
  void begin_pass(const fg::CompiledPass& pass) override;
  void end_pass(const fg::CompiledPass& pass) override;
  void final_barriers(std::span<const fg::Barrier> batch) override;
  void end_frame() override;
  void collect_timings(std::span<fg::PassTiming> timings) override;

 private:
  struct FrameSlot {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkFence isolation_fence = VK_NULL_HANDLE;  // for isolated (host-timed) submissions
    GpuTimer timer;
    uint64_t done_value = 0;  // timeline value its last submission signals
    uint64_t frame = 0;
    bool recorded = false;
    std::vector<std::string> pass_names;  // by pass index, for lagged timestamp results
    std::vector<double> host_ms;          // by pass index, isolated passes only (< 0: not isolated)
    std::unique_ptr<FrameResources> resources;
    uint64_t acquired_frame = UINT64_MAX;  // the frame the resources were last recycled for
  };
  struct PendingDestroy {
    uint64_t after_value;  // timeline value after which the GPU no longer uses it
    std::unique_ptr<Image> image;
    std::unique_ptr<Buffer> buffer;
    Allocation shared_memory = {};  // a memory group's, with its last object
  };
  struct SharedMemory {
    Allocation memory;
    uint32_t objects = 0;  // live objects bound to it
  };

  bool isolates(const fg::CompiledPass& pass) const;
  bool calibrating() const;
  bool wants_calibration() const;
  void submit_isolated(bool timed, uint32_t pass_index);
  void record_batch(std::span<const fg::Barrier> batch);
  void resolve_slot(FrameSlot& slot);
  void release_finished_destroys();
  // The object's share of its group's memory given up; the memory itself
  // when it was the last (into `pending`).
  void leave_shared_memory(uint64_t physical, PendingDestroy& pending);

  Device& device_;
  BackendOptions options_;
  std::vector<FrameSlot> slots_;
  uint32_t slot_ = 0;
  uint64_t frame_ = 0;
  Timeline timeline_;
  std::vector<SemaphoreSubmit> waits_, signals_;
  bool waits_consumed_ = false;
  std::vector<std::unique_ptr<Image>> images_;
  std::vector<std::unique_ptr<Buffer>> buffers_;
  std::vector<PendingDestroy> pending_destroys_;
  std::map<uint64_t, std::shared_ptr<SharedMemory>> shared_of_;  // memory-group objects by physical handle
  TimingCalibration calibration_;
  bool calibrating_ = false;
  uint64_t calibration_frames_ = 0;
  std::vector<std::string> uncalibrated_;  // passes with ordinary timestamps since the last calibration, no verdict
  uint64_t frames_begun_ = 0;
  double pass_host_start_ = 0.0;
  // The latest resolved GPU times by pass name (frames in flight > 1 read
  // them one or more frames late).
  std::vector<std::pair<std::string, double>> latest_gpu_ms_;
  std::vector<VkImageMemoryBarrier2> scratch_image_barriers_;  // record_batch's, reused
  std::vector<VkBufferMemoryBarrier2> scratch_buffer_barriers_;
};

// A pass's context on the Vulkan backend, typed:
//
//   [](const Shade& d, fg::PassContext& pass_ctx) {
//     const fg_vulkan::VkPass ctx(pass_ctx);
//     vkCmdDraw(ctx.cmd(), ...);  ...ctx.image(d.color).view...
//   }
//
// image() and buffer() check the access as fg::PassContext does (the pass
// must have declared that version).
class VkPass {
 public:
  explicit VkPass(fg::PassContext& pass) : pass_(pass), cmd_(pass.backend<VulkanBackend>().command_buffer()) {}
  VkCommandBuffer cmd() const { return cmd_; }
  const Image& image(fg::ImageHandle handle) const { return image_of(pass_.image(handle).handle); }
  const Buffer& buffer(fg::BufferHandle handle) const { return buffer_of(pass_.buffer(handle).handle); }

 private:
  fg::PassContext& pass_;
  VkCommandBuffer cmd_;
};

}  // namespace penumbra::fg_vulkan
