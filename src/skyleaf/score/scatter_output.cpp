#include "skyleaf/score/scatter_output.h"

#include "skyleaf/core/csv_format.h"
#include "skyleaf/weather/light_quantity.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace skyleaf {
namespace {

// The index of band `name` with a wavelength range, or -1.
int ranged_band(const OpticsFile& optics, const std::string& name) {
  for (std::size_t b = 0; b < optics.bands.size(); ++b)
    if (optics.bands[b].name == name && optics.bands[b].has_range()) return static_cast<int>(b);
  return -1;
}

double band_mid_nm(const OpticsBand& b) { return 0.5 * (b.nm_min + b.nm_max); }

}  // namespace

std::string band_column_prefix(const std::string& band) {
  std::string p = band;
  for (char& c : p)
    if (c == '-') c = '_';
  return p;
}

std::vector<std::string> scatter_leaf_columns(const ScatterScore& sc) {
  std::vector<std::string> names;
  for (const OpticsBand& b : sc.optics.bands) {
    const std::string p = band_column_prefix(b.name);
    for (const char* c : {"_direct_sun_w", "_direct_sky_w", "_direct_ground_w", "_scattered_w", "_scattered_front_w",
                          "_scattered_back_w", "_incident_w", "_absorbed_w", "_scattered_error_w"})
      names.push_back(p + c);
    if (b.name == "par") names.push_back("par_absorbed_umol_s");
  }
  if (ranged_band(sc.optics, "red") >= 0 && ranged_band(sc.optics, "far-red") >= 0) names.push_back("red_far_red");
  return names;
}

std::vector<double> scatter_leaf_values(const ScatterScore& sc, const LeafFlux& l) {
  std::vector<double> v;
  for (std::size_t b = 0; b < sc.bands.size(); ++b) {
    const LeafScatter& t = sc.bands[b].leaves[l.leaf];
    const double share = sc.shares[b];
    for (double x : {share * l.flux_sun_w, share * l.flux_sky_w, share * l.flux_ground_w, t.scattered_w,
                     t.scattered_front_w, t.scattered_back_w, t.direct_w + t.scattered_w, t.absorbed_w, t.error_w})
      v.push_back(x);
    if (sc.optics.bands[b].name == "par") v.push_back(t.absorbed_w * kMicromolPerJoulePar);
  }
  const int red = ranged_band(sc.optics, "red"), far = ranged_band(sc.optics, "far-red");
  if (red >= 0 && far >= 0) {
    // Photons per band: W · λ / (h c) at the band's centre wavelength; h c cancels.
    const LeafScatter& r = sc.bands[red].leaves[l.leaf];
    const LeafScatter& f = sc.bands[far].leaves[l.leaf];
    const double fr_photons = (f.direct_w + f.scattered_w) * band_mid_nm(sc.optics.bands[far]);
    v.push_back(fr_photons > 0.0 ? (r.direct_w + r.scattered_w) * band_mid_nm(sc.optics.bands[red]) / fr_photons
                                 : std::numeric_limits<double>::quiet_NaN());
  }
  return v;
}

std::string scatter_leaf_header(const ScatterScore& sc) {
  std::ostringstream os;
  for (const std::string& name : scatter_leaf_columns(sc)) os << ',' << name;
  return os.str();
}

std::string scatter_leaf_cells(const ScatterScore& sc, const LeafFlux& l) {
  std::ostringstream os;
  for (double x : scatter_leaf_values(sc, l)) {
    os << ',';
    if (!std::isnan(x)) os << csv_number(x);  // red_far_red without far-red: an empty cell
  }
  return os.str();
}

std::vector<std::pair<std::string, std::vector<double>>> scatter_face_properties(const ScatterScore& sc,
                                                                              const std::vector<uint8_t>& receiver) {
  std::vector<std::pair<std::string, std::vector<double>>> props;
  for (const BandTransport& band : sc.bands) {
    std::vector<double> absorbed(band.triangles.size(), 0.0);
    for (std::size_t t = 0; t < absorbed.size(); ++t)
      if (receiver[t]) absorbed[t] = band.triangles[t].front.absorbed_w + band.triangles[t].back.absorbed_w;
    props.push_back({band_column_prefix(band.band) + "_absorbed_w", std::move(absorbed)});
  }
  return props;
}

nlohmann::ordered_json scatter_ground_albedo(const ScatterScore& sc) {
  nlohmann::ordered_json bands = nlohmann::ordered_json::object();
  for (std::size_t b = 0; b < sc.resolved.bands.size(); ++b) bands[sc.resolved.bands[b].band] = sc.resolved.bands[b].ground_albedo;
  return {{"per_band", bands},
          {"source", "the optics file (--optics), per band: the plane takes part in the scattering with these; the "
                     "sky's albedo is not used"}};
}

nlohmann::ordered_json scattering_summary(const ScatterScore& sc, const ScatterSettings& settings,
                                          std::size_t instanced_copies) {
  using json = nlohmann::ordered_json;
  json bands = json::object();
  for (std::size_t b = 0; b < sc.bands.size(); ++b) {
    const BandTransport& t = sc.bands[b];
    json bounces = json::array();
    for (const BounceShare& s : t.bounces)
      bounces.push_back({{"shot_w", s.shot_w},
                         {"share_of_incident", s.share_of_incident},
                         {"to_triangles_w", s.to_triangles_w},
                         {"to_ground_w", s.to_ground_w},
                         {"to_other_w", s.to_other_w},
                         {"escaped_w", s.escaped_w},
                         {"max_leaf_change", s.max_leaf_change}});
    const EnergyBalance& e = t.energy;
    bands[t.band] = {{"share", sc.shares[b]},
                     {"bounces", bounces},
                     {"energy", {{"incident_w", e.incident_w},
                                 {"absorbed_leaves_w", e.absorbed_leaves_w},
                                 {"absorbed_other_w", e.absorbed_other_w},
                                 {"absorbed_ground_w", e.absorbed_ground_w},
                                 {"ground_unmodelled_w", e.ground_unmodelled_w},
                                 {"escaped_sky_w", e.escaped_sky_w},
                                 {"in_flight_w", e.in_flight_w},
                                 {"balance_error", e.balance_error()}}},
                     {"converged", t.converged},
                     {"residual_rel", t.residual_rel},
                     {"error_estimated", t.error_estimated},
                     {"rays", t.rays},
                     {"seconds", t.seconds}};
  }
  return {{"method", "Lambertian multiple scattering over rays traced once (docs/scattering.md)"},
          {"rays_per_face", settings.rays_per_face},
          {"max_bounces", settings.max_bounces},
          {"tolerance", settings.tolerance},
          {"rays", sc.rays},
          {"trace_seconds", sc.trace_seconds},
          {"ground", sc.ground_grid ? "the --ground-plane grid takes part (its albedo from the optics file); the "
                                      "direct pass carries no ground light"
                                    : "no ground grid: the sky's ground light is direct light, and light scattered "
                                      "down that meets nothing is absorbed by a black ground (ground_unmodelled_w); "
                                      "the optics file's ground albedo is not used"},
          {"instanced_copies", instanced_copies},
          {"instanced_copies_rule", "with --optics a scene's copies are all written out (instanced_copies 0): "
                                    "each reflects and transmits with its own optics; its triangles are not "
                                    "reported unless they receive, and what they absorb is absorbed_other"},
          {"absorbed_leaves_rule", "absorbed_leaves_w: every leaf the mesh marks receiving, reported or not "
                                   "(--receivers narrows the table only); absorbed_other_w: the other triangles "
                                   "and instanced copies"},
          {"direct_split", "each band's direct sun, sky and ground: its share of the direct pass's"},
          {"red_far_red", "photon ratio of the incident (direct + scattered) red and far-red bands, each band's "
                          "watts times its centre wavelength"},
          {"bands", bands}};
}

}  // namespace skyleaf
