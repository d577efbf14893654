// The CSV cell helpers the table readers share (sensor files, instance tables, scene
// and optics files): where a cell is, and the number it spells or the refusal naming it.
#include "skyleaf/core/csv_cell.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace skyleaf;

namespace {

std::string refusal(double (*f)(const std::string&, const CsvCell&, const std::string&), const std::string& text) {
  try {
    f("t.csv", CsvCell{text, 3, 7}, "z");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(CsvCell, WhereIsFileLineColumn) { EXPECT_EQ(csv_cell_where("t.csv", CsvCell{"x", 12, 4}), "t.csv:12:4"); }

TEST(CsvCell, NumberCellTakesAnyNumberTheWholeCellSpells) {
  EXPECT_EQ(csv_number_cell("t.csv", CsvCell{"-2.5e3", 1, 1}, "z"), -2500.0);
  EXPECT_TRUE(std::isinf(csv_number_cell("t.csv", CsvCell{"1e999", 1, 1}, "z")));
  EXPECT_EQ(refusal(&csv_number_cell, "1,5"), "t.csv:3:7: z '1,5' is not a number");
  EXPECT_EQ(refusal(&csv_number_cell, ""), "t.csv:3:7: z '' is not a number");
}

TEST(CsvCell, FiniteCellRefusesInfinityAndNanToo) {
  EXPECT_EQ(csv_finite_cell("t.csv", CsvCell{"+0.125", 1, 1}, "z"), 0.125);
  EXPECT_EQ(csv_finite_cell("t.csv", CsvCell{"-1.7976931348623157e308", 1, 1}, "z"), -1.7976931348623157e308);
  for (const char* bad : {"1e999", "-1e999", "nan", "inf", "x1", "1.5x", ""})
    EXPECT_EQ(refusal(&csv_finite_cell, bad), "t.csv:3:7: z '" + std::string(bad) + "' is not a finite number") << bad;
}

}  // namespace
