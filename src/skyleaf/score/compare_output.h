#pragma once
/// The files of `skyleaf compare` for one plant, each written atomically:
/// OUT/<stem>.compare.csv (one row per leaf), OUT/<stem>.compare.json (per-baseline
/// statistics), OUT/<stem>.compare.png (reference-vs-baseline scatter; or .svg, .pdf) and
/// OUT/<stem>.compare.ply (the mesh with per-leaf relative differences per face).
#include "skyleaf/score/compare.h"
#include "skyleaf/report/canvas.h"
#include "skyleaf/sky/sky_source.h"

#include <string>
#include <utility>
#include <vector>

namespace skyleaf {

/// The leaf table. Comment lines name the plant, the basis, each baseline's label and
/// the units; then the columns leaf_id,name,area_m2,reference_flux_w,
/// reference_irradiance_w_m2,reference_rank and, per baseline key K (BaselineSpec::key),
/// K_flux_w,K_irradiance_w_m2,K_relative_difference,K_rank. A relative difference the
/// reference leaves undefined (reference flux 0) is an empty cell. Ranks: 1 = best lit
/// by irradiance, ties share the average rank.
std::string compare_csv(const PlantComparison& comparison, const SkySource& sky);

/// The statistics (JSON text): inputs, basis, the reference sky's budget and summary,
/// the definitions used, and per baseline its label, lights and LeafComparisonStats
/// plus the leaves it mis-scores most. Undefined statistics are JSON null.
std::string compare_json(const PlantComparison& comparison, const SkySource& sky, const CompareOptions& options);

/// The scatter: per-leaf irradiance under the reference (x) against each baseline (y),
/// one colour per baseline, with the 1:1 line; both axes logarithmic when the leaves'
/// positive irradiances span more than two decades (zeros are then skipped and counted
/// on the chart).
Canvas compare_plot(const PlantComparison& comparison, const SkySource& sky);

/// Per-face properties for the PLY, one value per triangle: receiver (1/0),
/// reference_flux_w (the triangle's), then per baseline key K: K_flux_w (the
/// triangle's) and K_relative_difference (its leaf's; 0 where undefined), and
/// relative_defined (1 where the leaf's relative difference is defined).
std::vector<std::pair<std::string, std::vector<double>>> compare_face_properties(const PlantComparison& comparison);

/// Writes the four files into `out_dir` (created if missing); returns their paths.
/// Throws IoError.
std::vector<std::string> write_compare_outputs(const PlantComparison& comparison, const SkySource& sky,
                                               const CompareOptions& options, const std::string& out_dir,
                                               const std::string& stem,
                                               PictureFormat picture_format = PictureFormat::kPng);

}  // namespace skyleaf
