#include "bench/svg_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bench/pareto.h"
#include "bench/results_io.h"
#include "bench/svg_axis.h"

namespace penumbra::bench {
namespace {

constexpr double kWidth = 960, kHeight = 600;
constexpr double kLeft = 80, kRight = 760, kTop = 50, kBottom = 530;  // the plot area; the legend goes right

const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};
constexpr size_t kColourCount = sizeof kColours / sizeof kColours[0];
enum class Marker { kCircle, kSquare, kTriangle, kDiamond };
constexpr size_t kMarkerCount = 4;

std::string num(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", value);
  return buffer;
}

struct Style {
  const char* colour;
  Marker marker;
};

Style style_for(size_t index) { return {kColours[index % kColourCount], Marker(index % kMarkerCount)}; }

// Each data point's marker has class="point" so tests and scripts can count them.
std::string marker(Marker shape, double x, double y, const char* colour, const char* css_class) {
  const std::string cls = std::string("class=\"") + css_class + "\" fill=\"" + colour + "\"";
  switch (shape) {
    case Marker::kCircle:
      return "<circle " + cls + " cx=\"" + num(x) + "\" cy=\"" + num(y) + "\" r=\"5\"/>\n";
    case Marker::kSquare:
      return "<rect " + cls + " x=\"" + num(x - 4.5) + "\" y=\"" + num(y - 4.5) + "\" width=\"9\" height=\"9\"/>\n";
    case Marker::kTriangle:
      return "<polygon " + cls + " points=\"" + num(x) + "," + num(y - 6) + " " + num(x - 5.5) + "," + num(y + 4) + " " +
             num(x + 5.5) + "," + num(y + 4) + "\"/>\n";
    case Marker::kDiamond:
      return "<polygon " + cls + " points=\"" + num(x) + "," + num(y - 6) + " " + num(x + 6) + "," + num(y) + " " +
             num(x) + "," + num(y + 6) + " " + num(x - 6) + "," + num(y) + "\"/>\n";
  }
  return {};
}

class Plot {
 public:
  Plot(Axis x, Axis y) : x_(x), y_(y) {}
  double px(double v) const { return kLeft + x_.to_unit(v) * (kRight - kLeft); }
  double py(double v) const { return kBottom - y_.to_unit(v) * (kBottom - kTop); }

  std::string frame(const std::string& title, const std::string& x_label, const std::string& y_label) const {
    std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kWidth) + "\" height=\"" +
                    num(kHeight) + "\" viewBox=\"0 0 " + num(kWidth) + " " + num(kHeight) +
                    "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    s += "<rect x=\"0\" y=\"0\" width=\"" + num(kWidth) + "\" height=\"" + num(kHeight) + "\" fill=\"white\"/>\n";
    s += "<text x=\"" + num(kWidth / 2) + "\" y=\"28\" text-anchor=\"middle\" font-size=\"16\">" + xml_escape(title) +
         "</text>\n";
    s += "<g class=\"axes\" stroke=\"#888\">\n";
    for (double t : x_.ticks()) {
      s += "<line x1=\"" + num(px(t)) + "\" y1=\"" + num(kTop) + "\" x2=\"" + num(px(t)) + "\" y2=\"" + num(kBottom) +
           "\" stroke-opacity=\"0.25\"/>\n";
      s += "<text x=\"" + num(px(t)) + "\" y=\"" + num(kBottom + 18) + "\" text-anchor=\"middle\" stroke=\"none\">" +
           format_tick(t) + "</text>\n";
    }
    for (double t : y_.ticks()) {
      s += "<line x1=\"" + num(kLeft) + "\" y1=\"" + num(py(t)) + "\" x2=\"" + num(kRight) + "\" y2=\"" + num(py(t)) +
           "\" stroke-opacity=\"0.25\"/>\n";
      s += "<text x=\"" + num(kLeft - 6) + "\" y=\"" + num(py(t) + 4) + "\" text-anchor=\"end\" stroke=\"none\">" +
           format_tick(t) + "</text>\n";
    }
    s += "<rect x=\"" + num(kLeft) + "\" y=\"" + num(kTop) + "\" width=\"" + num(kRight - kLeft) + "\" height=\"" +
         num(kBottom - kTop) + "\" fill=\"none\"/>\n</g>\n";
    s += "<text x=\"" + num((kLeft + kRight) / 2) + "\" y=\"" + num(kBottom + 45) + "\" text-anchor=\"middle\">" +
         xml_escape(x_label + (x_.log ? " (log)" : "")) + "</text>\n";
    s += "<text transform=\"translate(20 " + num((kTop + kBottom) / 2) + ") rotate(-90)\" text-anchor=\"middle\">" +
         xml_escape(y_label + (y_.log ? " (log)" : "")) + "</text>\n";
    return s;
  }

 private:
  Axis x_, y_;
};

std::string legend_entry(size_t slot, const Style& style, const std::string& name) {
  const double y = kTop + 10 + 22.0 * static_cast<double>(slot);
  return marker(style.marker, kRight + 25, y, style.colour, "legend-marker") + "<text x=\"" + num(kRight + 38) +
         "\" y=\"" + num(y + 4) + "\">" + xml_escape(name) + "</text>\n";
}

// A Pareto front as a staircase: the best error reachable within each time.
std::string step_line(const Plot& plot, const std::vector<BenchRow>& rows, const std::vector<size_t>& front,
                      const std::string& attributes) {
  if (front.size() < 2) return {};
  std::string points;
  for (size_t k = 0; k < front.size(); ++k) {
    const BenchRow& row = rows[front[k]];
    if (k > 0) points += num(plot.px(row.total_ms_median)) + "," + num(plot.py(rows[front[k - 1]].rmse)) + " ";
    points += num(plot.px(row.total_ms_median)) + "," + num(plot.py(row.rmse)) + " ";
  }
  return "<polyline fill=\"none\" " + attributes + " points=\"" + points + "\"/>\n";
}

std::vector<std::string> techniques_in_order(const std::vector<BenchRow>& rows) {
  std::vector<std::string> names;
  for (const BenchRow& row : rows) {
    if (std::find(names.begin(), names.end(), row.technique) == names.end()) names.push_back(row.technique);
  }
  return names;
}

size_t index_of(const std::vector<std::string>& names, const std::string& name) {
  return static_cast<size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

}  // namespace

std::string pareto_svg(const std::vector<BenchRow>& rows) {
  std::vector<double> times, errors;
  for (const BenchRow& row : rows) {
    if (std::isfinite(row.total_ms_median) && std::isfinite(row.rmse)) {
      times.push_back(row.total_ms_median);
      errors.push_back(row.rmse);
    }
  }
  const Plot plot(make_axis(times, AxisScale::kAuto), make_axis(errors, AxisScale::kLinear));
  std::string s = plot.frame("Soft shadows: run time against error", "total frame time, median (ms)",
                             "RMSE against ground truth");
  const std::vector<std::string> techniques = techniques_in_order(rows);
  for (size_t t = 0; t < techniques.size(); ++t) {
    const Style style = style_for(t);
    s += step_line(plot, rows, pareto_front(rows, techniques[t]),
                   std::string("class=\"front\" stroke=\"") + style.colour + "\" stroke-dasharray=\"5 4\"");
    s += legend_entry(t, style, techniques[t]);
  }
  s += step_line(plot, rows, pareto_front(rows), "class=\"front-overall\" stroke=\"black\" stroke-width=\"1.5\"");
  for (const BenchRow& row : rows) {
    if (!std::isfinite(row.total_ms_median) || !std::isfinite(row.rmse)) continue;
    const Style style = style_for(index_of(techniques, row.technique));
    const double x = plot.px(row.total_ms_median), y = plot.py(row.rmse);
    s += marker(style.marker, x, y, style.colour, "point");
    s += "<text class=\"label\" x=\"" + num(x + 7) + "\" y=\"" + num(y - 6) + "\" font-size=\"10\">V" +
         std::to_string(row.views) + " R" + std::to_string(row.res) + "</text>\n";
  }
  return s + "</svg>\n";
}

std::string time_vs_triangles_svg(const std::vector<BenchRow>& rows) {
  std::vector<double> triangles, times;
  // Series keyed by (first appearance order, technique, views) so colours are stable.
  std::vector<std::pair<std::string, uint32_t>> series;
  for (const BenchRow& row : rows) {
    if (!std::isfinite(row.total_ms_median)) continue;
    triangles.push_back(static_cast<double>(row.triangles));
    times.push_back(row.total_ms_median);
    const std::pair<std::string, uint32_t> key{row.technique, row.views};
    if (std::find(series.begin(), series.end(), key) == series.end()) series.push_back(key);
  }
  const Plot plot(make_axis(triangles, AxisScale::kLog), make_axis(times, AxisScale::kAuto));
  std::string s = plot.frame("Soft shadows: run time against scene size", "triangles", "total frame time, median (ms)");
  for (size_t k = 0; k < series.size(); ++k) {
    const Style style = style_for(k);
    std::vector<const BenchRow*> members;
    for (const BenchRow& row : rows) {
      if (std::isfinite(row.total_ms_median) && row.technique == series[k].first && row.views == series[k].second) {
        members.push_back(&row);
      }
    }
    std::stable_sort(members.begin(), members.end(),
                     [](const BenchRow* a, const BenchRow* b) { return a->triangles < b->triangles; });
    if (members.size() >= 2) {
      std::string points;
      for (const BenchRow* row : members) {
        points += num(plot.px(static_cast<double>(row->triangles))) + "," + num(plot.py(row->total_ms_median)) + " ";
      }
      s += std::string("<polyline class=\"series\" fill=\"none\" stroke=\"") + style.colour + "\" points=\"" + points +
           "\"/>\n";
    }
    for (const BenchRow* row : members) {
      s += marker(style.marker, plot.px(static_cast<double>(row->triangles)), plot.py(row->total_ms_median),
                  style.colour, "point");
    }
    s += legend_entry(k, style, series[k].first + " V" + std::to_string(series[k].second));
  }
  return s + "</svg>\n";
}

Status write_pareto_svg(const std::string& path, const std::vector<BenchRow>& rows) {
  return write_text_file(path, pareto_svg(rows));
}

Status write_time_vs_triangles_svg(const std::string& path, const std::vector<BenchRow>& rows) {
  return write_text_file(path, time_vs_triangles_svg(rows));
}

}  // namespace penumbra::bench
