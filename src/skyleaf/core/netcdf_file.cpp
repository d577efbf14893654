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

namespace {

// A file opened for reading, closed on every path out.
class ReadHandle {
 public:
  explicit ReadHandle(const std::string& path) : path_(path) {
    check(nc_open(path.c_str(), NC_NOWRITE, &id_), "cannot open");
  }
  ~ReadHandle() { nc_close(id_); }
  ReadHandle(const ReadHandle&) = delete;
  ReadHandle& operator=(const ReadHandle&) = delete;
  int id() const { return id_; }
  void check(int status, const std::string& what) const {
    if (status != NC_NOERR) throw InputError(path_ + ": " + what + ": " + nc_strerror(status));
  }
  // The text attributes of `var` (NC_GLOBAL for the file's).
  std::vector<std::pair<std::string, std::string>> attributes(int var, int count) const {
    std::vector<std::pair<std::string, std::string>> out;
    for (int a = 0; a < count; ++a) {
      char name[NC_MAX_NAME + 1] = {0};
      check(nc_inq_attname(id_, var, a, name), "attribute name");
      nc_type type = 0;
      std::size_t length = 0;
      check(nc_inq_att(id_, var, name, &type, &length), std::string("attribute ") + name);
      if (type != NC_CHAR) throw InputError(path_ + ": attribute " + name + " is not text");
      std::string value(length, '\0');
      check(nc_get_att_text(id_, var, name, value.data()), std::string("attribute ") + name);
      out.emplace_back(name, value);
    }
    return out;
  }

 private:
  std::string path_;
  int id_ = -1;
};

}  // namespace

NetcdfContents read_netcdf(const std::string& path) {
  const ReadHandle f(path);
  NetcdfContents c;
  int ndims = 0, nvars = 0, natts = 0, unlimited = 0;
  f.check(nc_inq(f.id(), &ndims, &nvars, &natts, &unlimited), "contents");
  for (int d = 0; d < ndims; ++d) {
    char name[NC_MAX_NAME + 1] = {0};
    std::size_t length = 0;
    f.check(nc_inq_dim(f.id(), d, name, &length), "dimension");
    c.dimensions.push_back({name, length});
  }
  c.attributes = f.attributes(NC_GLOBAL, natts);
  for (int v = 0; v < nvars; ++v) {
    NetcdfContents::Variable var;
    char name[NC_MAX_NAME + 1] = {0};
    nc_type type = 0;
    int dims[NC_MAX_VAR_DIMS], vdims = 0, vatts = 0;
    f.check(nc_inq_var(f.id(), v, name, &type, &vdims, dims, &vatts), "variable");
    var.name = name;
    var.dims.assign(dims, dims + vdims);
    if (type != NC_DOUBLE && type != NC_INT64) throw InputError(path + ": variable " + var.name + " is not double or int64");
    var.integer = type == NC_INT64;
    var.attributes = f.attributes(v, vatts);
    std::size_t n = 1;
    for (int d : var.dims) n *= c.dimensions.at(static_cast<std::size_t>(d)).length;
    if (var.integer) {
      var.integers.resize(n);
      f.check(nc_get_var_longlong(f.id(), v, var.integers.data()), "reading " + var.name);
    } else {
      var.doubles.resize(n);
      f.check(nc_get_var_double(f.id(), v, var.doubles.data()), "reading " + var.name);
    }
    c.variables.push_back(std::move(var));
  }
  return c;
}

void write_netcdf(const std::string& path, const NetcdfContents& c) {
  NetcdfFile f(path);
  std::vector<int> dims;
  for (const NetcdfContents::Dimension& d : c.dimensions) dims.push_back(f.dimension(d.name, d.length));
  for (const auto& [name, value] : c.attributes) f.attribute(name, value);
  std::vector<int> vars;
  for (const NetcdfContents::Variable& v : c.variables) {
    std::vector<int> vdims;
    for (int d : v.dims) vdims.push_back(dims.at(static_cast<std::size_t>(d)));
    vars.push_back(f.variable(v.name, vdims, v.attributes, v.integer));
  }
  f.end_definitions();
  for (std::size_t i = 0; i < c.variables.size(); ++i) {
    const NetcdfContents::Variable& v = c.variables[i];
    const std::size_t rows = v.dims.empty() ? 1 : c.dimensions.at(static_cast<std::size_t>(v.dims[0])).length;
    if (v.integer) f.write_rows(vars[i], 0, rows, v.integers.data());
    else f.write_rows(vars[i], 0, rows, v.doubles.data());
  }
  f.commit();
}

}  // namespace skyleaf
