#include "skyleaf/trace/adaptive_flux.h"

#include "skyleaf/core/error.h"
#include "skyleaf/trace/flux_receivers.h"
#include "skyleaf/sky/hemisphere.h"
#include "skyleaf/sky/sky_hierarchy.h"
#include "skyleaf/trace/triangle_samples.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace skyleaf {
namespace {

// What the m rays of one item saw, for the coherence test.
enum Seen : uint8_t { kDark = 0, kOpen = 1, kPartial = 2, kNoParent = 3 };

// One (receiver side, sky face) pair of the current level of the walk.
struct Item {
  uint32_t receiver = 0;  // index into FluxReceivers
  uint32_t node = 0;      // face index within its level
  uint32_t group = 0;     // the children of one parent share it, and are consecutive
  uint8_t back = 0;
  // The face's moment direction lies behind the side's plane (the face straddles the
  // side's horizon): a ray toward it would cross the leaf itself, so the face is not
  // traced but opened.
  uint8_t behind = 0;
  uint8_t parent_seen = kNoParent;
  uint16_t escaped = 0;   // of m sample rays
  double open_w_m2 = 0.0; // U_F: what the face's fine lights give the side unshadowed, > 0
  double flux_w = 0.0;    // c_F
};

struct Scratch {
  std::vector<Item> items, next;
  std::vector<uint32_t> first, cursor, order;  // counting sort of items by node
  std::vector<Vec3> origins;
  std::vector<uint8_t> occluded;
  std::vector<double> estimate, floor;  // per receiver of the chunk
  std::vector<uint8_t> uniform;         // per group
  std::vector<uint64_t> rays_per_level;
};

Seen seen_of(int escaped, int m) { return escaped == 0 ? kDark : escaped == m ? kOpen : kPartial; }

class Walk {
 public:
  Walk(const FluxReceivers& r, const SkyHierarchy& h, const VisibilityQuery& v, const FluxOptions& o,
       const RefineOptions& refine, const ShadowRayGeometry& g, FluxResult& result)
      : r_(r), h_(h), visibility_(v), m_(o.samples), two_sides_(o.sides == Sides::kTwo), refine_(refine), g_(g),
        result_(result), top_(h.level_of(refine.top_faces)),
        coherent_from_(is_valid_light_count(refine.coherent_from_faces) &&
                               refine.coherent_from_faces <= h.fine_faces()
                           ? h.level_of(refine.coherent_from_faces)
                           : static_cast<int>(h.levels.size())) {}

  // Walks receivers [begin, end); returns the (side, top face) pairs skipped.
  uint64_t run(std::size_t begin, std::size_t end, Scratch& s) const {
    s.estimate.assign(end - begin, 0.0);
    s.floor.assign(end - begin, 0.0);
    s.items.clear();
    uint64_t skipped = 0;
    const std::vector<SkyNode>& top = h_.levels[static_cast<std::size_t>(top_)];
    for (std::size_t i = begin; i < end; ++i) {
      s.estimate[i - begin] = result_.triangles[r_.triangle[i]].total_w();  // sun and ground so far
      double open = 0.0;
      for (int back = 0; back <= (two_sides_ ? 1 : 0); ++back) {
        const Vec3 n = back ? -r_.normal[i] : r_.normal[i];
        for (uint32_t k = 0; k < top.size(); ++k) {
          const double u = unshadowed_irradiance(h_, top_, k, n);
          if (!(u > 0.0)) {
            ++skipped;
            continue;
          }
          open += u;
          Item it;
          it.receiver = static_cast<uint32_t>(i);
          it.node = k;
          it.group = static_cast<uint32_t>(s.items.size());
          it.back = static_cast<uint8_t>(back);
          it.open_w_m2 = u;
          it.behind = behind(top_, k, n);
          s.items.push_back(it);
        }
      }
      s.floor[i - begin] = refine_.shade_floor * open * r_.area_m2[i];
    }
    const int finest = static_cast<int>(h_.levels.size()) - 1;
    for (int level = top_; !s.items.empty(); ++level) {
      trace(level, s);
      const std::vector<SkyNode>& nodes = h_.levels[static_cast<std::size_t>(level)];
      for (Item& it : s.items) {
        const double visible = static_cast<double>(it.escaped) / m_;
        if (it.behind) {
          it.flux_w = 0.0;
        } else if (level == finest) {
          // The arithmetic of compute_flux, so that the finest level reproduces it.
          const SkyNode& node = nodes[it.node];
          const double c = glm::dot(r_.normal[it.receiver], node.direction);
          const double cosine = it.back ? -c : c;
          it.flux_w = node.excitance * visible * cosine * r_.area_m2[it.receiver];
        } else {
          it.flux_w = visible * it.open_w_m2 * r_.area_m2[it.receiver];
        }
        s.estimate[it.receiver - begin] += it.flux_w;
      }
      if (level == finest) {
        for (const Item& it : s.items) keep(it);
        break;
      }
      mark_uniform_groups(s);
      s.next.clear();
      const bool coherence_counts = level >= coherent_from_;
      for (const Item& it : s.items) {
        const std::size_t local = it.receiver - begin;
        // The face's visibility can be wrong by at most all of its unshadowed flux.
        const double bound = it.open_w_m2 * r_.area_m2[it.receiver];
        const bool coherent = coherence_counts && s.uniform[it.group];
        const double weight = coherent ? refine_.coherent_weight : 1.0;
        const double scale = std::max(s.estimate[local], s.floor[local]);
        if (!it.behind && !(weight * bound > refine_.tolerance * scale)) {
          keep(it);
          continue;
        }
        s.estimate[local] -= it.flux_w;  // the children replace it
        const Vec3 n = it.back ? -r_.normal[it.receiver] : r_.normal[it.receiver];
        const uint32_t group = static_cast<uint32_t>(s.next.size());
        for (uint32_t c = 4 * it.node; c < 4 * it.node + 4; ++c) {
          const double u = unshadowed_irradiance(h_, level + 1, c, n);
          if (!(u > 0.0)) continue;
          Item child;
          child.receiver = it.receiver;
          child.node = c;
          child.group = group;
          child.back = it.back;
          child.parent_seen = it.behind ? kNoParent : seen_of(it.escaped, m_);
          child.open_w_m2 = u;
          child.behind = behind(level + 1, c, n);
          s.next.push_back(child);
        }
      }
      s.items.swap(s.next);
    }
    return skipped;
  }

 private:
  // One VisibilityQuery call per face of the level, with every origin that needs it.
  void trace(int level, Scratch& s) const {
    const std::size_t faces = h_.levels[static_cast<std::size_t>(level)].size();
    s.first.assign(faces + 1, 0);
    for (const Item& it : s.items) s.first[it.node + 1] += !it.behind;
    for (std::size_t k = 0; k < faces; ++k) s.first[k + 1] += s.first[k];
    s.order.resize(s.items.size());
    s.cursor.assign(s.first.begin(), s.first.end() - 1);
    for (uint32_t j = 0; j < s.items.size(); ++j)
      if (!s.items[j].behind) s.order[s.cursor[s.items[j].node]++] = j;
    const std::size_t m = static_cast<std::size_t>(m_);
    const std::vector<SkyNode>& nodes = h_.levels[static_cast<std::size_t>(level)];
    if (s.rays_per_level.size() < h_.levels.size()) s.rays_per_level.resize(h_.levels.size(), 0);
    for (std::size_t k = 0; k < faces; ++k) {
      const uint32_t a = s.first[k], b = s.first[k + 1];
      if (a == b) continue;
      s.origins.clear();
      for (uint32_t q = a; q < b; ++q) {
        const Item& it = s.items[s.order[q]];
        const Vec3 lift = (it.back ? -g_.offset_m : g_.offset_m) * r_.normal[it.receiver];
        for (std::size_t j = 0; j < m; ++j) s.origins.push_back(r_.samples[it.receiver * m + j] + lift);
      }
      s.occluded.resize(s.origins.size());
      visibility_.occluded(s.origins.data(), s.origins.size(), nodes[k].direction, g_.t_far_m, s.occluded.data());
      s.rays_per_level[static_cast<std::size_t>(level)] += s.origins.size();
      for (uint32_t q = a; q < b; ++q) {
        int escaped = 0;
        const std::size_t base = static_cast<std::size_t>(q - a) * m;
        for (std::size_t j = 0; j < m; ++j) escaped += !s.occluded[base + j];
        s.items[s.order[q]].escaped = static_cast<uint16_t>(escaped);
      }
    }
  }

  // At the finest level a face with U > 0 is in front (U = E·max(0, n·d)).
  uint8_t behind(int level, uint32_t node, const Vec3& n) const {
    return glm::dot(n, h_.levels[static_cast<std::size_t>(level)][node].direction) <= 0.0;
  }

  // A group is uniform when its parent and every traced child saw the same: all dark or all open.
  void mark_uniform_groups(Scratch& s) const {
    s.uniform.assign(s.items.size(), 0);
    for (std::size_t j = 0; j < s.items.size();) {
      std::size_t e = j;
      bool same = s.items[j].parent_seen == kDark || s.items[j].parent_seen == kOpen;
      while (e < s.items.size() && s.items[e].group == s.items[j].group) {
        same = same && !s.items[e].behind && seen_of(s.items[e].escaped, m_) == s.items[j].parent_seen;
        ++e;
      }
      s.uniform[s.items[j].group] = same;
      j = e;
    }
  }

  void keep(const Item& it) const {
    if (!(it.flux_w > 0.0)) return;
    TriangleFlux& f = result_.triangles[r_.triangle[it.receiver]];  // one task owns the receiver
    (it.back ? f.back_w : f.front_w) += it.flux_w;
    f.sky_w += it.flux_w;
  }

  const FluxReceivers& r_;
  const SkyHierarchy& h_;
  const VisibilityQuery& visibility_;
  const int m_;
  const bool two_sides_;
  const RefineOptions& refine_;
  const ShadowRayGeometry& g_;
  FluxResult& result_;
  const int top_;
  const int coherent_from_;
};

}  // namespace

void validate(const RefineOptions& o, int p) {
  if (!(std::isfinite(o.tolerance) && o.tolerance >= 0.0))
    throw InputError("refine tolerance " + std::to_string(o.tolerance) + " must be a finite number ≥ 0");
  if (!is_valid_light_count(p)) throw InputError("refine: sky face count " + std::to_string(p) + " is not 4^k, 4 … 65536");
  if (!is_valid_light_count(o.top_faces) || o.top_faces > p)
    throw InputError("refine: top level of " + std::to_string(o.top_faces) + " faces must be 4^k and ≤ the sky's p = " +
                     std::to_string(p));
  if (o.coherent_from_faces < 4)
    throw InputError("refine: coherence level " + std::to_string(o.coherent_from_faces) + " must be ≥ 4 faces");
  if (!(o.coherent_weight > 0.0 && o.coherent_weight <= 1.0))
    throw InputError("refine: coherent weight " + std::to_string(o.coherent_weight) + " must be in (0, 1]");
  if (!(o.shade_floor >= 0.0 && o.shade_floor <= 1.0))
    throw InputError("refine: shade floor " + std::to_string(o.shade_floor) + " must be in [0, 1]");
  if (o.chunk_triangles < 1) throw InputError("refine: chunk of " + std::to_string(o.chunk_triangles) + " triangles");
}

FluxResult compute_adaptive_flux(const Mesh& mesh, const std::vector<uint8_t>& receiver,
                                 const std::vector<Light>& lights, int p, const VisibilityQuery& visibility,
                                 const FluxOptions& options, const RefineOptions& refine, AdaptiveStats* stats,
                                 const FluxProgress& progress) {
  validate(refine, p);
  if (!is_valid_sample_count(options.samples))
    throw InputError("--samples " + std::to_string(options.samples) + " is not a square number in [1, 1024]");
  SKYLEAF_CHECK(receiver.empty() || receiver.size() == mesh.triangle_count());
  const SkyHierarchy hierarchy = build_sky_hierarchy(lights, p);

  // Sun and ground: exactly the fixed pass, which also gives each triangle the start of
  // its running estimate.
  std::vector<Light> point_lights;
  for (const Light& l : lights)
    if (l.kind != LightKind::kSky) point_lights.push_back(l);
  FluxResult result = compute_flux(mesh, receiver, point_lights, visibility, options);
  AdaptiveStats local_stats;
  local_stats.sun_ground_rays = result.rays;

  const FluxReceivers r = gather_flux_receivers(mesh, receiver, options.samples);
  const ShadowRayGeometry geometry = shadow_ray_geometry(mesh, options.ray_offset_m, visibility);
  SKYLEAF_CHECK(geometry.offset_m == result.ray_offset_m);
  const Walk walk(r, hierarchy, visibility, options, refine, geometry, result);

  const std::size_t chunk = static_cast<std::size_t>(refine.chunk_triangles);
  const std::size_t chunks = (r.triangle.size() + chunk - 1) / chunk;
  tbb::enumerable_thread_specific<Scratch> scratch;
  tbb::enumerable_thread_specific<uint64_t> skipped(0);
  // Waves of chunks, so progress can be reported from this thread between them.
  const std::size_t wave = std::max<std::size_t>(1, 8 * static_cast<std::size_t>(tbb::this_task_arena::max_concurrency()));
  for (std::size_t w0 = 0; w0 < chunks; w0 += wave) {
    const std::size_t w1 = std::min(chunks, w0 + wave);
    tbb::parallel_for(w0, w1, [&](std::size_t c) {
      const std::size_t begin = c * chunk, end = std::min(r.triangle.size(), begin + chunk);
      skipped.local() += walk.run(begin, end, scratch.local());
    });
    if (progress) progress(w1, chunks);
  }
  local_stats.sky_rays_per_level.assign(hierarchy.levels.size(), 0);
  for (const Scratch& s : scratch)
    for (std::size_t l = 0; l < s.rays_per_level.size(); ++l) local_stats.sky_rays_per_level[l] += s.rays_per_level[l];
  for (uint64_t n : local_stats.sky_rays_per_level) local_stats.sky_rays += n;
  for (uint64_t n : skipped) result.pairs_skipped += n;
  result.rays = local_stats.sun_ground_rays + local_stats.sky_rays;
  if (stats) *stats = local_stats;
  return result;
}

}  // namespace skyleaf
