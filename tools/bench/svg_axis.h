#pragma once
// Axis scaling and small SVG helpers shared by the plots in svg_plots.cpp.
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra::bench {

enum class AxisScale { kAuto, kLinear, kLog };

struct Axis {
  double lo = 0.0;
  double hi = 1.0;
  bool log = false;
  // Where `value` falls along the axis, 0 at lo and 1 at hi. On a log axis,
  // zero and negative values sit at the floor (lo) instead of vanishing.
  double to_unit(double value) const;
  std::vector<double> ticks() const;
};

// An axis covering the finite values. kAuto picks log when the positive values
// span more than 10x; an empty or single-valued set still gets a usable range.
Axis make_axis(std::span<const double> values, AxisScale scale);

std::string format_tick(double value);
std::string xml_escape(std::string_view text);

}  // namespace penumbra::bench
