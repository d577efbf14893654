#include "skyleaf/score/score_output.h"

#include "skyleaf/core/atomic_file.h"
#include "skyleaf/core/csv_format.h"
#include "skyleaf/core/error.h"
#include "skyleaf/core/peak_memory.h"
#include "skyleaf/score/fisheye_output.h"
#include "skyleaf/score/ground_output.h"
#include "skyleaf/score/periodic_summary.h"
#include "skyleaf/score/scatter_output.h"
#include "skyleaf/scatter/optics_summary.h"
#include "skyleaf/score/scene_columns.h"
#include "skyleaf/sky/sky_summary.h"

#include <nlohmann/json.hpp>
#include <tbb/parallel_invoke.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace skyleaf {
namespace {

// The --fisheye views in the summary; their files are named from the outputs' stem.
nlohmann::ordered_json fisheye_summary(const std::vector<SensorFisheye>& views, const std::string& stem) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const SensorFisheye& f : views) {
    nlohmann::ordered_json rings = nlohmann::ordered_json::array();
    for (const RingGap& g : f.view.rings) rings.push_back(g.gap_fraction);
    list.push_back({{"sensor", f.sensor},
                    {"exr", fisheye_image_name(stem, f, "exr")},
                    {"png", fisheye_image_name(stem, f, "png")},
                    {"size_px", f.view.gap.width},
                    {"rays", f.view.rays},
                    {"lai2200_ring_gap_fractions", rings}});
    if (std::isfinite(f.effective_lai)) list.back()["lai2200_effective_lai"] = f.effective_lai;
    else list.back()["lai2200_effective_lai"] = "infinite: a ring sees no gap";
  }
  return {{"table", fisheye_table_name(stem)},
          {"projection", "angular fisheye looking up: zenith at the centre, radius proportional to the zenith angle, "
                         "north up, east left"},
          {"views", list}};
}

// The scene's meshes in the summary: each file's faces once, its copies, and how they
// were built (written out to receive, or instanced).
nlohmann::ordered_json scene_summary(const SceneLayout& layout, const PlantScore& s) {
  nlohmann::ordered_json meshes = nlohmann::ordered_json::array();
  for (const SceneMeshInfo& m : layout.meshes)
    meshes.push_back({{"path", m.path},
                      {"name", m.name},
                      {"role", m.role == SceneRole::kReceiver ? "receiver" : "occluder"},
                      {"instances", m.instances},
                      {"flattened_copies", m.flattened},
                      {"instance_table", m.instances_path},
                      {"faces_in_file", m.report.faces_in_file},
                      {"faces_scored", m.report.faces_scored},
                      {"faces_skipped", m.report.skipped_degenerate},
                      {"triangles_per_copy", m.report.triangles}});
  std::size_t flattened = 0;
  for (const ScenePart& p : layout.parts) flattened += p.flattened;
  return {{"file", layout.scene_path},
          {"parts", layout.parts.size()},
          {"meshes", meshes},
          {"distinct_meshes", layout.meshes.size()},
          {"flattened_copies", flattened},
          {"instanced_copies", s.instanced_copies},
          {"instanced_triangles", s.instanced_triangles},
          {"instanced_prototypes", layout.prototypes},
          {"build", "receiving copies written out, every other copy an Embree instance of its mesh (docs/scene.md)"}};
}

}  // namespace

std::vector<std::pair<std::string, std::vector<double>>> face_properties(const PlantScore& s) {
  const std::size_t n = s.mesh.triangle_count();
  std::vector<double> flux(n), irr(n), lit(n), sun(n), sky(n), ground(n), front(n), back(n), rec(n);
  for (std::size_t t = 0; t < n; ++t) {
    const TriangleFlux& f = s.flux.triangles[t];
    const double area = triangle_area(s.mesh, t);
    flux[t] = f.total_w();
    irr[t] = area > 0.0 ? f.total_w() / area : 0.0;
    lit[t] = s.flux.sun_excitance_w_m2 > 0.0 ? std::min(1.0, f.sun_seen_w_m2 / s.flux.sun_excitance_w_m2) : 0.0;
    sun[t] = f.sun_w;
    sky[t] = f.sky_w;
    ground[t] = f.ground_w;
    front[t] = f.front_w;
    back[t] = f.back_w;
    rec[t] = s.receiver[t];
  }
  std::vector<std::pair<std::string, std::vector<double>>> props = {
      {"flux_w", flux},       {"irradiance_w_m2", irr}, {"sunlit_fraction", lit},
      {"flux_sun_w", sun},    {"flux_sky_w", sky},      {"flux_ground_w", ground},
      {"flux_front_w", front}, {"flux_back_w", back},   {"receiver", rec}};
  if (s.layout) {  // a scene: which mesh (index into the summary's scene.meshes) and copy
    std::vector<double> mesh(n), instance(n);
    for (std::size_t t = 0; t < n; ++t) {
      const ScenePart& part = s.layout->parts[s.layout->triangle_part[t]];
      mesh[t] = part.mesh;
      instance[t] = part.instance;
    }
    props.push_back({"scene_mesh", mesh});
    props.push_back({"instance", instance});
  }
  if (s.scatter)
    for (auto& p : scatter_face_properties(*s.scatter, s.receiver)) props.push_back(std::move(p));
  return props;
}

std::string leaves_csv(const PlantScore& s, const SkySource& sky) {
  std::string os = "# skyleaf leaves of " + s.plant_path + "\n";
  if (sky.relative)
    os += "# relative mode: flux columns are in units of Lz sr m2 and irradiance in Lz sr (relative to the zenith "
          "radiance Lz = 1), not W and W/m2\n";
  os += "# flux in W over the whole leaf; irradiance = flux / one-sided leaf area (area_m2; half the triangle area "
        "for a closed-shell leaf)\n";
  const bool energy = sky.span_seconds > 0.0 && !sky.relative;
  os += scene_column_names(s.layout.get()) + "leaf_id,name,triangles,area_m2,flux_w,irradiance_w_m2,flux_sun_w,flux_sky_w,flux_ground_w,flux_front_w,"
        "flux_back_w,sunlit_fraction,closed_shell" + (energy ? ",energy_j" : "") + (s.scatter ? scatter_leaf_header(*s.scatter) : "") + "\n";
  os.reserve(os.size() + 160 * s.leaves.size());
  // Appended in place, numbers by std::to_chars: a stream and a string per cell cost
  // more than the whole leaf table at 10^5 leaves.
  const auto number = [&os](double v) {
    append_csv_number(os, v);
    os += ',';
  };
  for (const LeafFlux& l : s.leaves) {
    os += scene_leaf_cells(s.layout.get(), l.leaf);
    os += std::to_string(leaf_output_id(s.mesh, l.leaf));
    os += ',';
    os += csv_text(l.name);
    os += ',';
    os += std::to_string(l.triangles);
    os += ',';
    for (double v : {l.leaf_area_m2, l.flux_w, l.irradiance_w_m2, l.flux_sun_w, l.flux_sky_w, l.flux_ground_w,
                     l.flux_front_w, l.flux_back_w, l.sunlit_fraction})
      number(v);
    os += l.closed_shell ? '1' : '0';
    if (energy) {
      os += ',';
      append_csv_number(os, l.flux_w * sky.span_seconds);
    }
    if (s.scatter) os += scatter_leaf_cells(*s.scatter, l);
    os += '\n';
  }
  return os;
}

std::string score_summary_json(const PlantScore& s, const SkySource& sky, const ScoreOptions& options,
                               double write_seconds, const std::string& stem) {
  using json = nlohmann::ordered_json;
  const MeshLoadReport& r = s.report;
  json j;
  j["program"] = "skyleaf";
  j["version"] = skyleaf_version();
  j["plant"] = s.plant_path;
  j["inputs"] = {{"sky", sky.origin},
                 {"samples_per_triangle", options.flux.samples},
                 {"penumbra_max", options.flux.penumbra_max},  // 0: off (docs/penumbra.md)
                 {"sides", options.flux.sides == Sides::kTwo ? "two" : "front"},
                 {"receivers", options.receivers.empty() ? std::string("(all leaves)") : options.receivers},
                 {"up", options.load.up == MeshLoadOptions::Up::kZ ? "z" : "y"},
                 {"unit_to_m", options.load.unit_to_m},
                 {"north_deg", options.load.north_deg},
                 {"ray_offset_m", s.flux.ray_offset_m},
                 {"visibility", s.visibility}};
  if (options.refine) j["inputs"]["refine_tolerance"] = options.refine->tolerance;
  if (s.periodic_tile) j["periodic"] = periodic_summary(*s.periodic_tile, s.periodic_segments, s.flux.rays);
  j["units"] = sky.relative ? json{{"flux", "Lz sr m2 (relative to the zenith radiance Lz = 1)"},
                                   {"irradiance", "Lz sr (relative)"}}
                            : json{{"flux", "W"}, {"irradiance", "W m-2"}, {"energy", "J"}};
  j["faces"] = {{"in_file", r.faces_in_file},
                {"scored", r.faces_scored},
                {"skipped", {{"zero_area", r.skipped_zero_area},
                             {"repeated_index", r.skipped_repeated_index},
                             {"too_few_corners", r.skipped_too_few_corners}}},
                {"polygons_triangulated", r.polygons_triangulated},
                {"faces_straddling_labels", r.faces_straddling_labels}};
  std::size_t lights[3] = {0, 0, 0};
  for (const Light& l : sky.lights) ++lights[static_cast<int>(l.kind)];
  std::size_t closed = 0;
  for (const LeafFlux& l : s.leaves) closed += l.closed_shell;
  j["counts"] = {{"vertices", r.vertices},
                 {"triangles", s.mesh.triangle_count()},
                 {"receiver_triangles", s.receiver_triangles},
                 {"leaves", s.mesh.leaves.size()},
                 {"receiving_leaves", s.leaves.size()},
                 {"closed_shell_leaves", closed},
                 {"leaf_source", r.leaf_source},
                 {"lights", {{"sky", lights[0]}, {"sun", lights[1]}, {"ground", lights[2]}}},
                 {"rays", s.flux.rays},
                 {"pairs_facing_away", s.flux.pairs_skipped},
                 {"pairs_refined", s.flux.pairs_refined}};
  if (options.choice) {
    const DiscretizationChoice& c = *options.choice;
    j["tolerance"] = {{"p95_per_leaf", c.tolerance},
                      {"met", c.met},
                      {"lights", c.lights},
                      {"samples", c.samples},
                      {"penumbra_max", c.penumbra_max},
                      // Leaves of this many receiver triangles or more trace centroids only; null: none.
                      {"centroid_from_triangles",
                       std::isfinite(c.centroid_from_triangles) ? json(c.centroid_from_triangles) : json(nullptr)},
                      {"steps", c.steps},
                      {"estimated_median", c.estimate.median},
                      {"estimated_p95", c.estimate.p95},
                      {"diffuse_fraction", c.share.diffuse_fraction},
                      {"rays_per_triangle_model", c.rays_per_triangle},
                      {"model", "docs/speed_accuracy.md#error-model (discretization only; the ground light is not in it)"},
                      {"caveats", c.caveats}};
  }
  if (s.layout) {
    j["scene"] = scene_summary(*s.layout, s);
    j["inputs"]["instances"] = options.instances.empty() ? std::string("(all instances)") : options.instances;
  }
  if (s.sensors) {
    j["sensors"] = {{"file", s.sensors->path},
                    {"table", sensors_table_name(stem)},
                    {"sensors", s.sensors->sensors.size()},
                    {"points", s.sensors->point_count()},
                    {"rays", s.sensors->light.rays},
                    {"frame", "the scored mesh's world frame: ENU, metres"},
                    {"seconds", s.sensors->seconds}};
    if (!s.sensors->fisheyes.empty()) j["sensors"]["fisheye"] = fisheye_summary(s.sensors->fisheyes, stem);
  }
  if (s.ground) j["ground_plane"] = ground_plane_json(*s.ground, sky);
  if (s.ground && s.scatter && s.scatter->ground_grid) j["ground_plane"]["albedo"] = scatter_ground_albedo(*s.scatter);
  if (s.scatter && options.scatter) {
    j["optics"] = json::parse(optics_summary_json(s.scatter->optics, s.scatter->resolved).dump());
    j["scattering"] = scattering_summary(*s.scatter, *options.scatter, s.instanced_copies);
  }
  if (!r.warnings.empty()) j["warnings"] = r.warnings;
  j["seconds"] = {{"load", s.seconds.load},
                  {"bvh", s.seconds.bvh},
                  {"trace", s.seconds.trace},
                  {"aggregate", s.seconds.aggregate},
                  {"write", write_seconds}};
  j["rays_per_second"] = s.seconds.trace > 0.0 ? static_cast<double>(s.flux.rays) / s.seconds.trace : 0.0;
  j["peak_rss_bytes"] = peak_rss_bytes();  // of the whole process so far
  j["embree_memory_bytes"] = s.embree_memory_bytes;  // the BVHs, vertices and instances after the build
  double total = 0.0, sun = 0.0, skyf = 0.0, ground = 0.0, area = 0.0;
  for (const LeafFlux& l : s.leaves) {
    total += l.flux_w;
    sun += l.flux_sun_w;
    skyf += l.flux_sky_w;
    ground += l.flux_ground_w;
    area += l.leaf_area_m2;
  }
  j["total"] = {{"flux_w", total},
                {"flux_sun_w", sun},
                {"flux_sky_w", skyf},
                {"flux_ground_w", ground},
                {"leaf_area_m2", area},
                {"mean_irradiance_w_m2", area > 0.0 ? total / area : 0.0}};
  if (sky.span_seconds > 0.0 && !sky.relative) {
    j["total"]["span_seconds"] = sky.span_seconds;
    j["total"]["energy_j"] = total * sky.span_seconds;
  }
  const std::string text = j.dump(2);
  SKYLEAF_CHECK_MSG(text.find("null") == std::string::npos, "a non-finite number reached the summary");
  return text + "\n";
}

std::vector<std::string> write_score_outputs(const PlantScore& s, const SkySource& sky, const ScoreOptions& options,
                                             const ScoreOutputOptions& out) {
  const auto t0 = std::chrono::steady_clock::now();
  make_directories(out.out_dir);
  const std::filesystem::path base(out.out_dir);
  std::vector<std::string> written;
  const std::string ply = (base / (out.stem + ".ply")).string();
  const std::string leaves = (base / (out.stem + ".leaves.csv")).string();
  std::vector<std::pair<std::string, std::vector<double>>> props;
  // The two tables are independent: built and written side by side (each atomically).
  tbb::parallel_invoke(
      [&] {
        props = face_properties(s);
        write_scored_ply(ply, s.mesh, props, true);
      },
      [&] { write_text_atomically(leaves, leaves_csv(s, sky)); });
  written.push_back(ply);
  written.push_back(leaves);
  if (out.render) {
    std::vector<double> values = props[1].second;  // irradiance
    for (std::size_t t = 0; t < values.size(); ++t)
      if (!s.receiver[t]) values[t] = std::numeric_limits<double>::quiet_NaN();
    PlantRenderStyle style;
    style.title = std::filesystem::path(s.plant_path).filename().string() + ": irradiance per triangle";
    style.units = sky.relative ? "Lz sr" : "W/m\xC2\xB2";
    render_plant(s.mesh, values, out.view, style).save(*out.render, out.render_format);
    written.push_back(*out.render);
  }
  if (s.sensors) {
    const std::string path = (base / sensors_table_name(out.stem)).string();
    write_text_atomically(path, sensors_csv(*s.sensors, sky));
    written.push_back(path);
    if (!s.sensors->fisheyes.empty()) {
      const std::vector<std::string> views = write_fisheye_outputs(
          s.sensors->fisheyes, out.out_dir, out.stem, std::filesystem::path(s.plant_path).filename().string());
      written.insert(written.end(), views.begin(), views.end());
    }
  }
  if (s.ground) {
    // With the plane in the scattering its albedo was the optics file's, per band.
    std::vector<BandAlbedo> used;
    if (s.scatter && s.scatter->ground_grid)
      for (const BandOptics& b : s.scatter->resolved.bands) used.push_back({b.band, b.ground_albedo});
    for (const std::string& f : write_ground_outputs(*s.ground, sky, out.out_dir, out.stem, used)) written.push_back(f);
  }
  const std::string summary = (base / (out.stem + ".summary.json")).string();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_text_atomically(summary, score_summary_json(s, sky, options, seconds, out.stem));
  written.push_back(summary);
  return written;
}

}  // namespace skyleaf
