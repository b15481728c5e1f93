#include "bench/results_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

namespace penumbra::bench {
namespace {

const std::vector<std::string> kFixedColumns = {
    "scene", "triangles", "technique", "views", "res", "frames", "total_ms_median", "total_ms_min",
    "total_ms_max", "rmse", "mae", "p99", "max_err", "bad_px_rate"};

constexpr const char* kPassSuffix = "_ms_median";

// Names in order of first appearance across all rows.
std::vector<std::string> union_of_names(const std::vector<BenchRow>& rows, NamedValues BenchRow::*member) {
  std::vector<std::string> names;
  for (const BenchRow& row : rows) {
    for (const auto& [name, value] : row.*member) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  return names;
}

const double* find_value(const NamedValues& values, const std::string& name) {
  for (const auto& [key, value] : values) {
    if (key == name) return &value;
  }
  return nullptr;
}

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

void append_line(std::string& out, const std::vector<std::string>& cells) {
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) out += ',';
    out += csv_field(cells[i]);
  }
  out += '\n';
}

nlohmann::ordered_json json_number(double value) {
  return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json json_object(const NamedValues& values) {
  nlohmann::ordered_json object = nlohmann::ordered_json::object();
  for (const auto& [name, value] : values) object[name] = json_number(value);
  return object;
}

}  // namespace

std::vector<std::string> csv_columns(const std::vector<BenchRow>& rows) {
  std::vector<std::string> columns = kFixedColumns;
  for (const std::string& pass : union_of_names(rows, &BenchRow::pass_ms_median)) columns.push_back(pass + kPassSuffix);
  for (const std::string& extra : union_of_names(rows, &BenchRow::extra)) columns.push_back(extra);
  return columns;
}

std::string results_csv(const std::vector<BenchRow>& rows) {
  const std::vector<std::string> passes = union_of_names(rows, &BenchRow::pass_ms_median);
  const std::vector<std::string> extras = union_of_names(rows, &BenchRow::extra);
  std::string out;
  append_line(out, csv_columns(rows));
  for (const BenchRow& row : rows) {
    std::vector<std::string> cells = {row.scene,
                                      std::to_string(row.triangles),
                                      row.technique,
                                      std::to_string(row.views),
                                      std::to_string(row.res),
                                      std::to_string(row.frames),
                                      format_number(row.total_ms_median),
                                      format_number(row.total_ms_min),
                                      format_number(row.total_ms_max),
                                      format_number(row.rmse),
                                      format_number(row.mae),
                                      format_number(row.p99),
                                      format_number(row.max_err),
                                      format_number(row.bad_px_rate)};
    for (const std::string& pass : passes) {
      const double* value = find_value(row.pass_ms_median, pass);
      cells.push_back(value ? format_number(*value) : "");
    }
    for (const std::string& extra : extras) {
      const double* value = find_value(row.extra, extra);
      cells.push_back(value ? format_number(*value) : "");
    }
    append_line(out, cells);
  }
  return out;
}

std::string results_json(const std::vector<BenchRow>& rows) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const BenchRow& row : rows) {
    nlohmann::ordered_json item;
    item["scene"] = row.scene;
    item["triangles"] = row.triangles;
    item["technique"] = row.technique;
    item["views"] = row.views;
    item["res"] = row.res;
    item["frames"] = row.frames;
    item["total_ms_median"] = json_number(row.total_ms_median);
    item["total_ms_min"] = json_number(row.total_ms_min);
    item["total_ms_max"] = json_number(row.total_ms_max);
    item["rmse"] = json_number(row.rmse);
    item["mae"] = json_number(row.mae);
    item["p99"] = json_number(row.p99);
    item["max_err"] = json_number(row.max_err);
    item["bad_px_rate"] = json_number(row.bad_px_rate);
    item["pass_ms_median"] = json_object(row.pass_ms_median);
    item["extra"] = json_object(row.extra);
    list.push_back(std::move(item));
  }
  nlohmann::ordered_json document;
  document["schema"] = "penumbra-bench-results/1";
  document["rows"] = std::move(list);
  return document.dump(2) + "\n";
}

Status write_text_file(const std::string& path, const std::string& contents) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) return Error{path + ": cannot open for writing"};
  file << contents;
  file.close();
  if (!file) return Error{path + ": write failed"};
  return Ok{};
}

Status write_results_csv(const std::string& path, const std::vector<BenchRow>& rows) {
  return write_text_file(path, results_csv(rows));
}

Status write_results_json(const std::string& path, const std::vector<BenchRow>& rows) {
  return write_text_file(path, results_json(rows));
}

}  // namespace penumbra::bench
