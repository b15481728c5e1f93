// Chrome Trace Event format, written by hand: the events are flat and the
// only tricky part is escaping names.
#include "fg/trace.h"

#include <cstdio>
#include <fstream>

namespace penumbra::fg {
namespace {

std::string number(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

std::string metadata(const char* what, int tid, const char* name) {
  return std::string("{\"name\":\"") + what + "\",\"ph\":\"M\",\"pid\":1,\"tid\":" + std::to_string(tid) +
         ",\"args\":{\"name\":" + json_string(name) + "}}";
}

std::string complete(const std::string& name, const char* cat, int tid, double ts_us, double dur_us,
                     const std::string& args) {
  return "{\"name\":" + json_string(name) + ",\"cat\":\"" + cat + "\",\"ph\":\"X\",\"pid\":1,\"tid\":" +
         std::to_string(tid) + ",\"ts\":" + number(ts_us) + ",\"dur\":" + number(dur_us) + ",\"args\":{" + args + "}}";
}

}  // namespace

const char* to_string(GpuClock clock) {
  switch (clock) {
    case GpuClock::None: return "none";
    case GpuClock::GpuTimestamp: return "gpu-timestamp";
    case GpuClock::CpuFallback: return "cpu-fallback";
  }
  return "?";
}

std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (char ch : text) {
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20) {
          char escape[8];
          std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(ch)));
          out += escape;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

std::string TraceWriter::json() const {
  std::vector<std::string> events = {metadata("process_name", 1, "penumbra frame graph"),
                                     metadata("thread_name", 1, "CPU"), metadata("thread_name", 2, "GPU")};
  const double origin_ms = frames_.empty() ? 0.0 : frames_.front().cpu_begin_ms;
  for (const FrameTimings& frame : frames_) {
    const double base_us = (frame.cpu_begin_ms - origin_ms) * 1000.0;
    const std::string frame_arg = "\"frame\":" + std::to_string(frame.frame_index);
    double gpu_us = base_us;  // GPU passes end to end: timestamps give durations, not a shared clock
    for (const PassTiming& p : frame.passes) {
      events.push_back(complete(p.name, "cpu", 1, base_us + p.cpu_start_ms * 1000.0, p.cpu_ms * 1000.0, frame_arg));
      if (p.gpu_clock == GpuClock::None) continue;
      events.push_back(complete(p.name, "gpu", 2, gpu_us, p.gpu_ms * 1000.0,
                                frame_arg + ",\"clock\":" + json_string(to_string(p.gpu_clock))));
      gpu_us += p.gpu_ms * 1000.0;
    }
    for (const CulledPass& c : frame.skipped)
      events.push_back("{\"name\":" + json_string("skipped: " + c.name) +
                       ",\"cat\":\"skipped\",\"ph\":\"i\",\"s\":\"t\",\"pid\":1,\"tid\":1,\"ts\":" + number(base_us) + "}");
    for (const CulledPass& c : frame.culled) {
      events.push_back("{\"name\":" + json_string("culled: " + c.name) +
                       ",\"cat\":\"culled\",\"ph\":\"i\",\"s\":\"t\",\"pid\":1,\"tid\":1,\"ts\":" + number(base_us) +
                       ",\"args\":{" + frame_arg + ",\"reason\":" + json_string(c.reason) + "}}");
    }
  }
  std::string out = "{\"traceEvents\":[\n";
  for (size_t i = 0; i < events.size(); ++i) out += events[i] + (i + 1 < events.size() ? ",\n" : "\n");
  return out + "]}\n";
}

Status TraceWriter::write_file(const std::string& path) const {
  std::ofstream file(path, std::ios::binary);
  if (!file) return Error{path + ": cannot open for writing"};
  file << json();
  if (!file) return Error{path + ": write failed"};
  return Ok{};
}

}  // namespace penumbra::fg
