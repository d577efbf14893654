#include "skyleaf/scene/scene_description.h"

#include "skyleaf/core/error.h"

#include <cmath>
#include <filesystem>

namespace skyleaf {

bool parse_scene_role(const std::string& text, SceneRole& role) {
  if (text == "receiver") role = SceneRole::kReceiver;
  else if (text == "occluder") role = SceneRole::kOccluder;
  else return false;
  return true;
}

void check_scene_entry(const SceneMeshEntry& e, const std::string& where_scale, const std::string& where_rotate,
                       const std::string& where_translate) {
  const SceneTransform& t = e.transform;
  // A scale of 0 collapses the mesh to a point; a negative one mirrors it and swaps
  // every leaf's front and back, which a plant file never means.
  if (!std::isfinite(t.scale) || !(t.scale > 0.0))
    throw InputError(where_scale + ": the scale must be a finite number > 0 (got " + std::to_string(t.scale) + ")");
  if (!std::isfinite(t.rotate_z_deg)) throw InputError(where_rotate + ": the rotation must be finite");
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(t.translate_m[i])) throw InputError(where_translate + ": the translation must be finite");
}

void check_scene_has_receiver(const SceneDescription& scene, const std::string& name) {
  if (scene.meshes.empty()) throw InputError(name + ": the scene lists no mesh");
  for (const SceneMeshEntry& e : scene.meshes)
    if (e.role == SceneRole::kReceiver) return;
  throw InputError(name + ": no mesh has the role receiver: nothing would be scored");
}

std::string resolve_scene_path(const std::string& base_dir, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || base_dir.empty()) return path;
  return (std::filesystem::path(base_dir) / p).lexically_normal().string();
}

std::string path_stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace skyleaf
