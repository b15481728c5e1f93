#include "bench/progress_bar.h"

#include <unistd.h>

#include "core/assert.h"

namespace penumbra::bench {

namespace {
constexpr size_t kBarWidth = 30;
}

ProgressBar::ProgressBar(size_t total, std::string label)
    : ProgressBar(total, std::move(label), stderr, isatty(fileno(stderr)) != 0) {}

ProgressBar::ProgressBar(size_t total, std::string label, std::FILE* out, bool interactive)
    : total_(total), label_(std::move(label)), out_(out), interactive_(interactive) {
  PENUMBRA_ASSERT(out_ != nullptr, "ProgressBar needs a stream");
}

std::string ProgressBar::line(const std::string& text) const {
  const size_t filled = total_ ? done_ * kBarWidth / total_ : kBarWidth;
  std::string s = "[" + std::string(filled, '#') + std::string(kBarWidth - filled, '.') + "] " +
                  std::to_string(done_) + "/" + std::to_string(total_) + " " + label_;
  if (!text.empty()) s += " " + text;
  return s;
}

void ProgressBar::tick(const std::string& text) {
  PENUMBRA_ASSERT(done_ < total_, "ProgressBar::tick past the total of " + std::to_string(total_));
  ++done_;
  const std::string current = line(text);
  if (interactive_) {
    // Pad over the rest of a longer previous line; end the line when complete.
    const size_t pad = last_width_ > current.size() ? last_width_ - current.size() : 0;
    std::fprintf(out_, "\r%s%s%s", current.c_str(), std::string(pad, ' ').c_str(), done_ == total_ ? "\n" : "");
    last_width_ = current.size();
  } else {
    const size_t decile = done_ * 10 / total_;
    if (decile > last_decile_) {
      std::fprintf(out_, "%s\n", current.c_str());
      last_decile_ = decile;
    }
  }
  std::fflush(out_);
}

}  // namespace penumbra::bench
