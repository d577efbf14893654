#include "skyleaf/core/csv_reader.h"

#include "skyleaf/core/error.h"
#include "skyleaf/core/utf8_text.h"

#include <fstream>
#include <sstream>

namespace skyleaf {
namespace {

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

}  // namespace

std::vector<CsvRecord> parse_csv(const std::string& text, const std::string& name, bool skip_comments) {
  std::vector<CsvRecord> records;
  std::size_t i = 0, line = 1, line_start = 0;
  const std::size_t n = text.size();
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) i = line_start = 3;  // a UTF-8 byte order mark (spreadsheets write one)
  auto where = [&](std::size_t l, std::size_t col) { return name + ":" + std::to_string(l) + ":" + std::to_string(col) + ": "; };
  while (i < n) {
    // At the start of a line: skip empty and comment lines.
    const bool empty_line = text[i] == '\n' || (text[i] == '\r' && i + 1 < n && text[i + 1] == '\n');
    if (empty_line || (skip_comments && text[i] == '#')) {
      while (i < n && text[i] != '\n') ++i;
      if (i < n) ++i;
      ++line;
      line_start = i;
      continue;
    }
    CsvRecord record;
    record.line = line;
    bool end_of_record = false;
    while (!end_of_record) {
      CsvCell cell;
      cell.line = line;
      cell.column = i - line_start + 1;
      std::string raw;
      // Leading blanks before an opening quote belong to no cell.
      std::size_t j = i;
      while (j < n && (text[j] == ' ' || text[j] == '\t')) ++j;
      if (j < n && text[j] == '"') {
        const std::size_t open_line = line, open_column = j - line_start + 1;
        i = j + 1;
        bool closed = false;
        while (i < n) {
          if (text[i] == '"') {
            if (i + 1 < n && text[i + 1] == '"') {
              cell.text += '"';
              i += 2;
              continue;
            }
            ++i;
            closed = true;
            break;
          }
          if (text[i] == '\n') {
            ++line;
            line_start = i + 1;
          }
          cell.text += text[i++];
        }
        if (!closed) throw InputError(where(open_line, open_column) + "a quoted cell is never closed (missing \")");
        while (i < n && (text[i] == ' ' || text[i] == '\t')) ++i;
        if (i < n && text[i] != ',' && text[i] != '\n' && !(text[i] == '\r' && i + 1 < n && text[i + 1] == '\n') &&
            text[i] != '\r')
          throw InputError(where(line, i - line_start + 1) + "text after a closing quote (a quote inside a quoted cell is written \"\")");
      } else {
        while (i < n && text[i] != ',' && text[i] != '\n') {
          if (text[i] == '"')
            throw InputError(where(line, i - line_start + 1) + "a quote inside an unquoted cell (quote the whole cell)");
          raw += text[i++];
        }
        if (!raw.empty() && raw.back() == '\r') raw.pop_back();
        cell.text = trim(raw);
      }
      if (i < n && text[i] == '\r') ++i;
      if (i >= n || text[i] == '\n') {
        end_of_record = true;
        if (i < n) {
          ++i;
          ++line;
          line_start = i;
        }
      } else {
        ++i;  // the comma
      }
      check_utf8(cell.text, name + ":" + std::to_string(cell.line) + ":" + std::to_string(cell.column), "the cell");
      record.cells.push_back(std::move(cell));
    }
    records.push_back(std::move(record));
  }
  return records;
}

std::vector<CsvRecord> read_csv_file(const std::string& path, bool skip_comments) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_csv(text.str(), path, skip_comments);
}

}  // namespace skyleaf
