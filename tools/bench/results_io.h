#pragma once
// Writing benchmark rows as CSV (for spreadsheets and pandas) and JSON (for
// scripts). Both carry the same values; the columns are listed in README.md.
#include <string>
#include <vector>

#include "bench/bench_row.h"
#include "core/result.h"

namespace penumbra::bench {

// The CSV header: the fixed columns, then `<pass>_ms_median` for every pass
// name in any row (in order of first appearance), then the extra columns.
std::vector<std::string> csv_columns(const std::vector<BenchRow>& rows);

// The whole CSV document (header and one line per row). Numbers use %.6g,
// NaN is written `nan`, a pass or extra a row lacks is an empty cell.
std::string results_csv(const std::vector<BenchRow>& rows);
// {"schema": "penumbra-bench-results/1", "rows": [...]}; NaN becomes null.
std::string results_json(const std::vector<BenchRow>& rows);

Status write_results_csv(const std::string& path, const std::vector<BenchRow>& rows);
Status write_results_json(const std::string& path, const std::vector<BenchRow>& rows);

// Writes `contents` to `path`; the error names the file. Shared by the plots.
Status write_text_file(const std::string& path, const std::string& contents);

}  // namespace penumbra::bench
