#include "game/resident_memory.h"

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
  end_bytes_ = resident_bytes();
  uint64_t& peak = frames_done <= first_half_frames_ ? first_peak_ : second_peak_;
  peak = std::max(peak, end_bytes_);
  const uint64_t every = std::max<uint64_t>(1, first_half_frames_ / 5);
  if (frames_done % every == 0) trace_.push_back({frames_done, end_bytes_, device_bytes});
}

std::string MemoryWatch::line() const {
  const auto mb = [](uint64_t bytes) { return static_cast<double>(bytes) / (1024.0 * 1024.0); };
  const double first = mb(first_peak_), second = mb(second_peak_);
  const double growth = first > 0.0 && second > 0.0 ? 100.0 * (second - first) / first : 0.0;
  char text[256];
  std::snprintf(text, sizeof text,
                "memory: rss_first_half_peak_mb=%.1f rss_second_half_peak_mb=%.1f growth_percent=%.2f rss_end_mb=%.1f "
                "(halves split after frame %llu)",
                first, second, growth, mb(end_bytes_), static_cast<unsigned long long>(first_half_frames_));
  std::string out = text;
  out += "\nmemory trace (frame:rss_mb/device_mb):";
  for (const Sample& s : trace_) {
    std::snprintf(text, sizeof text, " %llu:%.1f/%.1f", static_cast<unsigned long long>(s.frame), mb(s.rss), mb(s.device));
    out += text;
  }
  return out;
}

}  // namespace penumbra::game
