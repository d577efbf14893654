#pragma once
/// A CSV cell as the readers' errors name it ("<file>:<line>:<column>") and the number it
/// spells, refused with that place when it spells none.
#include "skyleaf/core/csv_reader.h"
#include "skyleaf/core/error.h"
#include "skyleaf/core/number_text.h"

#include <cmath>
#include <string>

namespace skyleaf {

/// "<name>:<line>:<column>" of the cell.
inline std::string csv_cell_where(const std::string& name, const CsvCell& c) {
  return name + ":" + std::to_string(c.line) + ":" + std::to_string(c.column);
}

/// The number the whole cell spells (number_text.h); InputError "<where>: <column> '…' is
/// not a number" otherwise.
inline double csv_number_cell(const std::string& name, const CsvCell& c, const std::string& column) {
  double v = 0.0;
  if (!parse_double(c.text, v)) throw InputError(csv_cell_where(name, c) + ": " + column + " '" + c.text + "' is not a number");
  return v;
}

/// The finite number the whole cell spells; InputError "<where>: <column> '…' is not a
/// finite number" otherwise (1e999 and nan included).
inline double csv_finite_cell(const std::string& name, const CsvCell& c, const std::string& column) {
  double v = 0.0;
  if (!parse_double(c.text, v) || !std::isfinite(v))
    throw InputError(csv_cell_where(name, c) + ": " + column + " '" + c.text + "' is not a finite number");
  return v;
}

}  // namespace skyleaf
