// The Chrome Trace Event writer: valid JSON, the expected events and tracks.
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fg/null_backend.h"
#include "fg/trace.h"
#include "fg_test_util.h"

namespace penumbra::fg::testing {
namespace {

class Trace : public FgTest {};

// A minimal JSON syntax check (objects, arrays, strings, numbers, literals):
// enough to know a trace viewer's parser will accept the file.
class JsonChecker {
 public:
  explicit JsonChecker(const std::string& text) : s_(text) {}
  bool valid() {
    skip();
    if (!value()) return false;
    skip();
    return i_ == s_.size();
  }

 private:
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  bool string() {
    if (!eat('"')) return false;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (static_cast<unsigned char>(s_[i_]) < 0x20) return false;
      if (s_[i_] == '\\') ++i_;
      ++i_;
    }
    return i_++ < s_.size();
  }
  bool value() {
    skip();
    if (i_ >= s_.size()) return false;
    const char c = s_[i_];
    if (c == '{') return sequence('{', '}', true);
    if (c == '[') return sequence('[', ']', false);
    if (c == '"') return string();
    const size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '-' || s_[i_] == '.' ||
                              s_[i_] == '+')) {
      ++i_;
    }
    return i_ > start;
  }
  bool sequence(char open, char close, bool members) {
    eat(open);
    if (eat(close)) return true;
    do {
      if (members && !(string() && eat(':'))) return false;
      if (!value()) return false;
    } while (eat(','));
    return eat(close);
  }
  const std::string& s_;
  size_t i_ = 0;
};

size_t count(const std::string& text, const std::string& needle) {
  size_t n = 0;
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

FrameTimings frame(uint64_t index, double begin_ms) {
  FrameTimings f;
  f.frame_index = index;
  f.cpu_begin_ms = begin_ms;
  f.passes = {PassTiming{"shadow \"map\"", 0.5, 2.0, GpuClock::GpuTimestamp, 0.0},
              PassTiming{"resolve", 0.25, 1.5, GpuClock::CpuFallback, 0.75},
              PassTiming{"untimed", 0.1, 0.0, GpuClock::None, 1.0}};
  f.culled = {CulledPass{3, "debug", "nothing reads 'debug_view' v1"}};
  return f;
}

TEST_F(Trace, JsonIsValidAndHasTheTracks) {
  TraceWriter writer;
  writer.add_frame(frame(7, 1000.0));
  writer.add_frame(frame(8, 1016.0));
  const std::string json = writer.json();
  EXPECT_TRUE(JsonChecker(json).valid()) << json;
  EXPECT_EQ(json.rfind("{\"traceEvents\":[", 0), 0u);
  EXPECT_EQ(count(json, "\"ph\":\"M\""), 3u);
  EXPECT_NE(json.find("\"name\":\"thread_name\",\"ph\":\"M\",\"pid\":1,\"tid\":1,\"args\":{\"name\":\"CPU\"}"), std::string::npos);
  EXPECT_NE(json.find("\"name\":\"thread_name\",\"ph\":\"M\",\"pid\":1,\"tid\":2,\"args\":{\"name\":\"GPU\"}"), std::string::npos);
  // 3 CPU + 2 GPU (the untimed pass has none) per frame.
  EXPECT_EQ(count(json, "\"ph\":\"X\""), 10u);
  EXPECT_EQ(count(json, "\"tid\":2,"), 2u * 2 + 1) << "4 GPU events and the GPU thread name";
  EXPECT_EQ(count(json, "\"clock\":\"gpu-timestamp\""), 2u);
  EXPECT_EQ(count(json, "\"clock\":\"cpu-fallback\""), 2u);
  EXPECT_EQ(count(json, "\"ph\":\"i\""), 2u);
  EXPECT_NE(json.find("\"name\":\"shadow \\\"map\\\"\""), std::string::npos) << "names are escaped";
  // Frame 8 starts 16 ms after frame 7; its GPU passes follow each other from there.
  EXPECT_NE(json.find("\"name\":\"resolve\",\"cat\":\"cpu\",\"ph\":\"X\",\"pid\":1,\"tid\":1,\"ts\":16750.000,\"dur\":250.000"),
            std::string::npos) << json;
  EXPECT_NE(json.find("\"name\":\"resolve\",\"cat\":\"gpu\",\"ph\":\"X\",\"pid\":1,\"tid\":2,\"ts\":18000.000,\"dur\":1500.000"),
            std::string::npos) << json;
}

TEST_F(Trace, EmptyWriterIsStillValid) {
  EXPECT_TRUE(JsonChecker(TraceWriter().json()).valid());
}

TEST_F(Trace, StringEscaping) {
  EXPECT_EQ(json_string("a\"b\\c\nd\x01"), "\"a\\\"b\\\\c\\nd\\u0001\"");
  EXPECT_FALSE(JsonChecker("{\"a\":[1,2}").valid()) << "the checker itself can fail";
}

TEST_F(Trace, WritesAnExecutedGraphToAFile) {
  FrameGraph g;
  NullBackend backend;
  backend.cpu_fallback = true;
  TraceWriter writer;
  for (int f = 0; f < 2; ++f) {
    build_first_frame(g, f == 0);
    ASSERT_TRUE(g.compile().ok());
    g.execute(backend);
    writer.add_frame(g.last_timings());
    g.reset();
  }
  const std::string path = (std::filesystem::temp_directory_path() / "penumbra_fg_trace_test.json").string();
  ASSERT_TRUE(writer.write_file(path).ok());
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  std::filesystem::remove(path);
  EXPECT_TRUE(JsonChecker(text.str()).valid());
  EXPECT_EQ(count(text.str(), "\"name\":\"shading\",\"cat\":\"cpu\""), 2u);
  EXPECT_EQ(count(text.str(), "\"name\":\"culled: shadow_map\""), 1u) << "culled in the second frame only";
  EXPECT_FALSE(writer.write_file("/nonexistent-dir/x.json").ok());
  g.release_transients(backend);
}

}  // namespace
}  // namespace penumbra::fg::testing
