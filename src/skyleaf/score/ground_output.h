#pragma once
/// What a ground plane writes (docs/ground.md): its summary object, a top view of its
/// irradiance as EXR (values) and PNG (a picture with a colour bar), and a per-cell CSV.
#include "skyleaf/score/ground_score.h"
#include "skyleaf/sky/sky_source.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace skyleaf {

/// The summary's `ground_plane` object: height, extent, cells, mode, albedo, mean
/// irradiance split sun/sky, gap fractions to the sun and the sky, rays, seconds.
nlohmann::ordered_json ground_plane_json(const GroundScore& ground, const SkySource& sky);

/// Per cell, row-major from the grid's corner: ix,iy,x,y (cell centre, m),
/// irradiance_w_m2,sun_w_m2,sky_w_m2,sun_gap_fraction,sky_gap_fraction (empty cell: no
/// sun / no sky to divide by).
std::string ground_csv(const GroundScore& ground, const SkySource& sky);

/// A band's ground albedo as the scattering used it (--optics with the plane taking part).
struct BandAlbedo {
  std::string band;
  double albedo = 0.0;
};

/// Writes OUT/<stem>.ground.exr (channel Y: sun + sky irradiance per cell, north up,
/// with the grid and the albedo used in its header), .ground.png and .ground.csv, each
/// atomically; returns the paths. The header's albedo is skyleafAlbedo (the sky's
/// broadband one), or, given `band_albedo` (the plane scattered with the optics file's),
/// skyleafAlbedo_<B> per band B (band_column_prefix) and skyleafAlbedoSource saying so,
/// with no skyleafAlbedo: the sky's was not used. Throws IoError.
std::vector<std::string> write_ground_outputs(const GroundScore& ground, const SkySource& sky,
                                              const std::string& out_dir, const std::string& stem,
                                              const std::vector<BandAlbedo>& band_albedo = {});

}  // namespace skyleaf
