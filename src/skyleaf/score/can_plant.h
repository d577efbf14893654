#pragma once
/// A CARIBU .can scene as a plant to score, and a pattern file as its periodic tile
/// (docs/caribu.md): what `skyleaf score scene.can [--pattern FILE]` and the Python
/// package's skyleaf.caribu.read_can() both load, one way.
#include "skyleaf/caribu/can_reader.h"
#include "skyleaf/score/score.h"

#include <cstdint>
#include <string>
#include <vector>

namespace skyleaf {

/// The plant (its scene not yet built) and the file's labels beside it.
struct CanPlant {
  PreparedPlant plant;
  std::vector<uint32_t> triangle_label;  ///< CanScene's: per triangle, its index into `labels`
  std::vector<CanLabel> labels;
};

/// read_can of `path` with coordinates times `unit_to_m`, its mesh and report moved
/// into a PreparedPlant (load_seconds the reading's).
CanPlant read_can_plant(const std::string& path, double unit_to_m);

/// read_can_plant's plant, in `load`'s unit (a .can is z-up: the other options do not apply).
PreparedPlant load_can_plant(const std::string& path, const MeshLoadOptions& load);

/// load_can_plant, plant_receivers, build_scene, trace_plant: score_plant for a .can.
PlantScore score_can_plant(const std::string& path, const SkySource& sky, const ScoreOptions& options,
                           const FluxProgress& progress = {});

/// The periodic tile of a CARIBU pattern file (*.8), its coordinates times `unit_to_m`.
PeriodicOptions pattern_periodic(const std::string& pattern_path, double unit_to_m);

}  // namespace skyleaf
