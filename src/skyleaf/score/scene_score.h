#pragma once
/// Scoring a scene (docs/scene.md) as one plant: the scene flattened into a
/// PreparedPlant that remembers where each triangle came from, so that the tables gain
/// `mesh` and `instance` columns.
#include "skyleaf/score/score.h"

#include <string>
#include <vector>

namespace skyleaf {

/// Loads a scene file (load_scene) into a PreparedPlant whose `scene` is set.
PreparedPlant load_scene_plant(const std::string& scene_path);

/// The receivers of a prepared plant or scene: select_receivers by `options.receivers`,
/// then, for a scene, `options.instances` (select_instances). InputError for
/// --instances on a plant that is not a scene.
std::vector<uint8_t> plant_receivers(const PreparedPlant& plant, const ScoreOptions& options);

/// load_scene_plant, plant_receivers, build_scene, trace_plant: what score_plant is for
/// one file.
PlantScore score_scene(const std::string& scene_path, const SkySource& sky, const ScoreOptions& options,
                       const FluxProgress& progress = {});

}  // namespace skyleaf
