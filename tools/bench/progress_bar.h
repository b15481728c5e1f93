#pragma once
// Progress of a long benchmark run. On a terminal: one line redrawn in place,
// "\r[#####.....] 12/40 label text". Elsewhere (CI logs): one line per 10%, so
// logs stay small.
#include <cstddef>
#include <cstdio>
#include <string>

namespace penumbra::bench {

class ProgressBar {
 public:
  // Writes to stderr, redrawing in place only when stderr is a terminal.
  ProgressBar(size_t total, std::string label);
  // For tests and other streams: `interactive` chooses in-place redraws.
  ProgressBar(size_t total, std::string label, std::FILE* out, bool interactive);

  // One more step done; `text` says what it was (e.g. the configuration).
  // Ticking past `total` is a programmer error.
  void tick(const std::string& text = {});
  size_t done() const { return done_; }

 private:
  std::string line(const std::string& text) const;

  size_t total_;
  std::string label_;
  std::FILE* out_;
  bool interactive_;
  size_t done_ = 0;
  size_t last_decile_ = 0;
  size_t last_width_ = 0;
};

}  // namespace penumbra::bench
