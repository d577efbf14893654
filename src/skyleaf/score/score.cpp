#include "skyleaf/score/score.h"

#include "skyleaf/core/error.h"
#include "skyleaf/core/name_pattern.h"
#include "skyleaf/sky/sky_hierarchy.h"
#include "skyleaf/trace/flux_receivers.h"
#include "skyleaf/trace/visibility.h"

#include <chrono>
#include <regex>

namespace skyleaf {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::regex receivers_regex(const std::string& pattern) { return compile_name_pattern(pattern, "--receivers", "pattern"); }

std::vector<uint8_t> select_receivers(const Mesh& mesh, const std::string& pattern) {
  std::vector<uint8_t> leaf_receives(mesh.leaves.size(), 1);
  if (!pattern.empty()) {
    const std::regex re = receivers_regex(pattern);
    bool any = false;
    for (std::size_t l = 0; l < mesh.leaves.size(); ++l) {
      leaf_receives[l] = std::regex_match(mesh.leaves[l].name, re);
      any |= leaf_receives[l] != 0;
    }
    if (!any) {
      std::string names;
      for (std::size_t l = 0; l < mesh.leaves.size() && l < 5; ++l) names += (l ? ", " : "") + mesh.leaves[l].name;
      if (mesh.leaves.size() > 5) names += ", …";
      throw InputError("--receivers '" + pattern + "' matches none of the " + std::to_string(mesh.leaves.size()) +
                       " leaf names (the whole name must match; names: " + names + ")");
    }
  }
  for (std::size_t l = 0; l < mesh.leaves.size(); ++l)
    leaf_receives[l] = (leaf_receives[l] && mesh.leaves[l].receiver) ? 1 : 0;
  std::vector<uint8_t> receiver(mesh.triangle_count());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) receiver[t] = leaf_receives[mesh.triangle_leaf[t]];
  return receiver;
}

PreparedPlant load_plant(const std::string& path, const MeshLoadOptions& options) {
  PreparedPlant p;
  p.plant_path = path;
  const auto t0 = std::chrono::steady_clock::now();
  p.mesh = load_mesh(path, options, &p.report);
  p.load_seconds = seconds_since(t0);
  return p;
}

void build_scene(PreparedPlant& p, const std::optional<PeriodicOptions>& periodic) {
  const auto t0 = std::chrono::steady_clock::now();
  EmbreeSceneOptions scene_options;
  if (periodic) scene_options.periodic = make_periodic_tile(mesh_bounds(p.mesh), periodic->plot);
  p.scene = std::make_unique<EmbreeScene>(p.mesh, p.instanced, scene_options);
  p.bvh_seconds = seconds_since(t0);
}

namespace {

// The sky's face count p when refining (0 otherwise); InputError if --refine has too few faces.
int check_refine(const ScoreOptions& options, const SkySource& sky) {
  if (!options.refine) return 0;
  const int faces = sky_face_count(sky.lights, sky.face_count);
  if (faces < 64)
    throw InputError("--refine needs a sky of p ≥ 64 faces to refine into (this sky has p = " + std::to_string(faces) + ")");
  validate(*options.refine, faces);
  return faces;
}

// --optics: what the transport cannot do with this run fails before the BVH.
void check_scatter(const ScoreOptions& options, const SkySource& sky) {
  if (!options.scatter) return;
  check_scatter_settings(*options.scatter, options.refine.has_value(), sky,
                         options.ground_plane && options.ground_plane->mode == GroundLightMode::kSkyLight);
}

// Everything of a PlantScore but the mesh, which the callers copy or move in.
PlantScore trace_without_mesh(const PreparedPlant& p, std::vector<uint8_t> receiver, const SkySource& sky,
                              const ScoreOptions& options, const FluxProgress& progress) {
  SKYLEAF_CHECK_MSG(p.scene, "trace_plant needs build_scene first");
  SKYLEAF_CHECK(receiver.size() == p.mesh.triangle_count());
  const int faces = check_refine(options, sky);
  check_scatter(options, sky);
  PlantScore s;
  s.plant_path = p.plant_path;
  s.report = p.report;
  s.receiver = std::move(receiver);
  for (uint8_t r : s.receiver) s.receiver_triangles += r;
  s.seconds.load = p.load_seconds;
  s.seconds.bvh = p.bvh_seconds;
  s.visibility = p.scene->name();
  s.layout = p.layout;
  s.embree_memory_bytes = p.scene->memory_bytes();
  s.instanced_copies = p.scene->instance_count();
  s.instanced_triangles = p.scene->instanced_triangle_count();

  if (const PeriodicTile* tile = p.scene->periodic_tile()) s.periodic_tile = *tile;
  const uint64_t segments_before = p.scene->periodic_segments();
  auto t0 = std::chrono::steady_clock::now();
  const std::vector<Light> lights =
      options.ground_plane ? leaf_lights(sky.lights, options.ground_plane->mode) : sky.lights;
  // With scattering every triangle takes its direct light: non-receivers still reflect.
  const std::vector<uint8_t> everyone(options.scatter ? p.mesh.triangle_count() : 0, 1);
  const std::vector<uint8_t>& traced = options.scatter ? everyone : s.receiver;
  s.flux = options.refine ? compute_adaptive_flux(p.mesh, s.receiver, lights, faces, *p.scene, options.flux,
                                                  *options.refine, nullptr, progress)
                          : compute_flux(p.mesh, traced, lights, *p.scene, options.flux, progress);
  s.seconds.trace = seconds_since(t0);
  s.periodic_segments = p.scene->periodic_segments() - segments_before;  // the leaves' alone
  if (options.ground_plane) {
    // With scattering the transport's ground grid carries the ground's reflection: the
    // gather is left out of the direct light, or it would be counted twice.
    std::vector<TriangleFlux> no_gather;
    if (options.scatter) no_gather = s.flux.triangles;
    s.ground = score_ground(p.mesh, s.receiver, sky, *options.ground_plane, *p.scene, s.periodic_tile, options.flux,
                            options.scatter ? no_gather : s.flux.triangles);
  }
  if (options.scatter) {
    s.scatter = score_scatter(p.mesh, p.layout.get(), *p.scene, s.flux, s.ground ? &s.ground->map : nullptr,
                              *options.scatter);
    for (std::size_t t = 0; t < s.receiver.size(); ++t)
      if (!s.receiver[t]) s.flux.triangles[t] = TriangleFlux{};  // reported: the receivers only
  }
  if (options.sensors)
    s.sensors = score_sensors(*options.sensors, sky.lights, *p.scene,
                              shadow_ray_geometry(p.mesh, options.flux.ray_offset_m, *p.scene).offset_m);

  t0 = std::chrono::steady_clock::now();
  s.leaves = leaf_fluxes(p.mesh, s.flux, s.receiver);
  s.seconds.aggregate = seconds_since(t0);
  return s;
}

}  // namespace

PlantScore trace_plant(const PreparedPlant& p, const std::vector<uint8_t>& receiver, const SkySource& sky,
                       const ScoreOptions& options, const FluxProgress& progress) {
  PlantScore s = trace_without_mesh(p, receiver, sky, options, progress);
  s.mesh = p.mesh;
  return s;
}

void check_ground_plane(const Mesh& mesh, const Bounds& scene, const ScoreOptions& options, const SkySource& sky) {
  if (!options.ground_plane) return;
  std::optional<PeriodicTile> tile;
  if (options.periodic) tile = make_periodic_tile(mesh_bounds(mesh), options.periodic->plot);
  ground_grid(scene, tile, *options.ground_plane);
  sky_albedo(sky);
}

PlantScore score_plant(const std::string& path, const SkySource& sky, const ScoreOptions& options,
                       const FluxProgress& progress) {
  if (!options.instances.empty()) throw InputError("--instances selects copies of a scene: it needs --scene FILE");
  PreparedPlant p = load_plant(path, options.load);
  // Receivers are checked before the BVH is built, so a bad pattern fails fast.
  std::vector<uint8_t> receiver = select_receivers(p.mesh, options.receivers);
  check_refine(options, sky);  // before the BVH, like the receivers
  check_scatter(options, sky);
  check_ground_plane(p.mesh, mesh_bounds(p.mesh), options, sky);  // a bad plane fails before the tracing too
  build_scene(p, options.periodic);
  PlantScore s = trace_without_mesh(p, std::move(receiver), sky, options, progress);
  s.mesh = std::move(p.mesh);  // the scene holds its own copy of the vertices
  return s;
}

}  // namespace skyleaf
