// The jobs file of `skyleaf batch`: CSV cells, ids, relative paths, and errors that name
// file:line:column.
#include "skyleaf/batch/jobs_file.h"

#include "skyleaf/core/error.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <fstream>

namespace skyleaf {
namespace {

std::string write(const test::TempDir& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name, std::ios::binary) << text;
  return dir / name;
}

// The message of the InputError `f` throws ("" if it throws none).
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvReader, QuotesCommasLineBreaksAndCrlf) {
  const std::vector<CsvRecord> r =
      parse_csv("a,b,c\r\n\"x,1\", \"say \"\"hi\"\"\" ,\"two\nlines\"\r\n\n# note\n  p  ,,q\n", "t.csv", true);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[1].cells[0].text, "x,1");
  EXPECT_EQ(r[1].cells[1].text, "say \"hi\"");
  EXPECT_EQ(r[1].cells[2].text, "two\nlines");
  EXPECT_EQ(r[2].line, 6u) << "the quoted line break and the empty and comment lines count";
  EXPECT_EQ(r[2].cells[0].text, "p");
  EXPECT_EQ(r[2].cells[1].text, "");
  EXPECT_EQ(r[2].cells[2].column, 8u);
}

TEST(CsvReader, SkipsAByteOrderMark) {
  const std::vector<CsvRecord> r = parse_csv("\xEF\xBB\xBFplant,id\r\nx,y\r\n", "t.csv", false);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].cells[0].text, "plant");
  EXPECT_EQ(r[0].cells[0].column, 1u);
  EXPECT_EQ(r[1].cells[1].text, "y");
}

TEST(CsvReader, ErrorsNameLineAndColumn) {
  EXPECT_EQ(error_of([] { parse_csv("a,b\n1,\"open\n", "t.csv", false); }),
            "t.csv:2:3: a quoted cell is never closed (missing \")");
  EXPECT_NE(error_of([] { parse_csv("a,b\n1,x\"y\n", "t.csv", false); }).find("t.csv:2:4:"), std::string::npos);
  EXPECT_NE(error_of([] { parse_csv("a,b\n\"q\"z,1\n", "t.csv", false); }).find("t.csv:2:4:"), std::string::npos);
}

TEST(JobsFile, IdsCellsAndPathsRelativeToTheFile) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "jobs");
  const std::string path = write(dir, "jobs/jobs.csv",
                                 "plant,sky,id,lights\n"
                                 "../plants/a.obj,skies/s1,,16\n"
                                 "/abs/b.ply,,north,\n");
  const JobsFile jobs = read_jobs_file(path);
  ASSERT_EQ(jobs.rows.size(), 2u);
  EXPECT_EQ(jobs.rows[0].id, "row1");
  EXPECT_EQ(jobs.rows[1].id, "north");
  EXPECT_EQ(jobs.rows[1].row, 2u);
  EXPECT_EQ(jobs.rows[1].line, 3u);
  EXPECT_EQ(jobs.cell(jobs.rows[0], "lights"), "16");
  EXPECT_EQ(jobs.cell(jobs.rows[0], "absent"), "");
  EXPECT_EQ(jobs.resolve_path(jobs.cell(jobs.rows[0], "plant")), (dir.path() / "plants/a.obj").string());
  EXPECT_EQ(jobs.resolve_path(jobs.cell(jobs.rows[0], "sky")), (dir.path() / "jobs/skies/s1").string());
  EXPECT_EQ(jobs.resolve_path(jobs.cell(jobs.rows[1], "plant")), "/abs/b.ply");
}

TEST(JobsFile, StructuralErrorsNameTheCell) {
  test::TempDir dir;
  auto err = [&](const std::string& text) {
    const std::string p = write(dir, "j.csv", text);
    return error_of([&] { read_jobs_file(p); });
  };
  const std::string j = dir / "j.csv";
  EXPECT_EQ(err("sky,lights\nx,1\n"), j + ":1:1: the header has no 'plant' column (the plant file of each row)");
  EXPECT_EQ(err("plant,lights,lights\nx,1,2\n"), j + ":1:14: column 'lights' appears twice");
  EXPECT_EQ(err("plant,,lights\nx,1,2\n"), j + ":1:7: empty column name in the header");
  EXPECT_EQ(err("plant,lights\nx,1\ny\n"), j + ":3:1: 1 cells, but the header has 2 columns");
  EXPECT_EQ(err("plant,id\nx,a/b\n"),
            j + ":2:3: id 'a/b' must be a plain name of letters, digits, '.', '_' and '-' (it names the row's folder)");
  EXPECT_EQ(err("plant,id\nx,..\n").substr(0, j.size() + 5), j + ":2:3:");
  EXPECT_EQ(err("plant,id\nx,row2\ny,\n"), j + ":3:1: row id 'row2' is already used on line 2");
  EXPECT_EQ(err("plant\n"), j + ": no data rows after the header");
  EXPECT_EQ(err(""), j + ": empty jobs file (expected a header row with a 'plant' column)");
  EXPECT_EQ(error_of([&] { read_jobs_file(dir / "none.csv"); }), "jobs file '" + (dir / "none.csv") + "' does not exist");
}

TEST(JobsFile, UnknownColumnNamesItsPlace) {
  test::TempDir dir;
  const JobsFile jobs = read_jobs_file(write(dir, "j.csv", "plant,lights,colour\nx,16,red\n"));
  EXPECT_NO_THROW(require_known_columns(jobs, {"lights", "colour"}));
  const std::string e = error_of([&] { require_known_columns(jobs, {"lights", "sky"}); });
  EXPECT_EQ(e.substr(0, e.find('(')), (dir / "j.csv") + ":1:14: unknown column 'colour' ");
}

}  // namespace
}  // namespace skyleaf

namespace skyleaf {
namespace {

TEST(JobsFile, PartGroupsCountTheirRowsAndRefuseWhatIsNotAWindowOfOneRun) {
  test::TempDir dir;
  const std::string header = "id,plant,weather,from,to,lights,part-of\n";
  const std::string a = "a,p.obj,w.epw,1979-06-01T00:00Z,1979-06-02T00:00Z,16,june\n";
  const std::string b = "b,p.obj,w.epw,1979-06-02T00:00Z,1979-06-03T00:00Z,16,june\n";
  const JobsFile ok = read_jobs_file(write(dir, "ok.csv", header + a + b + "c,p.obj,w.epw,,,16,\n"));
  EXPECT_EQ(part_groups(ok), (std::map<std::string, std::size_t>{{"june", 2}}));
  EXPECT_TRUE(part_groups(read_jobs_file(write(dir, "none.csv", "plant\np.obj\n"))).empty());

  const auto error = [&](const std::string& name, const std::string& rows) {
    return error_of([&] { part_groups(read_jobs_file(write(dir, name, header + rows))); });
  };
  EXPECT_NE(error("lights.csv", a + "b,p.obj,w.epw,1979-06-02T00:00Z,1979-06-03T00:00Z,64,june\n")
                .find("lights.csv:3:51: part of 'june' with lights '64', but its part on line 2 has '16'"),
            std::string::npos);
  EXPECT_NE(error("id.csv", a + "june,p.obj,w.epw,,,16,\n").find("id.csv:2:54: part-of 'june' is the id of row 2"),
            std::string::npos);
  EXPECT_NE(error("name.csv", "a,p.obj,w.epw,,,16,a/b\n").find("name.csv:2:20: part-of 'a/b' must be a plain name"),
            std::string::npos);
  EXPECT_NE(error("sky.csv", "a,p.obj,,,,16,june\n").find("sky.csv:2:15: part-of goes with a weather cell"),
            std::string::npos);
}

}  // namespace
}  // namespace skyleaf
