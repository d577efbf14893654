// Names that reach the JSON summaries must be UTF-8 (utf8_text.h); the CSV reader
// refuses a cell that is not, naming file, line and column. The mesh and EPW readers'
// checks are tested beside them (mesh_io_faults_test.cpp, epw_reader_test.cpp).
#include "skyleaf/core/csv_reader.h"
#include "skyleaf/core/error.h"
#include "skyleaf/core/utf8_text.h"

#include <gtest/gtest.h>

#include <string>

namespace skyleaf {
namespace {

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Utf8Text, AcceptsUtf8AndRefusesBrokenSequences) {
  EXPECT_NO_THROW(check_utf8("", "f", "name"));
  EXPECT_NO_THROW(check_utf8("leaf 3 \xC3\xA9t\xC3\xA9 \xE2\x80\x94 \xF0\x9F\x8C\xBF", "f", "name"));  // é, —, 🌿
  EXPECT_EQ(error_of([] { check_utf8("ab\xFF", "f:3", "the name"); }),
            "f:3: the name is not UTF-8 text (byte 0xFF at byte 3); save the file as UTF-8");
  // Latin-1 é, a truncated 3-byte sequence, an overlong '/', a UTF-16 surrogate.
  for (const char* bad : {"caf\xE9", "\xE2\x80", "\xC0\xAF", "\xED\xA0\x80"})
    EXPECT_NE(error_of([&] { check_utf8(bad, "f", "name"); }).find("is not UTF-8 text"), std::string::npos) << bad;
}

TEST(Utf8Text, CsvCellsNameFileLineAndColumn) {
  EXPECT_EQ(error_of([] { parse_csv("name,x\n\"ok\",1\nle\xFF" "af,2\n", "s.csv", false); }),
            "s.csv:3:1: the cell is not UTF-8 text (byte 0xFF at byte 3); save the file as UTF-8");
}

}  // namespace
}  // namespace skyleaf
