#include "gpu/gpu_timer.h"

#include <chrono>

#include "gpu/commands.h"
#include "gpu/vk_check.h"

namespace penumbra {

const char* timing_clock_name(TimingClock clock) {
  return clock == TimingClock::GpuTimestamp ? "gpu-timestamp" : "host-wait-per-pass";
}

GpuTimer create_gpu_timer(const Device& device, uint32_t max_passes) {
  PENUMBRA_ASSERT(max_passes > 0, "create_gpu_timer: max_passes is 0");
  GpuTimer timer;
  timer.max_passes = max_passes;
  timer.supported = device.limits.timestampValidBits > 0 && device.limits.timestampPeriod > 0.0f;
  timer.ns_per_tick = static_cast<double>(device.limits.timestampPeriod);
  const uint32_t bits = device.limits.timestampValidBits;
  timer.valid_mask = bits >= 64 ? ~uint64_t{0} : (uint64_t{1} << bits) - 1;
  timer.written.assign(max_passes, 0);
  timer.results.assign(max_passes, PassTime{});
  if (!timer.supported) return timer;
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = 2 * max_passes;
  VK_CHECK(vkCreateQueryPool(device.device, &info, nullptr, &timer.pool));
  return timer;
}

void destroy_gpu_timer(const Device& device, GpuTimer& timer) {
  if (timer.pool) vkDestroyQueryPool(device.device, timer.pool, nullptr);
  timer = {};
}

void GpuTimer::reset(VkCommandBuffer cmd) {
  written.assign(max_passes, 0);
  if (supported) vkCmdResetQueryPool(cmd, pool, 0, 2 * max_passes);
}

void GpuTimer::begin(VkCommandBuffer cmd, uint32_t pass) {
  PENUMBRA_ASSERT(pass < max_passes, "GpuTimer::begin: pass " + std::to_string(pass) + " of a timer for " +
                                         std::to_string(max_passes) + " passes");
  written[pass] |= 1;
  // TOP_OF_PIPE: the time the pass's first command may start.
  if (supported) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, pool, 2 * pass);
}

void GpuTimer::end(VkCommandBuffer cmd, uint32_t pass) {
  PENUMBRA_ASSERT(pass < max_passes && (written[pass] & 1),
                  "GpuTimer::end: pass " + std::to_string(pass) + " was not begun");
  written[pass] |= 2;
  // ALL_COMMANDS: written once every earlier command has finished.
  if (supported) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool, 2 * pass + 1);
}

const std::vector<PassTime>& GpuTimer::resolve(const Device& device) {
  for (uint32_t pass = 0; pass < max_passes; ++pass) {
    PassTime& time = results[pass];
    time = {};
    if (!supported || written[pass] != 3) continue;
    uint64_t data[4] = {};  // begin value, begin availability, end value, end availability
    const VkResult result =
        vkGetQueryPoolResults(device.device, pool, 2 * pass, 2, sizeof(data), data, 2 * sizeof(uint64_t),
                              VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WITH_AVAILABILITY_BIT);
    if (result == VK_NOT_READY) continue;
    VK_CHECK(result);
    if (!data[1] || !data[3]) continue;
    time.available = true;
    time.begin_ticks = data[0] & valid_mask;
    time.end_ticks = data[2] & valid_mask;
    const uint64_t ticks = (time.end_ticks - time.begin_ticks) & valid_mask;  // survives wrap-around
    time.ms = static_cast<double>(ticks) * ns_per_tick * 1e-6;
  }
  return results;
}

double submit_and_wait_timed(const Device& device, VkCommandBuffer cmd) {
  const auto start = std::chrono::steady_clock::now();
  submit_and_wait(device, cmd);
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

bool timestamps_implausible(double gpu_ms, double host_ms) {
  if (host_ms < kPlausibilityMinHostMs) return false;  // too short to tell work from submit latency
  return gpu_ms < kPlausibilityZeroMs || gpu_ms < kPlausibilityMinRatio * host_ms;
}

void TimingCalibration::observe(const std::string& pass_type, double gpu_ms, double host_ms) {
  auto it = clocks.try_emplace(pass_type, TimingClock::GpuTimestamp).first;
  if (timestamps_implausible(gpu_ms, host_ms)) it->second = TimingClock::HostWaitPerPass;
}

TimingClock TimingCalibration::clock_for(const std::string& pass_type) const {
  auto it = clocks.find(pass_type);
  return it == clocks.end() ? TimingClock::GpuTimestamp : it->second;
}

}  // namespace penumbra
