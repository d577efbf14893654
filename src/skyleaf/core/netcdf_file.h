#pragma once
/// Writing NetCDF-4 files (the only file that sees libnetcdf): dimensions, variables of
/// doubles with text attributes, and slabs written along the first dimension as they
/// are made, so a time series never has to be held whole. The file is written under a
/// temporary name beside its final one and renamed by commit(): a reader never sees a
/// partial file, and an abandoned writer leaves nothing. read_netcdf reads such a file
/// back whole (to join the parts of a run).
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace skyleaf {

class NetcdfFile {
 public:
  /// Creates the temporary file for `path`. IoError naming `path` if it cannot.
  explicit NetcdfFile(const std::string& path);
  ~NetcdfFile();
  NetcdfFile(const NetcdfFile&) = delete;
  NetcdfFile& operator=(const NetcdfFile&) = delete;

  /// Defines a dimension of `length` (> 0); returns its id.
  int dimension(const std::string& name, std::size_t length);
  /// Defines a double (or int64, `integer`) variable over `dims` (ids, slowest first)
  /// with text attributes such as units and long_name; returns its id.
  int variable(const std::string& name, const std::vector<int>& dims,
               const std::vector<std::pair<std::string, std::string>>& attributes, bool integer = false);
  /// A global text attribute.
  void attribute(const std::string& name, const std::string& value);
  /// Ends the definitions; writes follow.
  void end_definitions();
  /// Writes rows [first, first + rows) of variable `var` along its first dimension
  /// (the whole of the others): rows × (product of the other lengths) values.
  void write_rows(int var, std::size_t first, std::size_t rows, const double* values);
  void write_rows(int var, std::size_t first, std::size_t rows, const long long* values);
  /// Closes the file and renames it to its final path.
  void commit();

 private:
  void check(int status, const std::string& what) const;
  std::string path_, temp_;
  int id_ = -1;
  bool open_ = false;
  std::vector<std::vector<std::size_t>> var_dims_;  // dimension lengths per variable id
  std::vector<std::size_t> dim_length_;
};

/// A file of dimensions, text attributes and double or int64 variables (what NetcdfFile
/// writes), held whole.
struct NetcdfContents {
  struct Dimension {
    std::string name;
    std::size_t length = 0;
  };
  struct Variable {
    std::string name;
    std::vector<int> dims;  ///< indices into `dimensions`, slowest first
    bool integer = false;   ///< int64 (values in `integers`), else double (`doubles`)
    std::vector<std::pair<std::string, std::string>> attributes;
    std::vector<double> doubles;
    std::vector<long long> integers;
  };
  std::vector<Dimension> dimensions;
  std::vector<std::pair<std::string, std::string>> attributes;  ///< global
  std::vector<Variable> variables;  ///< in definition order
};

/// Reads every dimension, text attribute and variable of `path`. InputError naming the
/// file if it cannot be opened or holds anything else (groups, other types, attributes
/// that are not text).
NetcdfContents read_netcdf(const std::string& path);

/// Writes `contents` to `path` as NetcdfFile does (definitions in the given order, then
/// the values), renamed into place whole.
void write_netcdf(const std::string& path, const NetcdfContents& contents);

}  // namespace skyleaf
