#pragma once
/// A scene made into one mesh: every entry loaded in its own frame, transformed, and
/// written out once per instance (flattened; docs/scene.md says what that costs), with,
/// for every triangle and leaf, the part (mesh × instance) it came from.
#include "skyleaf/mesh/mesh_io.h"
#include "skyleaf/scene/instance_table.h"
#include "skyleaf/scene/scene_description.h"

#include <cstdint>
#include <string>
#include <vector>

namespace skyleaf {

/// One distinct mesh of the scene as loaded.
struct SceneMeshInfo {
  std::string path, name;
  SceneRole role = SceneRole::kReceiver;
  std::size_t instances = 1;  ///< copies placed (1 without a table)
  std::string instances_path;
  MeshLoadReport report;      ///< of its file, once (not per copy)
};

/// One copy of one mesh in the flattened scene.
struct ScenePart {
  uint32_t mesh = 0;      ///< index into SceneLayout::meshes
  uint32_t instance = 0;  ///< 0-based row of its instance table (0 without one)
  SceneRole role = SceneRole::kReceiver;
};

/// Where the triangles and leaves of the flattened mesh came from.
struct SceneLayout {
  std::string scene_path;
  std::vector<SceneMeshInfo> meshes;
  std::vector<ScenePart> parts;          ///< mesh-major, instances in table order
  std::vector<uint32_t> triangle_part;   ///< per triangle of the flattened mesh
  std::vector<uint32_t> leaf_part;       ///< per leaf of the flattened mesh
};

struct LoadedScene {
  Mesh mesh;            ///< all parts, in part order; each part's triangles in file order
  MeshLoadReport report;  ///< the meshes' reports summed, each counted once per copy
  SceneLayout layout;
};

/// A point of a mesh's ENU frame placed by its transform and then by one instance.
/// Quarter turns are exact (cos and sin of 90° multiples are 0 and ±1), so copies on a
/// grid rotated by them land where an explicit file would put them.
Vec3 place_point(const Vec3& p, const SceneTransform& transform, const SceneInstance& instance);

/// Reads the scene file, its meshes (each with its own up and unit) and instance
/// tables, and flattens them. Leaves keep their file's name and id (the `leaf_id` of the
/// tables) and occluders' leaves are not receivers. InputError naming the file and line
/// for bad input; IoError when a file exists but cannot be read.
LoadedScene load_scene(const std::string& scene_path);

/// load_scene on a description already read (the meshes and tables are opened).
LoadedScene load_scene(const SceneDescription& scene);

}  // namespace skyleaf
