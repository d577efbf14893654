#include "skyleaf/batch/jobs_file.h"

#include "skyleaf/core/error.h"

#include <algorithm>
#include <filesystem>
#include <map>

namespace skyleaf {
namespace {

std::string where(const std::string& path, const CsvCell& c) {
  return path + ":" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": ";
}

bool is_plain_name(const std::string& s) {
  if (s.empty() || s.size() > 100 || s == "." || s == "..") return false;
  return std::all_of(s.begin(), s.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '.' ||
           ch == '_' || ch == '-';
  });
}

}  // namespace

std::optional<std::size_t> JobsFile::column(const std::string& name) const {
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c].text == name) return c;
  return std::nullopt;
}

const std::string& JobsFile::cell(const JobsRow& row, const std::string& name) const {
  static const std::string empty;
  const std::optional<std::size_t> c = column(name);
  return c ? row.cells[*c].text : empty;
}

std::string JobsFile::resolve_path(const std::string& cell) const {
  const std::filesystem::path p(cell);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (std::filesystem::path(directory) / p).lexically_normal().string();
}

JobsFile read_jobs_file(const std::string& path) {
  JobsFile jobs;
  jobs.path = path;
  jobs.directory = std::filesystem::path(path).parent_path().string();
  if (!std::filesystem::is_regular_file(path)) throw InputError("jobs file '" + path + "' does not exist");
  std::vector<CsvRecord> records = read_csv_file(path, true);
  if (records.empty()) throw InputError(path + ": empty jobs file (expected a header row with a 'plant' column)");
  jobs.columns = std::move(records.front().cells);
  for (std::size_t c = 0; c < jobs.columns.size(); ++c) {
    const CsvCell& h = jobs.columns[c];
    if (h.text.empty()) throw InputError(where(path, h) + "empty column name in the header");
    for (std::size_t d = 0; d < c; ++d)
      if (jobs.columns[d].text == h.text) throw InputError(where(path, h) + "column '" + h.text + "' appears twice");
  }
  if (!jobs.column("plant"))
    throw InputError(path + ":1:1: the header has no 'plant' column (the plant file of each row)");
  const std::optional<std::size_t> id_column = jobs.column("id");
  std::map<std::string, std::size_t> id_line;
  for (std::size_t r = 1; r < records.size(); ++r) {
    CsvRecord& rec = records[r];
    if (rec.cells.size() != jobs.columns.size())
      throw InputError(path + ":" + std::to_string(rec.line) + ":1: " + std::to_string(rec.cells.size()) +
                       " cells, but the header has " + std::to_string(jobs.columns.size()) + " columns");
    JobsRow row;
    row.row = r;
    row.line = rec.line;
    row.id = "row" + std::to_string(r);
    if (id_column && !rec.cells[*id_column].text.empty()) {
      const CsvCell& c = rec.cells[*id_column];
      if (!is_plain_name(c.text))
        throw InputError(where(path, c) + "id '" + c.text +
                         "' must be a plain name of letters, digits, '.', '_' and '-' (it names the row's folder)");
      row.id = c.text;
    }
    const auto [it, fresh] = id_line.emplace(row.id, rec.line);
    if (!fresh)
      throw InputError(path + ":" + std::to_string(rec.line) + ":1: row id '" + row.id + "' is already used on line " +
                       std::to_string(it->second));
    row.cells = std::move(rec.cells);
    jobs.rows.push_back(std::move(row));
  }
  if (jobs.rows.empty()) throw InputError(path + ": no data rows after the header");
  return jobs;
}

std::map<std::string, std::size_t> part_groups(const JobsFile& jobs) {
  std::map<std::string, std::size_t> parts;
  const std::optional<std::size_t> part_column = jobs.column("part-of");
  if (!part_column) return parts;
  std::map<std::string, const JobsRow*> first;  // group → its first part
  std::map<std::string, std::size_t> ids;
  for (const JobsRow& r : jobs.rows) ids[r.id] = r.row;
  for (const JobsRow& r : jobs.rows) {
    const CsvCell& cell = r.cells[*part_column];
    if (cell.text.empty()) continue;
    const std::string at = where(jobs.path, cell);
    if (!is_plain_name(cell.text))
      throw InputError(at + "part-of '" + cell.text +
                       "' must be a plain name of letters, digits, '.', '_' and '-' (it names the merged folder)");
    if (ids.count(cell.text))
      throw InputError(at + "part-of '" + cell.text + "' is the id of row " + std::to_string(ids[cell.text]) +
                       ": name the whole run apart from its parts");
    if (jobs.cell(r, "weather").empty())
      throw InputError(at + "part-of goes with a weather cell: only weather rows are parts of a run");
    const auto [it, fresh] = first.emplace(cell.text, &r);
    ++parts[cell.text];
    if (fresh) continue;
    for (std::size_t c = 0; c < jobs.columns.size(); ++c) {
      const std::string& name = jobs.columns[c].text;
      if (name == "id" || name == "from" || name == "to") continue;
      if (r.cells[c].text != it->second->cells[c].text)
        throw InputError(where(jobs.path, r.cells[c]) + "part of '" + cell.text + "' with " + name + " '" +
                         r.cells[c].text + "', but its part on line " + std::to_string(it->second->line) + " has '" +
                         it->second->cells[c].text + "': the parts of a run differ only in id, from and to");
    }
  }
  return parts;
}

void require_known_columns(const JobsFile& jobs, const std::vector<std::string>& known) {
  for (const CsvCell& c : jobs.columns) {
    if (c.text == "plant" || c.text == "id") continue;
    if (std::find(known.begin(), known.end(), c.text) != known.end()) continue;
    std::string list = "plant, id";
    for (const std::string& k : known) list += ", " + k;
    throw InputError(where(jobs.path, c) + "unknown column '" + c.text + "' (columns are the long flags of 'skyleaf score' without dashes: " + list + ")");
  }
}

}  // namespace skyleaf
