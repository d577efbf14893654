// Flattening a scene: each distinct mesh is loaded once and copied per instance.
#include "skyleaf/scene/scene.h"

#include "skyleaf/core/error.h"

#include <cmath>
#include <limits>

namespace skyleaf {
namespace {

// cos and sin of an angle in degrees, exact at multiples of 90° (std::cos(π/2) is
// 6e-17, not 0, which would put copies a rounding away from an explicit file's).
void cos_sin_deg(double deg, double& c, double& s) {
  const double quarters = deg / 90.0;
  if (quarters == std::round(quarters) && std::abs(quarters) < 1e15) {
    const long long q = static_cast<long long>(std::round(quarters)) % 4;
    const int k = static_cast<int>(q < 0 ? q + 4 : q);
    const double cs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    c = cs[k][0];
    s = cs[k][1];
    return;
  }
  c = std::cos(deg_to_rad(deg));
  s = std::sin(deg_to_rad(deg));
}

Vec3 rotate_z(const Vec3& p, double c, double s) { return {c * p.x - s * p.y, s * p.x + c * p.y, p.z}; }

// Adds `copies` times the counts of `r` into `sum`, and r's warnings once, named.
void add_report(MeshLoadReport& sum, const MeshLoadReport& r, std::size_t copies, const std::string& path) {
  sum.vertices += copies * r.vertices;
  sum.faces_in_file += copies * r.faces_in_file;
  sum.faces_scored += copies * r.faces_scored;
  sum.triangles += copies * r.triangles;
  sum.polygons_triangulated += copies * r.polygons_triangulated;
  sum.skipped_degenerate += copies * r.skipped_degenerate;
  sum.skipped_zero_area += copies * r.skipped_zero_area;
  sum.skipped_repeated_index += copies * r.skipped_repeated_index;
  sum.skipped_too_few_corners += copies * r.skipped_too_few_corners;
  sum.zero_area_triangles_in_polygons += copies * r.zero_area_triangles_in_polygons;
  sum.faces_straddling_labels += copies * r.faces_straddling_labels;
  sum.leaves += copies * r.leaves;
  sum.closed_leaves += copies * r.closed_leaves;
  sum.closed_leaves_inward += copies * r.closed_leaves_inward;
  sum.non_manifold_edges += copies * r.non_manifold_edges;
  for (const std::string& g : r.groups_split_into_components) sum.groups_split_into_components.push_back(g);
  for (const std::string& w : r.warnings) sum.warnings.push_back(path + ": " + w);
  const std::string source = path_stem(path) + ": " + r.leaf_source;
  sum.leaf_source += (sum.leaf_source.empty() ? "" : "; ") + source;
}

// Appends every instance of `source` to `out`.
void append_copies(LoadedScene& out, const Mesh& source, const SceneMeshEntry& entry,
                   const std::vector<SceneInstance>& instances, uint32_t mesh_index) {
  Mesh& m = out.mesh;
  const std::size_t kMax = std::numeric_limits<uint32_t>::max();
  if (m.positions.size() + instances.size() * source.positions.size() > kMax ||
      m.triangles.size() + instances.size() * source.triangles.size() > kMax)
    throw InputError(entry.where + ": the flattened scene would exceed 2^32 vertices or triangles");
  for (std::size_t i = 0; i < instances.size(); ++i) {
    const uint32_t part = static_cast<uint32_t>(out.layout.parts.size());
    out.layout.parts.push_back({mesh_index, static_cast<uint32_t>(i), entry.role});
    const uint32_t v0 = static_cast<uint32_t>(m.positions.size());
    const uint32_t l0 = static_cast<uint32_t>(m.leaves.size());
    for (const Vec3& p : source.positions) m.positions.push_back(place_point(p, entry.transform, instances[i]));
    for (uint32_t l = 0; l < source.leaves.size(); ++l) {
      Leaf leaf = source.leaves[l];
      leaf.file_id = leaf_output_id(source, l);  // the tables report the file's own id
      leaf.receiver = leaf.receiver && entry.role == SceneRole::kReceiver;
      m.leaves.push_back(std::move(leaf));
      out.layout.leaf_part.push_back(part);
    }
    for (std::size_t t = 0; t < source.triangles.size(); ++t) {
      const auto& tri = source.triangles[t];
      m.triangles.push_back({tri[0] + v0, tri[1] + v0, tri[2] + v0});
      m.triangle_leaf.push_back(source.triangle_leaf[t] + l0);
      m.triangle_source_face.push_back(source.triangle_source_face[t]);
      out.layout.triangle_part.push_back(part);
    }
  }
}

}  // namespace

Vec3 place_point(const Vec3& p, const SceneTransform& t, const SceneInstance& instance) {
  double c = 1.0, s = 0.0;
  cos_sin_deg(t.rotate_z_deg, c, s);
  const Vec3 in_mesh = rotate_z(t.scale * p, c, s) + t.translate_m;
  cos_sin_deg(instance.rotate_z_deg, c, s);
  return rotate_z(in_mesh, c, s) + instance.offset_m;
}

LoadedScene load_scene(const SceneDescription& scene) {
  LoadedScene out;
  out.layout.scene_path = scene.path;
  for (std::size_t k = 0; k < scene.meshes.size(); ++k) {
    const SceneMeshEntry& e = scene.meshes[k];
    const std::vector<SceneInstance> instances =
        e.instances_path.empty() ? std::vector<SceneInstance>{SceneInstance{}} : read_instance_table(e.instances_path);
    SceneMeshInfo info{e.path, e.name, e.role, instances.size(), e.instances_path, {}};
    const Mesh source = load_mesh(e.path, e.load, &info.report);
    append_copies(out, source, e, instances, static_cast<uint32_t>(k));
    add_report(out.report, info.report, instances.size(), e.path);
    out.layout.meshes.push_back(std::move(info));
  }
  return out;
}

LoadedScene load_scene(const std::string& scene_path) { return load_scene(read_scene_file(scene_path)); }

}  // namespace skyleaf
