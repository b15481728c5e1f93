#pragma once
// A backend that records nothing on a GPU but writes every call it gets as a
// line of text, so tests can check the order of barriers, passes and
// callbacks, and pool creations/destructions. Physical handles count up from
// 0x1000 (deterministic). GPU timings are faked from `gpu_ms_by_pass`.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "fg/backend.h"

namespace penumbra::fg {

class NullBackend : public Backend {
 public:
  // Passes listed here get GpuClock::GpuTimestamp with this time; the others
  // get CpuFallback (gpu_ms = cpu_ms) if `cpu_fallback`, else None.
  std::map<std::string, double> gpu_ms_by_pass;
  bool cpu_fallback = false;

  // A pass's execute callback can add its own lines ("draw 3 vertices").
  void record(std::string line) { log_.push_back(std::move(line)); }
  const std::vector<std::string>& log() const { return log_; }
  std::string log_text() const;  // lines joined with '\n'
  void clear_log() { log_.clear(); }
  uint32_t live_objects() const { return live_; }

  uint64_t create_image(const ImageDesc& desc, UseMask usage, std::string_view debug_name) override;
  uint64_t create_buffer(const BufferDesc& desc, UseMask usage, std::string_view debug_name) override;
  // Logs "share memory: 'a', 'b'", then makes each as create_image/_buffer do.
  std::vector<uint64_t> create_sharing_memory(std::span<const SharedMemoryObject> objects) override;
  void destroy_image(uint64_t physical) override;
  void destroy_buffer(uint64_t physical) override;
  void begin_frame(uint64_t frame_index) override;
  void barriers(const CompiledPass& pass, std::span<const Barrier> batch) override;
  void begin_pass(const CompiledPass& pass) override;
  void end_pass(const CompiledPass& pass) override;
  void final_barriers(std::span<const Barrier> batch) override;
  void end_frame() override;
  void collect_timings(std::span<PassTiming> timings) override;

 private:
  std::vector<std::string> log_;
  uint64_t next_handle_ = 0x1000;
  uint32_t live_ = 0;
};

}  // namespace penumbra::fg
