#pragma once
// Per-pass GPU times from timestamp queries, two per pass, and the fallback
// for drivers whose timestamps cannot be trusted.
//
// Usage per frame: timer.reset(cmd) before the first pass (outside rendering),
// timer.begin(cmd, p) / timer.end(cmd, p) around pass p -- outside
// vkCmdBeginRendering/EndRendering, because under multiview a timestamp takes
// one query per view -- then, after the frame's fence or timeline wait,
// timer.resolve(device)[p].ms.
//
// Why a fallback: on lavapipe (Mesa 22.3) timestamps around compute work read
// about 0 once anything has been drawn in the process, while raster passes
// stay right. The timer keeps the raw ticks so callers can see that, and
// TimingCalibration decides per pass type which clock to report:
//   GpuTimestamp     the timestamp difference (normal case);
//   HostWaitPerPass  the caller records that pass alone, submits it and waits
//                    (submit_and_wait_timed), timing it on the CPU clock. It
//                    includes submit and wake-up latency (tens of µs here) and
//                    serializes the frame, so it is a profiling mode only.
// Outputs should name the clock each figure came from (timing_clock_name).
#include <vulkan/vulkan.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "gpu/device.h"

namespace penumbra {

enum class TimingClock { GpuTimestamp, HostWaitPerPass };
const char* timing_clock_name(TimingClock clock);  // "gpu-timestamp", "host-wait-per-pass"

struct PassTime {
  bool available = false;   // both timestamps written since reset() and their results ready
  uint64_t begin_ticks = 0;  // raw values, masked to timestampValidBits
  uint64_t end_ticks = 0;
  double ms = 0.0;           // (end - begin) * timestampPeriod, in milliseconds
};

struct GpuTimer {
  VkQueryPool pool = VK_NULL_HANDLE;  // 2 * max_passes timestamp queries
  uint32_t max_passes = 0;
  bool supported = false;  // false: the queue has no timestamps; begin/end do nothing
  double ns_per_tick = 0.0;
  uint64_t valid_mask = 0;
  std::vector<uint8_t> written;  // per pass: bit 0 begin, bit 1 end, since reset()
  std::vector<PassTime> results;

  void reset(VkCommandBuffer cmd);
  void begin(VkCommandBuffer cmd, uint32_t pass);
  void end(VkCommandBuffer cmd, uint32_t pass);
  // Reads the queries written since reset(); call only after the GPU is done
  // with the frame. Passes not written this frame have available = false.
  const std::vector<PassTime>& resolve(const Device& device);
};

GpuTimer create_gpu_timer(const Device& device, uint32_t max_passes);
void destroy_gpu_timer(const Device& device, GpuTimer& timer);

// Ends `cmd`, submits it, waits, frees it; returns the host milliseconds from
// submit to the fence wait returning (the HostWaitPerPass measurement).
double submit_and_wait_timed(const Device& device, VkCommandBuffer cmd);

// A pass's timestamps are implausible when waiting for it on the host took
// at least kPlausibilityMinHostMs -- well above submit-and-wake latency
// (tens of µs on lavapipe), so the pass did real work -- while its GPU time
// reads under 1 µs or under a tenth of the host time. Measured on lavapipe
// after a draw: a 228 ms compute pass read 0.02 ms, so "exactly zero" alone
// is not the test. A genuinely tiny pass is never flagged (host time too short).
inline constexpr double kPlausibilityMinHostMs = 0.5;
inline constexpr double kPlausibilityZeroMs = 0.001;
inline constexpr double kPlausibilityMinRatio = 0.1;
bool timestamps_implausible(double gpu_ms, double host_ms);

// Which clock to trust per pass type ("splat", "mvr", ...). Every type starts
// on GpuTimestamp; observe() a pass measured both ways (a calibration frame
// run with HostWaitPerPass) and an implausible reading moves that type to
// HostWaitPerPass for good. std::map keeps reports in a stable order.
struct TimingCalibration {
  std::map<std::string, TimingClock> clocks;
  void observe(const std::string& pass_type, double gpu_ms, double host_ms);
  TimingClock clock_for(const std::string& pass_type) const;
};

}  // namespace penumbra
