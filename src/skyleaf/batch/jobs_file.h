#pragma once
/// The jobs file of `skyleaf batch` (docs/batch.md): CSV with a header row, one job per
/// data row. Column `plant` is required; `id` names a row (default "row<N>", N the
/// 1-based data row); every other column is a scoring or sky option, which this file
/// does not interpret (the CLI maps them to its flags). Empty cells mean "not given".
#include "skyleaf/core/csv_reader.h"

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace skyleaf {

struct JobsRow {
  std::size_t row = 0;   ///< 1-based data row (the header is not counted)
  std::size_t line = 0;  ///< 1-based line of the jobs file the row starts on
  std::string id;        ///< the `id` cell or "row<row>"
  std::vector<CsvCell> cells;  ///< one per column, in header order
};

struct JobsFile {
  std::string path;                 ///< as given
  std::string directory;            ///< relative paths in cells are relative to this
  std::vector<CsvCell> columns;     ///< the header cells
  std::vector<JobsRow> rows;

  /// Index of a column, if present.
  std::optional<std::size_t> column(const std::string& name) const;
  /// The cell of `row` in column `name`, "" when the column is absent.
  const std::string& cell(const JobsRow& row, const std::string& name) const;
  /// `cell` relative to the jobs file's directory (absolute paths unchanged), lexically
  /// normalised: the path `skyleaf score` would be given for this row.
  std::string resolve_path(const std::string& cell) const;
};

/// Reads and checks a jobs file. Throws InputError naming file:line:column for CSV
/// syntax errors, an empty or repeated column name, no `plant` column, a row with more
/// or fewer cells than the header, an id that is not a plain name ([A-Za-z0-9._-], not
/// "." or "..", at most 100 characters) and ids used twice. No data row is an error too.
JobsFile read_jobs_file(const std::string& path);

/// The whole runs that rows are parts of (column `part-of`, docs/batch.md) and how many
/// rows each has. Throws InputError naming file:line:column for a part-of that is not a
/// plain name or is the id of a row, a part without a `weather` cell, and parts of one
/// run whose cells differ other than in `id`, `from` and `to` (parts are windows of
/// one run: same plant, weather and settings).
std::map<std::string, std::size_t> part_groups(const JobsFile& jobs);

/// Throws InputError "<file>:1:<column>: unknown column 'x' …" for the first column
/// not in `known` (`plant`, `id` are always known), listing what is.
void require_known_columns(const JobsFile& jobs, const std::vector<std::string>& known);

}  // namespace skyleaf
