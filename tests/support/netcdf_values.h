#pragma once
// Every variable of a NetCDF file as doubles, read with libnetcdf itself, for tests that
// compare two time series files value by value.
#include <gtest/gtest.h>
#include <netcdf.h>

#include <map>
#include <string>
#include <vector>

namespace skyleaf::test {

inline std::map<std::string, std::vector<double>> netcdf_values(const std::string& path) {
  std::map<std::string, std::vector<double>> out;
  int nc = -1;
  if (nc_open(path.c_str(), NC_NOWRITE, &nc) != NC_NOERR) {
    ADD_FAILURE() << "cannot open " << path;
    return out;
  }
  int vars = 0;
  nc_inq_nvars(nc, &vars);
  for (int v = 0; v < vars; ++v) {
    char name[NC_MAX_NAME + 1] = {0};
    int ndims = 0, dims[NC_MAX_VAR_DIMS];
    nc_inq_var(nc, v, name, nullptr, &ndims, dims, nullptr);
    std::size_t n = 1;
    for (int d = 0; d < ndims; ++d) {
      std::size_t len = 0;
      nc_inq_dimlen(nc, dims[d], &len);
      n *= len;
    }
    std::vector<double> values(n);
    EXPECT_EQ(nc_get_var_double(nc, v, values.data()), NC_NOERR) << path << ": " << name;
    out[name] = std::move(values);
  }
  nc_close(nc);
  return out;
}

}  // namespace skyleaf::test
