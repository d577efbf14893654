#include "skyleaf/score/scene_score.h"

#include "skyleaf/core/error.h"
#include "skyleaf/mesh/mesh_instances.h"
#include "skyleaf/scene/instance_selection.h"

#include <chrono>
#include <regex>

namespace skyleaf {

PreparedPlant load_scene_plant(const std::string& scene_path, const ScoreOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  SceneBuildOptions build;
  build.instances = options.instances;
  // --optics writes every copy out too: an instanced copy cannot reflect or transmit
  // (the transport's nodes are the mesh's faces), a written-out one takes part with its
  // own optics (docs/scattering.md, "Instances and periodic tiles").
  build.flatten_all = options.periodic.has_value() || options.scatter.has_value();
  if (!options.receivers.empty()) {
    // A receiver mesh none of whose leaves --receivers selects only shades: instanced.
    build.mesh_receives = [re = receivers_regex(options.receivers)](const Mesh& m) {
      for (const Leaf& leaf : m.leaves)
        if (leaf.receiver && std::regex_match(leaf.name, re)) return true;
      return false;
    };
  }
  LoadedScene loaded = load_scene(scene_path, build);
  PreparedPlant p;
  p.plant_path = scene_path;
  p.mesh = std::move(loaded.mesh);
  p.report = std::move(loaded.report);
  p.instanced = std::move(loaded.instanced);
  p.layout = std::make_shared<const SceneLayout>(std::move(loaded.layout));
  p.load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return p;
}

std::vector<uint8_t> plant_receivers(const PreparedPlant& plant, const ScoreOptions& options) {
  std::vector<uint8_t> receiver = select_receivers(plant.mesh, options.receivers);
  if (!options.instances.empty() && !plant.layout)
    throw InputError("--instances selects copies of a scene: it needs --scene FILE");
  if (plant.layout) select_instances(*plant.layout, options.instances, receiver);
  bool any = false;
  for (uint8_t r : receiver) any |= r != 0;
  if (!any) throw InputError(plant.plant_path + ": no receiver triangle (occluders never receive; see --receivers)");
  return receiver;
}

PlantScore score_scene(const std::string& scene_path, const SkySource& sky, const ScoreOptions& options,
                       const FluxProgress& progress) {
  PreparedPlant p = load_scene_plant(scene_path, options);
  const std::vector<uint8_t> receiver = plant_receivers(p, options);  // before the BVH: fails fast
  // A bad plane fails before the BVH too, under every copy.
  check_ground_plane(p.mesh, bounds_union(mesh_bounds(p.mesh), instanced_bounds(p.instanced)), options, sky);
  build_scene(p, options.periodic);  // a scene can be the tile of a periodic field
  return trace_plant(p, receiver, sky, options, progress);
}

}  // namespace skyleaf
