#include "skyleaf/scene/instance_table.h"

#include "skyleaf/core/csv_cell.h"
#include "skyleaf/core/csv_reader.h"
#include "skyleaf/core/error.h"
#include "skyleaf/core/text_file.h"

namespace skyleaf {

std::vector<SceneInstance> parse_instance_table(const std::string& text, const std::string& name) {
  const std::vector<CsvRecord> records = parse_csv(text, name, true);
  if (records.empty()) throw InputError(name + ": empty instance table (expected a header x,y[,z,rot_deg])");
  // Column of x, y, z, rot_deg in the file; −1 when absent.
  const char* const kNames[] = {"x", "y", "z", "rot_deg"};
  int column[4] = {-1, -1, -1, -1};
  for (std::size_t i = 0; i < records[0].cells.size(); ++i) {
    const CsvCell& c = records[0].cells[i];
    const std::string where = csv_cell_where(name, c);
    int k = 0;
    while (k < 4 && c.text != kNames[k]) ++k;
    if (k == 4) throw InputError(where + ": unknown column '" + c.text + "' (known: x,y,z,rot_deg)");
    if (column[k] >= 0) throw InputError(where + ": column '" + c.text + "' twice");
    column[k] = static_cast<int>(i);
  }
  if (column[0] < 0 || column[1] < 0)
    throw InputError(name + ":" + std::to_string(records[0].line) + ": the header needs x and y columns");

  std::vector<SceneInstance> out;
  out.reserve(records.size() - 1);
  for (std::size_t r = 1; r < records.size(); ++r) {
    const CsvRecord& row = records[r];
    if (row.cells.size() != records[0].cells.size())
      throw InputError(name + ":" + std::to_string(row.line) + ": " + std::to_string(row.cells.size()) +
                       " cells, the header has " + std::to_string(records[0].cells.size()));
    double v[4] = {0.0, 0.0, 0.0, 0.0};
    for (int k = 0; k < 4; ++k) {
      if (column[k] < 0) continue;
      const CsvCell& c = row.cells[static_cast<std::size_t>(column[k])];
      v[k] = csv_finite_cell(name, c, kNames[k]);
    }
    out.push_back({Vec3(v[0], v[1], v[2]), v[3], row.line});
  }
  if (out.empty()) throw InputError(name + ": the instance table has a header but no instance");
  return out;
}

std::vector<SceneInstance> read_instance_table(const std::string& path) {
  return parse_instance_table(read_text_file(path, "the instance table"), path);
}

}  // namespace skyleaf
