#include "skyleaf/scene/scene_description.h"

#include "skyleaf/core/error.h"
#include "skyleaf/core/text_file.h"

#include <algorithm>
#include <filesystem>

namespace skyleaf {

SceneDescription read_scene_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".json" && ext != ".csv")
    throw InputError(path + ": a scene file must end in .json or .csv (docs/scene.md)");
  const std::string text = read_text_file(path, "the scene file");
  const std::string base = fs::path(path).parent_path().string();
  SceneDescription scene = ext == ".json" ? parse_scene_json(text, path, base) : parse_scene_csv(text, path, base);
  // Every file is checked before any mesh is loaded, so a typo in the last row fails fast.
  for (const SceneMeshEntry& e : scene.meshes) {
    if (!fs::is_regular_file(e.path)) throw InputError(e.where + ": the mesh file '" + e.path + "' does not exist");
    if (!e.instances_path.empty() && !fs::is_regular_file(e.instances_path))
      throw InputError(e.where + ": the instance table '" + e.instances_path + "' does not exist");
  }
  return scene;
}

}  // namespace skyleaf
