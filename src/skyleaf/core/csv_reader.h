#pragma once
/// Reading CSV text (RFC 4180): records of cells separated by commas, cells optionally
/// quoted ("" inside quotes is one quote, and quotes may hold commas and line breaks),
/// LF or CRLF line ends, an optional UTF-8 byte order mark. The reader keeps where each
/// cell started so that errors can name file:line:column.
#include <cstddef>
#include <string>
#include <vector>

namespace skyleaf {

struct CsvCell {
  std::string text;        ///< unquoted; unquoted cells are trimmed of spaces and tabs
  std::size_t line = 0;    ///< 1-based line the cell starts on
  std::size_t column = 0;  ///< 1-based byte column the cell starts at
};

struct CsvRecord {
  std::vector<CsvCell> cells;
  std::size_t line = 0;  ///< 1-based line the record starts on
};

/// Splits `text` into records. Empty lines are skipped; with `skip_comments`, so are
/// lines whose first character is '#'. Throws InputError "<name>:<line>:<column>: …"
/// for an unterminated quote or text after a closing quote.
std::vector<CsvRecord> parse_csv(const std::string& text, const std::string& name, bool skip_comments);

/// Reads the file at `path` and parses it (InputError if it cannot be opened).
std::vector<CsvRecord> read_csv_file(const std::string& path, bool skip_comments);

}  // namespace skyleaf
