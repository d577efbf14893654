#pragma once
/// Scoring one plant: load the mesh, select receivers, build the Embree scene, cast
/// the shadow rays and sum per leaf. What `skyleaf score` runs for each plant.
#include "skyleaf/error_model.h"
#include "skyleaf/leaf_flux.h"
#include "skyleaf/leaf_table.h"
#include "skyleaf/mesh_io.h"
#include "skyleaf/sky_source.h"

#include <optional>
#include <string>
#include <vector>

namespace skyleaf {

struct ScoreOptions {
  MeshLoadOptions load;
  FluxOptions flux;
  /// ECMAScript regular expression a leaf's whole name must match to receive; empty:
  /// every leaf. The others still cast shadows.
  std::string receivers;
  /// The (p, m, n) `--tolerance` chose (error_model.h), reported in the summary.
  std::optional<DiscretizationChoice> choice;
};

struct PhaseSeconds {
  double load = 0.0, bvh = 0.0, trace = 0.0, aggregate = 0.0;
};

struct PlantScore {
  std::string plant_path;
  Mesh mesh;
  MeshLoadReport report;
  std::vector<uint8_t> receiver;  ///< per triangle
  FluxResult flux;
  std::vector<LeafFlux> leaves;
  PhaseSeconds seconds;
  std::string visibility;          ///< the back end's name
  std::size_t receiver_triangles = 0;
};

/// Per-triangle receiver flags from a leaf-name pattern. Throws InputError for an
/// invalid pattern or one that matches no leaf (listing a few leaf names).
std::vector<uint8_t> select_receivers(const Mesh& mesh, const std::string& pattern);

/// Loads and scores one plant under `sky`. Throws InputError for bad input.
PlantScore score_plant(const std::string& path, const SkySource& sky, const ScoreOptions& options,
                       const FluxProgress& progress = {});

}  // namespace skyleaf
