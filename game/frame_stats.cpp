#include "game/frame_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace penumbra::game {

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  // Nearest rank, so the figure is a frame that really happened.
  const auto rank = static_cast<size_t>(std::ceil(p / 100.0 * static_cast<double>(values.size())));
  return values[std::clamp<size_t>(rank, 1, values.size()) - 1];
}

void SampleSeries::add(double value) {
  if (count_++ % stride_ == 0) kept_.push_back(value);
  if (kept_.size() < kMaxSamples) return;
  // Keep samples 0, 2s, 4s, ... (kMaxSamples is even, so the next one kept, at 2s steps, lines up).
  for (size_t i = 0; i < kMaxSamples / 2; ++i) kept_[i] = kept_[2 * i];
  kept_.resize(kMaxSamples / 2);
  stride_ *= 2;
}

void FrameStats::add_frame(double frame_ms, const fg::FrameTimings& timings) {
  frame_ms_.add(frame_ms);
  for (const fg::PassTiming& pass : timings.passes) {
    auto [it, inserted] = passes_.try_emplace(pass.name);
    if (inserted) it->second.order = static_cast<uint32_t>(passes_.size());
    it->second.cpu_ms.add(pass.cpu_ms);
    if (pass.gpu_clock != fg::GpuClock::None) it->second.gpu_ms.add(pass.gpu_ms);
    ++it->second.clocks[fg::to_string(pass.gpu_clock)];
  }
  for (const fg::CulledPass& culled : timings.culled) ++culled_[culled.name];
  for (const fg::CulledPass& skipped : timings.skipped) ++skipped_[skipped.name];
}

std::string FrameStats::summary_line(uint32_t validation_errors) const {
  const double median = percentile(frame_ms_.kept(), 50.0);
  char line[256];
  std::snprintf(line, sizeof(line), "summary: frames=%llu median_frame_ms=%.3f p95_frame_ms=%.3f fps=%.1f validation_errors=%u",
                static_cast<unsigned long long>(frame_ms_.count()), median, percentile(frame_ms_.kept(), 95.0),
                median > 0.0 ? 1000.0 / median : 0.0,
                validation_errors);
  return line;
}

std::string FrameStats::pass_table() const {
  std::vector<std::pair<uint32_t, std::string>> order;
  for (const auto& [name, series] : passes_) order.emplace_back(series.order, name);
  std::sort(order.begin(), order.end());
  std::string out = "pass                 cpu_ms(median)  gpu_ms(median)  gpu clock\n";
  char line[256];
  for (const auto& [index, name] : order) {
    const PassSeries& s = passes_.at(name);
    std::string clocks;
    for (const auto& [clock, count] : s.clocks)
      clocks += (clocks.empty() ? "" : ", ") + clock + " x" + std::to_string(count);
    std::snprintf(line, sizeof(line), "%-20s %14.3f  %14.3f  %s\n", name.c_str(), percentile(s.cpu_ms.kept(), 50.0),
                  percentile(s.gpu_ms.kept(), 50.0), clocks.c_str());
    out += line;
  }
  for (const auto& [name, frames] : culled_) out += "culled: " + name + " (" + std::to_string(frames) + " frames)\n";
  for (const auto& [name, frames] : skipped_) out += "skipped: " + name + " (" + std::to_string(frames) + " frames)\n";
  return out;
}

}  // namespace penumbra::game
