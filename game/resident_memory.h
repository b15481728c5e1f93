#pragma once
// Resident memory of this process, for the soak check that memory does not
// grow: the soak's second half replays its first (soak_script), so the
// pools, caches and the driver reach every size in the first, and the second
// half's highest resident size must not pass the first half's.
#include <cstdint>
#include <string>
#include <vector>

namespace penumbra::game {

// Resident set size in bytes (/proc/self/statm); 0 where it cannot be read.
uint64_t resident_bytes();

// The highest resident size in each half of a run (split after
// `first_half_frames`) and a trace beside the engine's device memory.
class MemoryWatch {
 public:
  explicit MemoryWatch(uint64_t first_half_frames) : first_half_frames_(first_half_frames) {}
  // `device_bytes`: what the engine holds in device memory now (gpu/memory.h),
  // sampled beside the resident size to tell the engine's growth from the
  // driver's and the allocator's.
  void frame_finished(uint64_t frames_done, uint64_t device_bytes);
  // "memory: rss_first_half_peak_mb=A rss_second_half_peak_mb=B growth_percent=C ..."
  // then "memory trace (frame:rss_mb/device_mb): ..." every fifth of the first half.
  std::string line() const;

 private:
  struct Sample {
    uint64_t frame, rss, device;
  };
  uint64_t first_half_frames_;
  uint64_t first_peak_ = 0, second_peak_ = 0, end_bytes_ = 0;
  std::vector<Sample> trace_;
};

}  // namespace penumbra::game
