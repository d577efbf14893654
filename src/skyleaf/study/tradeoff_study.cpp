#include "skyleaf/study/tradeoff_study.h"

#include "skyleaf/score/compare.h"
#include "skyleaf/score/error_model.h"
#include "skyleaf/core/error.h"
#include "skyleaf/trace/penumbra_flux.h"
#include "skyleaf/trace/triangle_samples.h"
#include "skyleaf/trace/visibility.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numeric>

namespace skyleaf {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::size_t traced_light_count(const std::vector<Light>& lights) {
  return static_cast<std::size_t>(
      std::count_if(lights.begin(), lights.end(), [](const Light& l) { return l.excitance > 0.0; }));
}

std::string point_label(int p, int m, int n) {
  std::string s = "p=" + std::to_string(p) + " m=" + std::to_string(m);
  if (n > 0) s += " n=" + std::to_string(n);
  return s;
}

// The reference sky: the sun path of `steps` instants, the diffuse radiance averaged
// over `diffuse_steps` (see the header for why that is enough).
Sky reference_sky(const TradeoffOptions& o) {
  DiscretizeOptions small = o.discretize;
  small.lights = 4;  // the reference never sees the faces
  if (o.conditions.timing != SunTiming::kSpan) return make_sky(o.conditions, small);
  SkyConditions fine = o.conditions;
  fine.steps = o.reference_steps;
  Sky sky = make_sky(fine, small);
  SkyConditions coarse = o.conditions;
  coarse.steps = o.reference_diffuse_steps;
  sky.radiance = make_sky(coarse, small).radiance;
  return sky;
}

struct Scorer {
  const Mesh& mesh;
  const std::vector<uint8_t>& receiver;
  EmbreeScene& scene;
  const FluxOptions& flux;
  const ReferenceResult& reference;
  double exclude_below;

  TradeoffPoint score(const std::vector<Light>& lights, int m) const {
    FluxOptions f = flux;
    f.samples = m;
    return score(lights, f);
  }
  TradeoffPoint score(const std::vector<Light>& lights, const FluxOptions& f) const {
    const int m = f.samples;
    const auto t0 = std::chrono::steady_clock::now();
    const FluxResult r = compute_flux(mesh, receiver, lights, scene, f);
    TradeoffPoint point;
    point.trace_seconds = seconds_since(t0);
    point.samples = m;
    point.rays = r.rays;
    point.pairs_refined = r.pairs_refined;
    point.traced_lights = traced_light_count(lights);
    point.error = leaf_error_stats(leaf_fluxes(mesh, r, receiver), reference.leaves, exclude_below);
    return point;
  }
};

}  // namespace

void validate(const TradeoffOptions& o) {
  if (o.lights.empty() || o.samples.empty()) throw InputError("the study needs at least one p and one m");
  for (int p : o.lights) validate(DiscretizeOptions{p});
  for (int p : o.step_lights) validate(DiscretizeOptions{p});
  for (int m : o.samples)
    if (!is_valid_sample_count(m))
      throw InputError("study sample count " + std::to_string(m) + " is not a square in [1, 1024]");
  for (int m : o.penumbra)
    if (!is_valid_penumbra_max(m))
      throw InputError("study penumbra maximum " + std::to_string(m) + " is not a square in [4, 1024]");
  for (double t : o.tolerances)
    if (!(t > 0.0 && t <= 1.0)) throw InputError("study tolerance " + std::to_string(100.0 * t) + " % is outside (0, 100] %");
  if (o.tolerance_penumbra != 0 && !is_valid_penumbra_max(o.tolerance_penumbra))
    throw InputError("study --penumbra cap " + std::to_string(o.tolerance_penumbra) + " is not a square in [4, 1024]");
  for (int n : o.steps)
    if (n < 1 || n > kMaxTimeSteps)
      throw InputError("study step count " + std::to_string(n) + " is outside [1, " + std::to_string(kMaxTimeSteps) + "]");
  for (int n : {o.reference_steps, o.reference_diffuse_steps})
    if (n < 1 || n > kMaxTimeSteps)
      throw InputError("reference step count " + std::to_string(n) + " is outside [1, " + std::to_string(kMaxTimeSteps) + "]");
  for (const std::string& b : o.baselines) parse_baseline(b);
  validate(o.reference);
  if (o.max_rays_per_triangle < 1) throw InputError("the study's rays-per-triangle cap must be at least 1");
  if (!(o.exclude_below >= 0.0 && o.exclude_below < 1.0))
    throw InputError("study exclusion fraction " + std::to_string(o.exclude_below) + " is outside [0, 1)");
}

void mark_pareto(std::vector<TradeoffPoint>& points) {
  auto front = [&](auto error, auto mark) {
    for (TradeoffPoint& a : points) {
      bool dominated = false;
      for (const TradeoffPoint& b : points) {
        const bool no_worse = b.seconds() <= a.seconds() && error(b) <= error(a);
        const bool better = b.seconds() < a.seconds() || error(b) < error(a);
        if (&a != &b && no_worse && better) {
          dominated = true;
          break;
        }
      }
      mark(a, !dominated);
    }
  };
  front([](const TradeoffPoint& p) { return p.error.median; }, [](TradeoffPoint& p, bool on) { p.pareto_median = on; });
  front([](const TradeoffPoint& p) { return p.error.p95; }, [](TradeoffPoint& p, bool on) { p.pareto_p95 = on; });
}

std::vector<uint8_t> sample_receiver_leaves(const Mesh& mesh, const std::vector<uint8_t>& receiver, std::size_t count,
                                            uint64_t seed) {
  std::vector<uint8_t> is_receiving(mesh.leaves.size(), 0);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    if (receiver.empty() || receiver[t]) is_receiving[mesh.triangle_leaf[t]] = 1;
  std::vector<uint32_t> leaves;
  for (uint32_t l = 0; l < is_receiving.size(); ++l)
    if (is_receiving[l]) leaves.push_back(l);
  std::vector<uint8_t> out(mesh.triangle_count(), 0);
  for (std::size_t t = 0; t < out.size(); ++t) out[t] = (receiver.empty() || receiver[t]) ? 1 : 0;
  if (count == 0 || count >= leaves.size()) return out;
  // Partial Fisher–Yates with our own generator: the same leaves on every platform.
  uint64_t state = seed;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t j = i + static_cast<std::size_t>(splitmix64(state) % (leaves.size() - i));
    std::swap(leaves[i], leaves[j]);
  }
  std::vector<uint8_t> chosen(mesh.leaves.size(), 0);
  for (std::size_t i = 0; i < count; ++i) chosen[leaves[i]] = 1;
  for (std::size_t t = 0; t < out.size(); ++t) out[t] = out[t] && chosen[mesh.triangle_leaf[t]];
  return out;
}

TradeoffStudy run_tradeoff_study(const std::string& plant_path, const ScoreOptions& score,
                                 const TradeoffOptions& options) {
  validate(options);
  validate(options.conditions);
  validate(options.discretize);
  TradeoffStudy study;
  study.plant_path = plant_path;
  study.sky_label = options.sky_label;
  study.sky_description = options.sky_description;
  study.span = options.conditions.timing == SunTiming::kSpan;
  study.base_steps = study.span ? options.conditions.steps : 0;

  MeshLoadReport report;
  const Mesh mesh = load_mesh(plant_path, score.load, &report);
  const std::vector<uint8_t> all = select_receivers(mesh, score.receivers);
  const std::vector<uint8_t> receiver = sample_receiver_leaves(mesh, all, options.leaf_sample, options.leaf_seed);
  study.triangles = mesh.triangle_count();
  study.receiver_triangles = static_cast<std::size_t>(std::count(receiver.begin(), receiver.end(), uint8_t{1}));
  EmbreeScene scene(mesh);
  study.visibility = scene.name();

  const Sky ref_sky = reference_sky(options);
  study.global_horizontal_w_m2 = ref_sky.budget.global_horizontal;
  study.diffuse_horizontal_w_m2 = ref_sky.budget.exact_horizontal;
  study.diffuse_fraction =
      study.global_horizontal_w_m2 > 0.0 ? study.diffuse_horizontal_w_m2 / study.global_horizontal_w_m2 : 1.0;
  int most = 0;
  study.reference = timed_reference(mesh, receiver, ref_sky, scene, options.reference, study.reference_seconds, most);
  study.leaves = study.reference.leaves.size();
  std::vector<uint8_t> receiving_leaf(mesh.leaves.size(), 0);
  for (std::size_t t = 0; t < all.size(); ++t) receiving_leaf[mesh.triangle_leaf[t]] |= all[t];
  study.leaves_in_plant = static_cast<std::size_t>(std::count(receiving_leaf.begin(), receiving_leaf.end(), uint8_t{1}));
  study.leaf_subset = study.leaves < study.leaves_in_plant;

  const Scorer scorer{mesh, receiver, scene, score.flux, study.reference, options.exclude_below};
  auto sky_at = [&](int p, int n, double& seconds) {
    SkyConditions c = options.conditions;
    if (n > 0) c.steps = n;
    DiscretizeOptions d = options.discretize;
    d.lights = p;
    const auto t0 = std::chrono::steady_clock::now();
    Sky sky = make_sky(c, d);
    seconds = seconds_since(t0);
    return sky;
  };

  for (int p : options.lights) {
    double sky_seconds = 0.0;
    const Sky sky = sky_at(p, study.base_steps, sky_seconds);
    for (int m : options.samples) {
      if (static_cast<uint64_t>(p) * static_cast<uint64_t>(m) > options.max_rays_per_triangle) {
        study.skipped.push_back(point_label(p, m, study.base_steps));
        continue;
      }
      TradeoffPoint point = scorer.score(sky.lights, m);
      point.family = "sky";
      point.lights = p;
      point.steps = study.base_steps;
      point.sky_seconds = sky_seconds;
      point.label = point_label(p, m, point.steps);
      study.points.push_back(point);
    }
  }
  if (study.span) {
    for (int p : options.step_lights)
      for (int n : options.steps) {
        if (n == study.base_steps && std::find(options.lights.begin(), options.lights.end(), p) != options.lights.end())
          continue;  // already a grid point
        double sky_seconds = 0.0;
        const Sky sky = sky_at(p, n, sky_seconds);
        const int m = options.samples.front();
        TradeoffPoint point = scorer.score(sky.lights, m);
        point.family = "sky";
        point.lights = p;
        point.steps = n;
        point.sky_seconds = sky_seconds;
        point.label = point_label(p, m, n);
        study.points.push_back(point);
      }
  }
  for (int p : options.penumbra.empty() ? std::vector<int>{} : options.lights) {
    double sky_seconds = 0.0;
    const Sky sky = sky_at(p, study.base_steps, sky_seconds);
    for (int max : options.penumbra) {
      FluxOptions f = score.flux;
      f.penumbra_max = max;
      DiscretizationChoice every_leaf;  // adaptive on every leaf, each leaf's sky thinning at this p
      every_leaf.lights = p;
      f.sky_thinning_log4 = sky_thinning_triangles(mesh, receiver, every_leaf);
      TradeoffPoint point = scorer.score(sky.lights, f);
      point.family = "penumbra";
      point.lights = p;
      point.samples = max;
      point.steps = study.base_steps;
      point.sky_seconds = sky_seconds;
      point.label = "p=" + std::to_string(p) + " penumbra M=" + std::to_string(max) + " (every leaf, thinned)" +
                    (study.base_steps > 0 ? " n=" + std::to_string(study.base_steps) : "");
      study.points.push_back(point);
    }
  }
  for (double tolerance : options.tolerances)
    for (bool penumbra : {false, true}) {
      if (penumbra && options.tolerance_penumbra == 0) continue;
      SkyShare share = sky_share(options.conditions, options.discretize);
      share.triangles_per_leaf = triangles_per_leaf(mesh, receiver);
      if (penumbra) {
        share.leaf_triangles = leaf_triangle_counts(mesh, receiver);
        share.penumbra_cap = options.tolerance_penumbra;
      }
      const DiscretizationChoice c = choose_discretization(fitted_error_model(), share, tolerance);
      double sky_seconds = 0.0;
      const Sky sky = sky_at(c.lights, c.steps, sky_seconds);
      FluxOptions f = score.flux;
      f.samples = c.samples;
      f.penumbra_max = c.penumbra_max;
      if (c.penumbra_max > 0) {
        f.penumbra_centroid = penumbra_centroid_triangles(mesh, receiver, c);
        f.sky_thinning_log4 = sky_thinning_triangles(mesh, receiver, c);
      }
      TradeoffPoint point = scorer.score(sky.lights, f);
      point.family = "tolerance";
      point.lights = c.lights;
      point.samples = c.penumbra_max > 0 ? c.penumbra_max : c.samples;
      point.steps = c.steps;
      point.sky_seconds = sky_seconds;
      char pct[32];
      std::snprintf(pct, sizeof pct, "%g", 100.0 * tolerance);
      point.label = std::string("--tolerance ") + pct + (penumbra ? " --penumbra " + std::to_string(options.tolerance_penumbra) : "") +
                    ": p=" + std::to_string(c.lights) +
                    (c.penumbra_max > 0 ? " M=" + std::to_string(c.penumbra_max) : " m=" + std::to_string(c.samples)) +
                    (c.steps > 0 ? " n=" + std::to_string(c.steps) : "") + (c.met ? "" : " (not met)");
      study.points.push_back(point);
    }
  if (!options.baselines.empty()) {
    // The baselines replace the diffuse lights of a sky fine enough that its own
    // diffuse error does not matter.
    double sky_seconds = 0.0;
    const Sky sky = sky_at(options.lights.back(), study.base_steps, sky_seconds);
    // What a baseline user still computes: the sun path and the diffuse horizontal
    // irradiance of the same instants, i.e. the coarsest sky of the same n.
    double baseline_sky_seconds = 0.0;
    sky_at(4, study.base_steps, baseline_sky_seconds);
    for (const std::string& name : options.baselines) {
      const BaselineSpec spec = parse_baseline(name);
      const std::vector<Light> lights = baseline_sky(spec, sky.lights, CompareBasis::kKeepSun);
      TradeoffPoint point = scorer.score(lights, options.samples.front());
      point.family = "baseline";
      point.lights = spec.lights;
      point.steps = study.base_steps;
      point.label = spec.label();
      point.sky_seconds = baseline_sky_seconds;
      study.points.push_back(point);
    }
  }
  mark_pareto(study.points);
  return study;
}

}  // namespace skyleaf
