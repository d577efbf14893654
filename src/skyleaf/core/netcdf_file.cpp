#include "skyleaf/core/netcdf_file.h"

#include "skyleaf/core/error.h"

#include <netcdf.h>

#include <cstdio>
#include <filesystem>
#include <random>

namespace skyleaf {

NetcdfFile::NetcdfFile(const std::string& path) : path_(path) {
  std::random_device rd;
  temp_ = path + ".tmp" + std::to_string(rd());
  check(nc_create(temp_.c_str(), NC_NETCDF4 | NC_CLOBBER, &id_), "cannot create");
  open_ = true;
}

NetcdfFile::~NetcdfFile() {
  if (open_) {
    nc_close(id_);
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void NetcdfFile::check(int status, const std::string& what) const {
  if (status != NC_NOERR) throw IoError(path_ + ": " + what + ": " + nc_strerror(status));
}

int NetcdfFile::dimension(const std::string& name, std::size_t length) {
  SKYLEAF_CHECK(length > 0);
  int dim = 0;
  check(nc_def_dim(id_, name.c_str(), length, &dim), "dimension " + name);
  if (dim_length_.size() <= static_cast<std::size_t>(dim)) dim_length_.resize(static_cast<std::size_t>(dim) + 1);
  dim_length_[static_cast<std::size_t>(dim)] = length;
  return dim;
}

int NetcdfFile::variable(const std::string& name, const std::vector<int>& dims,
                         const std::vector<std::pair<std::string, std::string>>& attributes, bool integer) {
  int var = 0;
  check(nc_def_var(id_, name.c_str(), integer ? NC_INT64 : NC_DOUBLE, static_cast<int>(dims.size()), dims.data(), &var),
        "variable " + name);
  for (const auto& [key, value] : attributes)
    check(nc_put_att_text(id_, var, key.c_str(), value.size(), value.c_str()), "attribute " + name + ":" + key);
  if (var_dims_.size() <= static_cast<std::size_t>(var)) var_dims_.resize(static_cast<std::size_t>(var) + 1);
  for (int d : dims) var_dims_[static_cast<std::size_t>(var)].push_back(dim_length_[static_cast<std::size_t>(d)]);
  return var;
}

void NetcdfFile::attribute(const std::string& name, const std::string& value) {
  check(nc_put_att_text(id_, NC_GLOBAL, name.c_str(), value.size(), value.c_str()), "global attribute " + name);
}

void NetcdfFile::end_definitions() { check(nc_enddef(id_), "end of definitions"); }

namespace {

template <typename T, typename Put>
void write_slab(const std::vector<std::size_t>& lengths, std::size_t first, std::size_t rows, Put put) {
  std::vector<std::size_t> start(lengths.size(), 0), count = lengths;
  if (!lengths.empty()) {
    start[0] = first;
    count[0] = rows;
  }
  put(start.data(), count.data());
}

}  // namespace

void NetcdfFile::write_rows(int var, std::size_t first, std::size_t rows, const double* values) {
  write_slab<double>(var_dims_.at(static_cast<std::size_t>(var)), first, rows, [&](const size_t* s, const size_t* c) {
    check(nc_put_vara_double(id_, var, s, c, values), "writing");
  });
}

void NetcdfFile::write_rows(int var, std::size_t first, std::size_t rows, const long long* values) {
  write_slab<long long>(var_dims_.at(static_cast<std::size_t>(var)), first, rows,
                        [&](const size_t* s, const size_t* c) { check(nc_put_vara_longlong(id_, var, s, c, values), "writing"); });
}

void NetcdfFile::commit() {
  check(nc_close(id_), "closing");
  open_ = false;
  std::error_code ec;
  std::filesystem::rename(temp_, path_, ec);
  if (ec) {
    std::filesystem::remove(temp_, ec);
    throw IoError(path_ + ": cannot rename the finished file into place");
  }
}

}  // namespace skyleaf
