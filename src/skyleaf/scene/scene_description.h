#pragma once
/// A scene as its file describes it (docs/scene.md): meshes, each with its frame options,
/// a transform, a role and optionally an instance table. Only text: nothing here opens a
/// mesh, so the readers can be fuzzed fast (fuzz/fuzz_scene.cpp).
#include "skyleaf/core/math.h"
#include "skyleaf/mesh/mesh_io.h"

#include <string>
#include <vector>

namespace skyleaf {

/// receiver: scored (and casts shadows); occluder: casts shadows only, never in the tables.
enum class SceneRole { kReceiver, kOccluder };

/// Placement of a mesh, applied to its ENU metres (after up and unit) in this order:
/// uniform scale about the origin, rotation about +z (counter-clockwise seen from above,
/// east toward north), translation.
struct SceneTransform {
  double scale = 1.0;
  double rotate_z_deg = 0.0;
  Vec3 translate_m{0.0};
};

struct SceneMeshEntry {
  std::string path;             ///< the mesh file, resolved against the scene file's folder
  std::string name;             ///< the `mesh` column of the tables; default: the file's stem
  SceneRole role = SceneRole::kReceiver;
  MeshLoadOptions load;         ///< up and unit; north stays 0 (the scene is one frame)
  SceneTransform transform;
  std::string instances_path;   ///< instance table, resolved like `path`; "" = one copy
  std::string where;            ///< "scene.json: meshes[2]" or "scene.csv:4": where errors point
};

struct SceneDescription {
  std::string path;  ///< the scene file
  std::vector<SceneMeshEntry> meshes;
};

/// Parses scene JSON text standing for file `name` (docs/scene.md); relative paths are
/// resolved against `base_dir` (no file is opened). InputError "<name>: <element path>: …"
/// (e.g. `meshes[2].transform.scale`) for a syntax error, an unknown key, a wrong type,
/// a non-finite or singular transform, an unknown role or unit, or no receiver.
SceneDescription parse_scene_json(const std::string& text, const std::string& name, const std::string& base_dir);

/// The same from scene CSV text (one row per mesh; docs/scene.md), errors "<name>:<line>:<column>: …".
SceneDescription parse_scene_csv(const std::string& text, const std::string& name, const std::string& base_dir);

/// Reads a scene file (.json or .csv, any case) and checks that every mesh file and
/// instance table it names exists (InputError naming the entry otherwise).
SceneDescription read_scene_file(const std::string& path);

/// "receiver" / "occluder"; false otherwise.
bool parse_scene_role(const std::string& text, SceneRole& role);

/// Checks the transform of an entry parsed by either reader: finite, with a scale > 0.
/// The three `where_*` name the fields in the error. Throws InputError.
void check_scene_entry(const SceneMeshEntry& entry, const std::string& where_scale, const std::string& where_rotate,
                       const std::string& where_translate);

/// Throws InputError "<name>: …" when no entry is a receiver or there is none.
void check_scene_has_receiver(const SceneDescription& scene, const std::string& name);

/// `path` resolved against `base_dir` (kept as is when absolute or base_dir is empty).
std::string resolve_scene_path(const std::string& base_dir, const std::string& path);

/// The stem of a path ("dir/maize.obj" → "maize").
std::string path_stem(const std::string& path);

}  // namespace skyleaf
