#include "bench/svg_axis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace penumbra::bench {
namespace {

// 1, 2 or 5 times a power of ten, at least `raw`.
double nice_step(double raw) {
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10.0 * power;
}

}  // namespace

double Axis::to_unit(double value) const {
  if (log) {
    const double v = std::max(value, lo);
    return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
  }
  return (value - lo) / (hi - lo);
}

std::vector<double> Axis::ticks() const {
  std::vector<double> out;
  if (log) {
    const int first = static_cast<int>(std::lround(std::log10(lo)));
    const int last = static_cast<int>(std::lround(std::log10(hi)));
    // Few decades: label 2 and 5 too, or the axis has only two numbers.
    const bool fine = last - first <= 2;
    for (int e = first; e <= last; ++e) {
      for (double m : {1.0, 2.0, 5.0}) {
        const double t = m * std::pow(10.0, e);
        if ((m == 1.0 || fine) && t <= hi * (1.0 + 1e-9)) out.push_back(t);
      }
    }
    return out;
  }
  const double step = nice_step((hi - lo) / 5.0);
  for (double t = lo; t <= hi + 1e-9 * step; t += step) out.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return out;
}

Axis make_axis(std::span<const double> values, AxisScale scale) {
  std::vector<double> finite;
  for (double v : values) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  double min_positive = HUGE_VAL;
  double max_value = -HUGE_VAL;
  double min_value = HUGE_VAL;
  for (double v : finite) {
    if (v > 0.0) min_positive = std::min(min_positive, v);
    max_value = std::max(max_value, v);
    min_value = std::min(min_value, v);
  }
  const bool has_positive = min_positive < HUGE_VAL;
  Axis axis;
  axis.log = scale == AxisScale::kLog || (scale == AxisScale::kAuto && has_positive && max_value / min_positive > 10.0);
  if (axis.log) {
    if (!has_positive) min_positive = max_value = 1.0;
    axis.lo = std::pow(10.0, std::floor(std::log10(min_positive)));
    axis.hi = std::pow(10.0, std::ceil(std::log10(max_value)));
    if (axis.hi <= axis.lo) axis.hi = axis.lo * 10.0;
    return axis;
  }
  if (finite.empty()) return axis;  // [0, 1]
  // Non-negative data starts at 0 unless that would squash it into a sliver.
  if (min_value >= 0.0 && min_value <= 0.5 * max_value) min_value = 0.0;
  if (max_value - min_value <= 0.0) {
    const double pad = min_value != 0.0 ? 0.1 * std::abs(min_value) : 1.0;
    min_value -= pad;
    max_value += pad;
  }
  const double step = nice_step((max_value - min_value) / 5.0);
  axis.lo = std::floor(min_value / step) * step;
  axis.hi = std::ceil(max_value / step) * step;
  return axis;
}

std::string format_tick(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

std::string xml_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace penumbra::bench
