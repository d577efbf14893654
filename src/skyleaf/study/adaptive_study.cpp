#include "skyleaf/study/adaptive_study.h"

#include "skyleaf/core/error.h"
#include "skyleaf/core/table_numbers.h"
#include "skyleaf/sky/hemisphere.h"
#include "skyleaf/mesh/plant_generator_internal.h"
#include "skyleaf/trace/visibility.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace skyleaf {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The finest pass's leaves as a reference for leaf_error_stats.
std::vector<LeafReference> as_reference(const std::vector<LeafFlux>& leaves) {
  std::vector<LeafReference> out(leaves.size());
  for (std::size_t l = 0; l < leaves.size(); ++l) {
    out[l].leaf = leaves[l].leaf;
    out[l].flux_w = leaves[l].flux_w;
  }
  return out;
}

std::string percent(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, x >= 0.1 ? "%.1f %%" : x >= 0.01 ? "%.2f %%" : "%.3f %%", 100.0 * x);
  return buf;
}

std::string general(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

std::string signed_percent(double x) { return (x < 0 ? "−" : "+") + percent(std::abs(x)); }


}  // namespace

Sky make_accuracy_sky(const AccuracySky& spec, int p) {
  DiscretizeOptions d = spec.discretize;
  d.lights = p;
  return make_sky(spec.conditions, d);
}

std::vector<uint8_t> sample_receiving_leaves(const Mesh& mesh, const std::vector<uint8_t>& receiver,
                                             std::size_t max_leaves, uint64_t seed) {
  SKYLEAF_CHECK(receiver.size() == mesh.triangle_count());
  std::vector<uint8_t> leaf_receives(mesh.leaves.size(), 0);
  for (std::size_t t = 0; t < receiver.size(); ++t)
    if (receiver[t]) leaf_receives[mesh.triangle_leaf[t]] = 1;
  std::vector<std::pair<uint64_t, uint32_t>> ranked;
  for (uint32_t l = 0; l < leaf_receives.size(); ++l)
    if (leaf_receives[l]) ranked.push_back({plant_gen::derive_seed(seed, l), l});
  if (max_leaves > 0 && ranked.size() > max_leaves) {
    std::sort(ranked.begin(), ranked.end());
    std::fill(leaf_receives.begin(), leaf_receives.end(), 0);
    for (std::size_t i = 0; i < max_leaves; ++i) leaf_receives[ranked[i].second] = 1;
  }
  std::vector<uint8_t> out(receiver.size(), 0);
  for (std::size_t t = 0; t < receiver.size(); ++t) out[t] = receiver[t] && leaf_receives[mesh.triangle_leaf[t]];
  return out;
}

AdaptiveStudy run_adaptive_study(const std::string& plant_path, const std::string& label, const ScoreOptions& score,
                                 const AdaptiveStudyOptions& options) {
  if (options.lights.empty()) throw InputError("the adaptive study needs at least one p");
  for (int p : options.lights) validate(DiscretizeOptions{p});
  const int finest = options.lights.back();
  validate(options.refine, finest);
  if (options.with_reference) validate(options.reference);
  const std::vector<AccuracySky> skies = options.skies.empty() ? default_accuracy_skies() : options.skies;

  AdaptiveStudy study;
  study.plant_path = plant_path;
  study.label = label;
  study.samples = options.samples;
  study.refine = options.refine;
  MeshLoadReport report;
  const Mesh mesh = load_mesh(plant_path, score.load, &report);
  const std::vector<uint8_t> all = select_receivers(mesh, score.receivers);
  const std::vector<uint8_t> receiver = sample_receiving_leaves(mesh, all, options.max_leaves, options.leaf_seed);
  study.triangles = mesh.triangle_count();
  for (uint8_t r : receiver) study.receiver_triangles += r;
  std::vector<uint8_t> seen(mesh.leaves.size(), 0);
  for (std::size_t t = 0; t < all.size(); ++t) seen[mesh.triangle_leaf[t]] |= static_cast<uint8_t>(all[t] ? 1 : 0);
  study.leaves_in_file = static_cast<std::size_t>(std::count(seen.begin(), seen.end(), 1));
  EmbreeScene scene(mesh);
  FluxOptions flux = score.flux;
  flux.samples = options.samples;

  for (const AccuracySky& spec : skies) {
    AdaptiveSkyResult out;
    out.sky = spec;
    ReferenceResult reference;
    if (options.with_reference) {
      // The reference sees the radiance, the sun and the ground, not the faces.
      const Sky reference_sky = make_accuracy_sky(spec, 4);
      scene.set_mode(OcclusionMode::kSingle);  // one ray per call
      const auto t0 = std::chrono::steady_clock::now();
      reference = compute_reference_flux(mesh, receiver, reference_sky, scene, options.reference);
      out.reference_seconds = seconds_since(t0);
      scene.set_mode(EmbreeSceneOptions{}.mode);
      out.has_reference = true;
      out.reference_rays = reference.rays;
      out.reference_max_relative_se = reference.max_relative_se;
      out.reference_converged = reference.converged;
    }
    auto compare = [&](AdaptiveRow& row, const FluxResult& r, const std::vector<LeafReference>& finest_leaves) {
      const std::vector<LeafFlux> leaves = leaf_fluxes(mesh, r, receiver);
      row.rays = r.rays;
      if (!finest_leaves.empty()) row.vs_finest = leaf_error_stats(leaves, finest_leaves, options.exclude_below);
      if (out.has_reference) row.vs_reference = leaf_error_stats(leaves, reference.leaves, options.exclude_below);
      return leaves;
    };
    // The finest fixed pass first: every other row is compared with it.
    const Sky finest_sky = make_accuracy_sky(spec, finest);
    auto t0 = std::chrono::steady_clock::now();
    const FluxResult finest_flux = compute_flux(mesh, receiver, finest_sky.lights, scene, flux);
    const double finest_seconds = seconds_since(t0);
    const std::vector<LeafReference> finest_leaves = as_reference(leaf_fluxes(mesh, finest_flux, receiver));
    for (int p : options.lights) {
      AdaptiveRow row;
      row.lights = p;
      if (p == finest) {
        row.trace_seconds = finest_seconds;
        compare(row, finest_flux, finest_leaves);
      } else {
        const Sky sky = make_accuracy_sky(spec, p);
        t0 = std::chrono::steady_clock::now();
        const FluxResult r = compute_flux(mesh, receiver, sky.lights, scene, flux);
        row.trace_seconds = seconds_since(t0);
        compare(row, r, finest_leaves);
      }
      out.rows.push_back(row);
    }
    for (double tol : options.tolerances) {
      RefineOptions refine = options.refine;
      refine.tolerance = tol;
      AdaptiveRow row;
      row.lights = finest;
      row.tolerance = tol;
      t0 = std::chrono::steady_clock::now();
      const FluxResult r = compute_adaptive_flux(mesh, receiver, finest_sky.lights, finest, scene, flux, refine);
      row.trace_seconds = seconds_since(t0);
      compare(row, r, finest_leaves);
      out.rows.push_back(row);
    }
    if (study.leaves == 0 && !out.rows.empty())
      study.leaves = out.rows.front().vs_finest.compared + out.rows.front().vs_finest.excluded;
    study.skies.push_back(std::move(out));
  }
  return study;
}

std::string format_adaptive_table(const AdaptiveStudy& study) {
  std::ostringstream os;
  os << "## " << study.label << "\n\n`" << study.plant_path << "`: " << with_commas(study.triangles) << " triangles, "
     << with_commas(study.receiver_triangles) << " receiver triangles in " << study.leaves << " receiving leaves";
  if (study.leaves < study.leaves_in_file)
    os << " (a fixed random subset of the " << study.leaves_in_file << " leaves; every triangle casts shadows)";
  os << "; m = " << study.samples << "; refinement from p = " << study.refine.top_faces << ", coherence from p = "
     << study.refine.coherent_from_faces << ", weight " << study.refine.coherent_weight << ", shade floor "
     << study.refine.shade_floor << ".\n";
  for (const AdaptiveSkyResult& s : study.skies) {
    os << "\n### " << study.label << ", " << s.sky.label << "\n\n";
    if (s.has_reference)
      os << "Reference: " << with_commas(s.reference_rays) << " rays, " << fixed(s.reference_seconds, 1)
         << " s, largest per-leaf relative standard error " << percent(s.reference_max_relative_se)
         << (s.reference_converged ? "" : " (target not reached)") << ".\n\n";
    const AdaptiveRow* finest = nullptr;
    for (const AdaptiveRow& r : s.rows)
      if (r.tolerance < 0 && r.lights == s.rows.back().lights) finest = &r;
    os << "| pass | rays | × fewer than p = " << (finest ? finest->lights : 0)
       << " | vs p = " << (finest ? finest->lights : 0) << " median | p95 | max | total | vs reference median | p95 | trace s |\n";
    os << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const AdaptiveRow& r : s.rows) {
      const std::string pass = r.tolerance < 0 ? "fixed p = " + std::to_string(r.lights)
                                               : "adaptive, tolerance " + general(r.tolerance);
      const double fewer = finest && r.rays > 0 ? static_cast<double>(finest->rays) / static_cast<double>(r.rays) : 0.0;
      os << "| " << pass << " | " << with_commas(r.rays) << " | " << fixed(fewer, fewer < 10 ? 2 : 1) << " | "
         << percent(r.vs_finest.median) << " | " << percent(r.vs_finest.p95) << " | " << percent(r.vs_finest.max)
         << " | " << signed_percent(r.vs_finest.total) << " | " << (s.has_reference ? percent(r.vs_reference.median) : "—") << " | "
         << (s.has_reference ? percent(r.vs_reference.p95) : "—") << " | " << fixed(r.trace_seconds, 2) << " |\n";
    }
  }
  return os.str();
}

}  // namespace skyleaf
