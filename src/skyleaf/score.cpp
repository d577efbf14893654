#include "skyleaf/score.h"

#include "skyleaf/error.h"
#include "skyleaf/sky_hierarchy.h"
#include "skyleaf/visibility.h"

#include <chrono>
#include <regex>

namespace skyleaf {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::vector<uint8_t> select_receivers(const Mesh& mesh, const std::string& pattern) {
  std::vector<uint8_t> leaf_receives(mesh.leaves.size(), 1);
  if (!pattern.empty()) {
    std::regex re;
    try {
      re = std::regex(pattern, std::regex::ECMAScript);
    } catch (const std::regex_error& e) {
      throw InputError("--receivers '" + pattern + "' is not a valid regular expression: " + e.what());
    }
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

PlantScore score_plant(const std::string& path, const SkySource& sky, const ScoreOptions& options,
                       const FluxProgress& progress) {
  PlantScore s;
  s.plant_path = path;
  const int faces = options.refine ? sky_face_count(sky.lights, sky.summary_json) : 0;
  if (options.refine && faces < 64)
    throw InputError("--refine needs a sky of p ≥ 64 faces to refine into (this sky has p = " + std::to_string(faces) + ")");
  if (options.refine) validate(*options.refine, faces);
  auto t0 = std::chrono::steady_clock::now();
  s.mesh = load_mesh(path, options.load, &s.report);
  s.receiver = select_receivers(s.mesh, options.receivers);
  for (uint8_t r : s.receiver) s.receiver_triangles += r;
  s.seconds.load = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  const EmbreeScene scene(s.mesh);
  s.visibility = scene.name();
  s.seconds.bvh = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  s.flux = options.refine ? compute_adaptive_flux(s.mesh, s.receiver, sky.lights, faces, scene, options.flux,
                                                  *options.refine, nullptr, progress)
                          : compute_flux(s.mesh, s.receiver, sky.lights, scene, options.flux, progress);
  s.seconds.trace = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  s.leaves = leaf_fluxes(s.mesh, s.flux, s.receiver);
  s.seconds.aggregate = seconds_since(t0);
  return s;
}

}  // namespace skyleaf
