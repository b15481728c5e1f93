#pragma once
// Resident memory of this process, for the soak check that memory stays flat
// once the demo has warmed up (pools, caches and the driver's JIT filled).
#include <cstdint>
#include <string>
#include <vector>

namespace penumbra::game {

// Resident set size in bytes (/proc/self/statm); 0 where it cannot be read.
uint64_t resident_bytes();

// Keeps the resident size at the end of warm-up and at the end of the run.
class MemoryWatch {
 public:
  explicit MemoryWatch(uint64_t warmup_frames) : warmup_frames_(warmup_frames) {}
  // `device_bytes`: what the engine holds in device memory now (gpu/memory.h),
  // sampled beside the resident size to tell the engine's growth from the
  // driver's and the allocator's.
  void frame_finished(uint64_t frames_done, uint64_t device_bytes);
  // "memory: rss_warm_mb=A rss_end_mb=B growth_percent=C (after N warm-up frames)"
  // then "memory trace (frame:rss_mb/heap_mb/device_mb): ..." every fifth of the warm-up.
  std::string line() const;

 private:
  struct Sample {
    uint64_t frame, rss, heap, device;  // heap: bytes malloc has handed out and not had back (mallinfo2)
  };
  uint64_t warmup_frames_;
  uint64_t warm_bytes_ = 0;
  uint64_t end_bytes_ = 0;
  std::vector<Sample> trace_;
};

}  // namespace penumbra::game
