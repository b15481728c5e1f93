#include "fg/null_backend.h"

#include <cstdio>

#include "fg/plan_dump.h"

namespace penumbra::fg {
namespace {

std::string hex(uint64_t value) {
  char text[32];
  std::snprintf(text, sizeof text, "0x%llx", static_cast<unsigned long long>(value));
  return text;
}

}  // namespace

std::string NullBackend::log_text() const {
  std::string out;
  for (const std::string& line : log_) out += line + "\n";
  return out;
}

uint64_t NullBackend::create_image(const ImageDesc& desc, UseMask usage, std::string_view debug_name) {
  const uint64_t handle = next_handle_++;
  ++live_;
  record("create_image " + hex(handle) + " '" + std::string(debug_name) + "' " + describe(desc) +
         " usage=" + describe_uses(usage));
  return handle;
}

uint64_t NullBackend::create_buffer(const BufferDesc& desc, UseMask usage, std::string_view debug_name) {
  const uint64_t handle = next_handle_++;
  ++live_;
  record("create_buffer " + hex(handle) + " '" + std::string(debug_name) + "' " + describe(desc) +
         " usage=" + describe_uses(usage));
  return handle;
}

std::vector<uint64_t> NullBackend::create_sharing_memory(std::span<const SharedMemoryObject> objects) {
  std::string names;
  for (const SharedMemoryObject& o : objects) names += (names.empty() ? "'" : ", '") + std::string(o.debug_name) + "'";
  record("share memory: " + names);
  return Backend::create_sharing_memory(objects);
}

void NullBackend::destroy_image(uint64_t physical) {
  --live_;
  record("destroy_image " + hex(physical));
}

void NullBackend::destroy_buffer(uint64_t physical) {
  --live_;
  record("destroy_buffer " + hex(physical));
}

void NullBackend::begin_frame(uint64_t frame_index) { record("begin_frame " + std::to_string(frame_index)); }

void NullBackend::barriers(const CompiledPass& pass, std::span<const Barrier> batch) {
  record("barriers '" + pass.name + "': " + std::to_string(batch.size()));
  for (const Barrier& b : batch) record("  " + describe(b) + " on " + hex(b.physical));
}

void NullBackend::begin_pass(const CompiledPass& pass) { record("begin_pass '" + pass.name + "'"); }

void NullBackend::end_pass(const CompiledPass& pass) { record("end_pass '" + pass.name + "'"); }

void NullBackend::final_barriers(std::span<const Barrier> batch) {
  record("final_barriers: " + std::to_string(batch.size()));
  for (const Barrier& b : batch) record("  " + describe(b) + " on " + hex(b.physical));
}

void NullBackend::end_frame() { record("end_frame"); }

void NullBackend::collect_timings(std::span<PassTiming> timings) {
  for (PassTiming& t : timings) {
    if (auto it = gpu_ms_by_pass.find(t.name); it != gpu_ms_by_pass.end()) {
      t.gpu_ms = it->second;
      t.gpu_clock = GpuClock::GpuTimestamp;
    } else if (cpu_fallback) {
      t.gpu_ms = t.cpu_ms;
      t.gpu_clock = GpuClock::CpuFallback;
    } else {
      t.gpu_ms = 0.0;
      t.gpu_clock = GpuClock::None;
    }
  }
}

}  // namespace penumbra::fg
