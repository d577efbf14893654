// NetCDF files as skyleaf writes them, read back whole and written again unchanged (the
// way `skyleaf merge` joins the parts of a weather run).
#include "skyleaf/core/error.h"
#include "skyleaf/core/netcdf_file.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <tuple>

namespace skyleaf {
namespace {

TEST(NetcdfFile, ReadBackWholeAndWrittenAgainUnchanged) {
  test::TempDir dir;
  {
    NetcdfFile f(dir / "a.nc");
    const int time = f.dimension("time", 3), leaf = f.dimension("leaf", 2);
    f.attribute("title", "a test");
    const int t = f.variable("time", {time}, {{"units", "s"}});
    const int id = f.variable("leaf_id", {leaf}, {}, true);
    const int flux = f.variable("flux_w", {time, leaf}, {{"units", "W"}, {"long_name", "flux"}});
    f.end_definitions();
    const double tv[] = {0.5, 1.5, 2.5}, fv[] = {1, 2, 3, 4, 5, 6};
    const long long ids[] = {7, -9};
    f.write_rows(t, 0, 3, tv);
    f.write_rows(id, 0, 2, ids);
    f.write_rows(flux, 0, 2, fv);
    f.write_rows(flux, 2, 1, fv + 4);
    f.commit();
  }
  const NetcdfContents a = read_netcdf(dir / "a.nc");
  ASSERT_EQ(a.dimensions.size(), 2u);
  EXPECT_EQ(a.dimensions[0].name, "time");
  EXPECT_EQ(a.dimensions[0].length, 3u);
  EXPECT_EQ(a.attributes, (std::vector<std::pair<std::string, std::string>>{{"title", "a test"}}));
  ASSERT_EQ(a.variables.size(), 3u);
  EXPECT_EQ(a.variables[1].integers, (std::vector<long long>{7, -9}));
  EXPECT_TRUE(a.variables[1].integer);
  EXPECT_EQ(a.variables[2].doubles, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(a.variables[2].dims, (std::vector<int>{0, 1}));
  EXPECT_EQ(a.variables[2].attributes[1], (std::pair<std::string, std::string>{"long_name", "flux"}));

  write_netcdf(dir / "b.nc", a);
  const NetcdfContents b = read_netcdf(dir / "b.nc");
  EXPECT_EQ(b.attributes, a.attributes);
  ASSERT_EQ(b.variables.size(), a.variables.size());
  const auto fields = [](const NetcdfContents::Variable& v) {
    return std::tie(v.name, v.dims, v.integer, v.attributes, v.doubles, v.integers);
  };
  for (std::size_t v = 0; v < a.variables.size(); ++v) EXPECT_TRUE(fields(b.variables[v]) == fields(a.variables[v])) << v;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "nothing left beside the files";
}

TEST(NetcdfFile, ReadingWhatIsNotNetcdfNamesTheFile) {
  test::TempDir dir;
  test::write_file(dir / "x.nc", "not netcdf");
  try {
    read_netcdf(dir / "x.nc");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir / "x.nc" + ": cannot open"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace skyleaf
