#pragma once
/// The tables of a batch output folder (docs/batch.md) and joining several of them
/// (`skyleaf merge`): OUT/leaves.csv (one line per leaf of every complete row, rows in
/// jobs-file order, columns `row,row_id` then those of the per-row leaves CSV, energy_j
/// always present and empty where a row has none), OUT/failures.csv
/// (`row_id,plant,reason`) and OUT/batch.json (counts and every row's status).
#include "skyleaf/batch/batch.h"

#include <cstddef>
#include <string>
#include <vector>

namespace skyleaf {

/// The header line of OUT/leaves.csv, with its line break.
std::string batch_leaves_header();

/// The data lines of one row's `<stem>.leaves.csv` at `path`, each prefixed with
/// `row,id`. Throws InputError naming the file if it is not a leaves table.
std::string batch_leaves_lines(std::size_t row, const std::string& id, const std::string& path);

/// failures.csv of the failed rows among `rows`, in the given order (header only if none).
std::string failures_csv(const std::vector<RowOutcome>& rows);

/// batch.json of a run.
std::string batch_json(const BatchReport& report, const BatchOptions& options);

struct MergeReport {
  std::size_t inputs = 0;
  std::size_t rows = 0;      ///< distinct rows in the merge
  std::size_t complete = 0;  ///< rows with leaves
  std::size_t failed = 0;
  std::size_t leaves = 0;    ///< lines of MERGED/leaves.csv
  std::vector<std::string> runs_merged;      ///< weather runs joined from their parts
  std::vector<std::string> runs_incomplete;  ///< "id: k of n parts complete", not written
};

/// Joins batch (or shard) output folders into out_dir: leaves.csv and failures.csv with
/// rows sorted by `row`, and a batch.json listing every row. Each weather run whose
/// parts (rows with part_of) are all complete is joined into out_dir/rows/<run>/
/// (merge_weather.h); a run with a part missing or failed is listed, not written. A row present in several
/// inputs must be identical in all of them. Throws InputError naming the folder for a
/// folder without a finished batch (no batch.json), different leaves headers, a row
/// that differs between inputs, or one id given to two rows; IoError on write failure.
MergeReport merge_batch_outputs(const std::vector<std::string>& inputs, const std::string& out_dir);

}  // namespace skyleaf
