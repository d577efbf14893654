#include "skyleaf/score/can_plant.h"

#include "skyleaf/caribu/pattern_reader.h"
#include "skyleaf/score/scene_score.h"

#include <chrono>
#include <utility>

namespace skyleaf {

CanPlant read_can_plant(const std::string& path, double unit_to_m) {
  const auto start = std::chrono::steady_clock::now();
  CanScene can = read_can(path, CanReadOptions{unit_to_m});
  CanPlant c;
  c.plant.plant_path = path;
  c.plant.mesh = std::move(can.mesh);
  c.plant.report = std::move(can.report);
  c.triangle_label = std::move(can.triangle_label);
  c.labels = std::move(can.labels);
  c.plant.load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return c;
}

PreparedPlant load_can_plant(const std::string& path, const MeshLoadOptions& load) {
  return std::move(read_can_plant(path, load.unit_to_m).plant);
}

PlantScore score_can_plant(const std::string& path, const SkySource& sky, const ScoreOptions& options,
                           const FluxProgress& progress) {
  PreparedPlant p = load_can_plant(path, options.load);
  const std::vector<uint8_t> receiver = plant_receivers(p, options);
  build_scene(p, options.periodic);
  return trace_plant(p, receiver, sky, options, progress);
}

PeriodicOptions pattern_periodic(const std::string& pattern_path, double unit_to_m) {
  PeriodicOptions o;
  o.plot = pattern_plot_size(read_pattern(pattern_path, unit_to_m));
  return o;
}

}  // namespace skyleaf
