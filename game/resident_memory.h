#pragma once
// Resident memory of this process, for the soak check that memory stays flat
// once the demo has warmed up (pools, caches and the driver's JIT filled).
#include <cstdint>
#include <string>

namespace penumbra::game {

// Resident set size in bytes (/proc/self/statm); 0 where it cannot be read.
uint64_t resident_bytes();

// Keeps the resident size at the end of warm-up and at the end of the run.
class MemoryWatch {
 public:
  explicit MemoryWatch(uint64_t warmup_frames) : warmup_frames_(warmup_frames) {}
  void frame_finished(uint64_t frames_done);
  // "memory: rss_warm_mb=A rss_end_mb=B growth_percent=C (after N warm-up frames)"
  std::string line() const;

 private:
  uint64_t warmup_frames_;
  uint64_t warm_bytes_ = 0;
  uint64_t end_bytes_ = 0;
};

}  // namespace penumbra::game
