// Scored PLY output: the layout of mesh_io.h, which OpenMesh, plyfile and trimesh read.
#include "skyleaf/core/atomic_file.h"
#include "skyleaf/core/error.h"
#include "skyleaf/mesh/mesh_io.h"
#include "skyleaf/mesh/mesh_io_internal.h"

#include <cstring>
#include <limits>

namespace skyleaf {
namespace {

bool host_big_endian() {
  const uint16_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b == 0;
}

// Appends the little-endian bytes of a trivially copyable value.
template <typename T>
void put(std::string& out, T value) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  if (host_big_endian())
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

// A header comment must stay on one line.
std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

bool valid_property_name(const std::string& name) {
  if (name.empty() || name == "vertex_indices" || name == "leaf_id") return false;
  for (char c : name)
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') return false;
  return true;
}

}  // namespace

void write_scored_ply(const std::string& path, const Mesh& mesh,
                      const std::vector<std::pair<std::string, std::vector<double>>>& face_properties,
                      bool binary) {
  const std::size_t nt = mesh.triangles.size();
  SKYLEAF_CHECK_MSG(mesh.triangle_leaf.size() == nt, "triangle_leaf has " << mesh.triangle_leaf.size()
                                                                          << " entries for " << nt << " triangles");
  SKYLEAF_CHECK(mesh.positions.size() <= static_cast<std::size_t>(std::numeric_limits<int32_t>::max()));
  for (const auto& [name, values] : face_properties) {
    SKYLEAF_CHECK_MSG(valid_property_name(name), "bad PLY property name '" << name << "'");
    SKYLEAF_CHECK_MSG(values.size() == nt, "property '" << name << "' has " << values.size() << " values for "
                                                        << nt << " triangles");
  }

  std::string out = "ply\n";
  out += binary ? "format binary_little_endian 1.0\n" : "format ascii 1.0\n";
  out += "comment skyleaf scored mesh: ENU metres (x east, y north, z up)\n";
  for (std::size_t i = 0; i < mesh.leaves.size(); ++i)
    out += "comment leaf_name " + std::to_string(i) + " " + one_line(mesh.leaves[i].name) + "\n";
  out += "element vertex " + std::to_string(mesh.positions.size()) + "\n";
  // Double, not float: a plant 10 km from the origin (georeferenced plots) would lose its
  // millimetres in float's 1 mm steps there, and its 1 mm² leaves their area
  // (tests/stability_cli_test.cpp).
  out += "property double x\nproperty double y\nproperty double z\n";
  out += "element face " + std::to_string(nt) + "\n";
  out += "property list uchar int vertex_indices\nproperty int leaf_id\n";
  for (const auto& property : face_properties) out += "property double " + property.first + "\n";
  out += "end_header\n";

  out.reserve(out.size() + 24 * mesh.positions.size() + (17 + 8 * face_properties.size()) * nt);
  for (const Vec3& p : mesh.positions) {
    for (int k = 0; k < 3; ++k) {
      if (binary) {
        put(out, p[k]);
      } else {
        mesh_io::append_number(out, p[k], 17);  // round-trips a double
        out += k < 2 ? ' ' : '\n';
      }
    }
  }
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& c = mesh.triangles[t];
    if (binary) {
      put(out, uint8_t{3});
      for (uint32_t v : c) put(out, static_cast<int32_t>(v));
      put(out, static_cast<int32_t>(mesh.triangle_leaf[t]));
      for (const auto& property : face_properties) put(out, property.second[t]);
    } else {
      out += "3";
      for (uint32_t v : c) {
        out += ' ';
        mesh_io::append_int(out, v);
      }
      out += ' ';
      mesh_io::append_int(out, mesh.triangle_leaf[t]);
      for (const auto& property : face_properties) {
        out += ' ';
        mesh_io::append_number(out, property.second[t], 17);  // round-trips a double
      }
      out += '\n';
    }
  }
  write_text_atomically(path, out);
}

}  // namespace skyleaf
