// OpenMesh, used only as an independent reader to cross-check the mesh files skyleaf
// reads and writes. Its own readers are not used to load plants: they drop faces with
// repeated indices and non-manifold faces without a word, which would leave faces
// unscored and unreported.

// OpenMesh's default-constructed vectors (uninitialised by design) trip GCC's
// -Wmaybe-uninitialized when its property code is inlined into the standard library's;
// the pragma must precede every include to cover those locations.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include "skyleaf/core/error.h"
#include "skyleaf/mesh/mesh_io_internal.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

namespace skyleaf::mesh_io {
namespace {

// OpenMesh reports what it skips on its own streams; the library must not print.
class QuietOpenMesh {
 public:
  QuietOpenMesh() {
    for (std::size_t i = 0; i < 3; ++i) {
      was_enabled_[i] = stream(i).is_enabled();
      stream(i).disable();
    }
  }
  ~QuietOpenMesh() {
    for (std::size_t i = 0; i < 3; ++i)
      if (was_enabled_[i]) stream(i).enable();
  }
  QuietOpenMesh(const QuietOpenMesh&) = delete;
  QuietOpenMesh& operator=(const QuietOpenMesh&) = delete;

 private:
  static OpenMesh::mostream& stream(std::size_t i) { return i == 0 ? omlog() : (i == 1 ? omout() : omerr()); }
  bool was_enabled_[3] = {};
};

}  // namespace

OpenMeshView read_with_openmesh(const std::string& path, const std::vector<std::string>& double_face_properties) {
  using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<>;
  PolyMesh mesh;
  OpenMesh::IO::Options options = OpenMesh::IO::Options::Custom;
  {
    const QuietOpenMesh quiet;
    if (!OpenMesh::IO::read_mesh(mesh, path, options)) throw IoError("OpenMesh cannot read '" + path + "'");
  }

  OpenMeshView view;
  view.positions.reserve(mesh.n_vertices());
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    view.positions.emplace_back(p[0], p[1], p[2]);
  }
  for (const auto f : mesh.faces()) {
    std::vector<uint32_t> corners;
    for (const auto v : mesh.fv_range(f)) corners.push_back(static_cast<uint32_t>(v.idx()));
    view.faces.push_back(std::move(corners));
  }
  // A custom property is found only under its exact C++ type: int for PLY int, double
  // for PLY double.
  OpenMesh::FPropHandleT<int> leaf;
  if (mesh.get_property_handle(leaf, "leaf_id"))
    for (const auto f : mesh.faces()) view.leaf_id.push_back(mesh.property(leaf, f));
  for (const std::string& name : double_face_properties) {
    std::vector<double> values;
    OpenMesh::FPropHandleT<double> handle;
    if (mesh.get_property_handle(handle, name))
      for (const auto f : mesh.faces()) values.push_back(mesh.property(handle, f));
    view.properties.push_back(std::move(values));
  }
  return view;
}

}  // namespace skyleaf::mesh_io
