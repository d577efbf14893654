#pragma once
/// What `--optics` adds to the files of `skyleaf score` (score_output.h): per band the
/// leaves' columns, the PLY's absorbed power per face, and the summary's "optics" and
/// "scattering" blocks. Nothing of it is written without --optics.
#include "skyleaf/score/score.h"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace skyleaf {

/// A band's name as a column prefix: '-' becomes '_' ("far-red" → "far_red").
std::string band_column_prefix(const std::string& band);

/// The leaves table's added header cells, each led by a comma: per band B
/// B_direct_sun_w,B_direct_sky_w,B_direct_ground_w,B_scattered_w,B_scattered_front_w,
/// B_scattered_back_w (the scattered light on the leaf's front and back faces),B_incident_w,
/// B_absorbed_w,B_scattered_error_w, then par_absorbed_umol_s for a band `par`, and
/// red_far_red when both `red` and `far-red` have wavelength ranges.
std::string scatter_leaf_header(const ScatterScore& scatter);

/// The names of those cells, in order (the Python Result's leaf columns).
std::vector<std::string> scatter_leaf_columns(const ScatterScore& scatter);

/// One leaf's values for those columns; red_far_red is NaN when no far-red light reaches
/// the leaf (the table's cell is then empty).
std::vector<double> scatter_leaf_values(const ScatterScore& scatter, const LeafFlux& leaf);

/// The same cells for one leaf row.
std::string scatter_leaf_cells(const ScatterScore& scatter, const LeafFlux& leaf);

/// Per band B, "B_absorbed_w" per triangle (both faces; non-receivers hold 0).
std::vector<std::pair<std::string, std::vector<double>>> scatter_face_properties(const ScatterScore& scatter,
                                                                              const std::vector<uint8_t>& receiver);

/// The ground plane's albedo when the plane takes part in the transport: per band, the
/// optics file's (the sky's broadband albedo is then not what the plane reflects).
nlohmann::ordered_json scatter_ground_albedo(const ScatterScore& scatter);

/// The "scattering" block of the summary (the "optics" block is optics_summary_json).
nlohmann::ordered_json scattering_summary(const ScatterScore& scatter, const ScatterSettings& settings,
                                          std::size_t instanced_copies);

}  // namespace skyleaf
