#pragma once
// Internal to the mesh I/O files (mesh_io.cpp, obj_reader.cpp, ply_reader.cpp,
// ply_writer.cpp, mesh_leaves.cpp, mesh_io_openmesh.cpp): the file as parsed, before
// triangulation, and the steps between it and a Mesh. Not a public header.
#include "skyleaf/core/number_text.h"
#include "skyleaf/mesh/mesh.h"
#include "skyleaf/mesh/mesh_io.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace skyleaf::mesh_io {

/// A mesh file as read: polygons over file vertices, in file units and file axes.
struct RawMesh {
  std::vector<Vec3> positions;
  /// Face f has corners corners[face_start[f] .. face_start[f + 1]); face_start has
  /// faces + 1 entries.
  std::vector<uint32_t> face_start{0};
  std::vector<uint32_t> corners;
  /// 1-based line of each face (OBJ, ASCII PLY), for messages; empty for binary PLY.
  std::vector<uint32_t> face_line;

  // Leaf labels; each is empty when the file has none.
  std::vector<uint32_t> face_group;   ///< index into group_names
  std::vector<std::string> group_names;
  std::string group_source;           ///< "obj groups" / "obj objects"
  std::vector<int64_t> face_id;       ///< PLY leaf_id / organ_id
  std::string face_id_source;         ///< "ply face leaf_id" / "ply face organ_id"
  std::map<int64_t, std::string> id_names;  ///< from `comment leaf_name <id> <name>`
  std::vector<std::array<uint8_t, 3>> vertex_colour;

  /// Other scalar face properties, filled only when asked for.
  std::vector<std::pair<std::string, std::vector<double>>> extra_face_properties;
  std::vector<std::string> warnings;

  std::size_t face_count() const { return face_start.size() - 1; }
};

/// The whole file; InputError if it does not exist, IoError if it cannot be read.
std::string read_whole_file(const std::string& path);

/// InputError "<path>:<line>: <what>" (or "<path>: <what>" when line is 0).
[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& what);

RawMesh read_obj(const std::string& path, const std::string& text);
RawMesh read_ply(const std::string& path, const std::string& bytes, bool want_extra_properties);

/// Triangles of the scored faces, before leaves are assigned.
struct Triangles {
  std::vector<std::array<uint32_t, 3>> corners;
  std::vector<uint32_t> source_face;
};

/// Assigns leaves to `mesh.triangles` (already filled, with triangle_source_face) from
/// the labels in `raw`; fills mesh.leaves, mesh.triangle_leaf and the leaf fields of
/// `report`. Positions are those of `raw` (any frame: only equality matters).
void assign_leaves(const RawMesh& raw, Mesh& mesh, MeshLoadReport& report);

/// Appends `value` with that many significant digits (%g style, locale-free).
void append_number(std::string& out, double value, int significant_digits);
void append_int(std::string& out, int64_t value);

}  // namespace skyleaf::mesh_io

namespace skyleaf::mesh_io {

/// A mesh as OpenMesh's reader sees it (a PolyMesh, so no face is split or merged): an
/// independent check that files written here are readable by a common library, and of
/// the counts the own readers find.
struct OpenMeshView {
  std::vector<Vec3> positions;
  std::vector<std::vector<uint32_t>> faces;
  std::vector<int> leaf_id;                     ///< PLY face leaf_id (int); empty if absent
  std::vector<std::vector<double>> properties;  ///< per requested double face property; empty if absent
};

/// Reads `path` with OpenMesh (Options::Custom for PLY face properties). IoError if
/// OpenMesh cannot read it.
OpenMeshView read_with_openmesh(const std::string& path, const std::vector<std::string>& double_face_properties);

}  // namespace skyleaf::mesh_io
