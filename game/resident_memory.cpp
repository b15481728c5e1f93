#include "game/resident_memory.h"

#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

namespace penumbra::game {

uint64_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  uint64_t size_pages = 0, resident_pages = 0;
  if (!(statm >> size_pages >> resident_pages)) return 0;
  return resident_pages * static_cast<uint64_t>(sysconf(_SC_PAGESIZE));
}

void MemoryWatch::frame_finished(uint64_t frames_done, uint64_t device_bytes) {
  if (frames_done == warmup_frames_ || warm_bytes_ == 0) warm_bytes_ = resident_bytes();
  end_bytes_ = resident_bytes();
  const uint64_t every = std::max<uint64_t>(1, warmup_frames_ / 5);
  if (frames_done % every == 0) trace_.push_back({frames_done, end_bytes_, mallinfo2().uordblks, device_bytes});
}

std::string MemoryWatch::line() const {
  const double warm = static_cast<double>(warm_bytes_) / (1024.0 * 1024.0);
  const double end = static_cast<double>(end_bytes_) / (1024.0 * 1024.0);
  const double growth = warm > 0.0 ? 100.0 * (end - warm) / warm : 0.0;
  char text[160];
  std::snprintf(text, sizeof text, "memory: rss_warm_mb=%.1f rss_end_mb=%.1f growth_percent=%.2f (after %llu warm-up frames)",
                warm, end, growth, static_cast<unsigned long long>(warmup_frames_));
  std::string out = text;
  out += "\nmemory trace (frame:rss_mb/heap_mb/device_mb):";
  const auto mb = [](uint64_t bytes) { return static_cast<double>(bytes) / (1024.0 * 1024.0); };
  for (const Sample& s : trace_) {
    std::snprintf(text, sizeof text, " %llu:%.1f/%.1f/%.1f", static_cast<unsigned long long>(s.frame), mb(s.rss), mb(s.heap),
                  mb(s.device));
    out += text;
  }
  return out;
}

}  // namespace penumbra::game
