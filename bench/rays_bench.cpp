// Shadow rays per second against scene size and p, raw Embree beside the scoring loop on
// the same rays (bench_canopy.h: a make_canopy plot, m = 1, p sky lights + ground).
//
//   rays/<mode>/<order>/<loop>/<N>/p:<p>   raw Embree (raw_occlusion.h): mode single,
//       packet4/8/16, stream (rtcOccluded1M), stream_coherent, stream_np (rtcOccludedNp);
//       order morton (coherent: origins along a Z curve, one direction per batch) or
//       shuffled (incoherent: a random permutation) or file (triangle order); loop
//       light_major, tiled or triangle_major.
//   scoring/<N>/p:<p>                       compute_flux with the Embree back end
//   targets/<N>/p:<p>                       the ratios, all passes in each
//       iteration back to back: naive (rtcOccluded1 per ray, triangles in file order,
//       light-major and triangle-major), the raw candidates, the scoring loop.
// Every pass uses TBB's default thread count (2 here) on both sides. Counters:
// Mrays_per_s (wall clock), Mrays_per_cpu_s (process CPU), occluded (fraction of rays
// blocked), peak_rss_MB (process so far). Names under large/ (1 M triangles) run only
// when a filter selects them.
#include "bench_canopy.h"
#include "raw_occlusion.h"
#include "skyleaf/core/peak_memory.h"

#include <benchmark/benchmark.h>
#include <tbb/info.h>

#include <algorithm>
#include <string>
#include <vector>

namespace skyleaf::bench {
namespace {

struct RawCase {
  RawMode mode;
  Order order;
  Loop loop;
  std::string name() const {
    return std::string(raw_mode_name(mode)) + "/" + order_name(order) + "/" + loop_name(loop);
  }
};

void set_common(benchmark::State& state, const PassResult& last, uint64_t rays, double wall, double cpu) {
  state.counters["Mrays_per_s"] = static_cast<double>(rays) / wall / 1e6;
  state.counters["Mrays_per_cpu_s"] = static_cast<double>(rays) / cpu / 1e6;
  state.counters["rays"] = static_cast<double>(last.rays);
  state.counters["occluded"] = last.rays > 0 ? static_cast<double>(last.occluded) / static_cast<double>(last.rays) : 0.0;
  state.counters["peak_rss_MB"] = static_cast<double>(peak_rss_bytes()) / 1e6;
  state.counters["threads"] = tbb::info::default_concurrency();
}

// Runs `pass` once per iteration and sets the common counters.
template <typename Pass>
void pass_benchmark(benchmark::State& state, std::size_t n, int p, Pass pass) {
  const BenchCanopy& c = bench_canopy(n);
  const std::vector<Light>& lights = bench_lights(p);
  PassResult last;
  uint64_t rays = 0;
  double wall = 0.0;
  const double cpu0 = process_cpu_seconds();
  for (auto _ : state) {
    last = pass(c, lights);
    rays += last.rays;
    wall += last.wall_s;
  }
  set_common(state, last, rays, wall, process_cpu_seconds() - cpu0);
  state.counters["triangles"] = static_cast<double>(c.mesh.triangle_count());
  state.counters["lights"] = static_cast<double>(lights.size());
}

void raw_benchmark(benchmark::State& state, std::size_t n, int p, RawCase rc) {
  pass_benchmark(state, n, p, [rc](const BenchCanopy& c, const std::vector<Light>& lights) {
    return raw_pass(c, lights, rc.mode, rc.order, rc.loop);
  });
}

void scoring_benchmark(benchmark::State& state, std::size_t n, int p) { pass_benchmark(state, n, p, scoring_pass); }

// The targets in one iteration: every pass back to back on the same rays, so a
// busy machine slows them alike and the ratios stay meaningful.
void targets_benchmark(benchmark::State& state, std::size_t n, int p, std::vector<RawCase> candidates) {
  const BenchCanopy& c = bench_canopy(n);
  const std::vector<Light>& lights = bench_lights(p);
  for (auto _ : state) {
    const PassResult naive_lm = raw_pass(c, lights, RawMode::kSingle, Order::kFile, Loop::kLightMajor);
    const PassResult naive_tm = raw_pass(c, lights, RawMode::kSingle, Order::kFile, Loop::kTriangleMajor);
    double best = 0.0;
    for (const RawCase& rc : candidates) {
      const PassResult r = raw_pass(c, lights, rc.mode, rc.order, rc.loop);
      if (r.rays != naive_lm.rays) state.SkipWithError("raw candidate cast a different number of rays");
      state.counters["raw_" + rc.name() + "_Mrays"] = r.mrays_per_s();
      best = std::max(best, r.mrays_per_s());
    }
    const PassResult score = scoring_pass(c, lights);
    if (score.rays != naive_lm.rays || naive_tm.rays != naive_lm.rays)
      state.SkipWithError("the scoring loop cast a different number of rays than raw Embree");
    const double naive = std::max(naive_lm.mrays_per_s(), naive_tm.mrays_per_s());
    state.counters["naive_light_major_Mrays"] = naive_lm.mrays_per_s();
    state.counters["naive_triangle_major_Mrays"] = naive_tm.mrays_per_s();
    state.counters["raw_best_Mrays"] = best;
    state.counters["score_Mrays"] = score.mrays_per_s();
    state.counters["score_s"] = score.wall_s;
    state.counters["rays"] = static_cast<double>(score.rays);
    state.counters["score_vs_raw_best"] = score.mrays_per_s() / best;
    state.counters["score_vs_naive"] = score.mrays_per_s() / naive;
    state.counters["score_vs_naive_light_major"] = score.mrays_per_s() / naive_lm.mrays_per_s();
  }
  state.counters["triangles"] = static_cast<double>(c.mesh.triangle_count());
  state.counters["lights"] = static_cast<double>(lights.size());
  state.counters["peak_rss_MB"] = static_cast<double>(peak_rss_bytes()) / 1e6;
  state.counters["threads"] = tbb::info::default_concurrency();
}

// generate → BVH → compute_flux → leaf table on a fresh canopy, then the best raw pass
// (stream, Morton, tiled) on the same rays right after: "close to rays ÷ raw throughput".
void end_to_end_benchmark(benchmark::State& state, std::size_t n, int p) {
  const std::vector<Light>& lights = bench_lights(p);
  for (auto _ : state) {
    const EndToEnd e = end_to_end(n, lights);
    const PassResult raw = raw_pass(bench_canopy(n), lights, RawMode::kStream, Order::kMorton, Loop::kTiled);
    if (raw.rays != e.rays) state.SkipWithError("raw pass cast a different number of rays");
    state.counters["generate_s"] = e.generate_s;
    state.counters["bvh_s"] = e.bvh_s;
    state.counters["trace_s"] = e.trace_s;
    state.counters["aggregate_s"] = e.aggregate_s;
    state.counters["end_to_end_s"] = e.total_s();
    state.counters["rays"] = static_cast<double>(e.rays);
    state.counters["raw_Mrays"] = raw.mrays_per_s();
    state.counters["rays_over_raw_s"] = static_cast<double>(e.rays) / (raw.mrays_per_s() * 1e6);
    state.counters["end_to_end_over_rays_over_raw"] = e.total_s() / state.counters["rays_over_raw_s"];
  }
  state.counters["lights"] = static_cast<double>(lights.size());
  state.counters["peak_rss_MB"] = static_cast<double>(peak_rss_bytes()) / 1e6;
}

// One iteration is a whole pass (seconds to minutes): no point in more.
void add(const std::string& name, benchmark::internal::Benchmark* b) {
  (void)name;
  b->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
}

}  // namespace

void register_ray_benchmarks() {
  const std::vector<RawMode> modes = {RawMode::kSingle,   RawMode::kPacket4, RawMode::kPacket8,        RawMode::kPacket16,
                                      RawMode::kStream,   RawMode::kStreamNp, RawMode::kStreamCoherent};
  // Mode × order table: 10 k and 100 k at p = 256 (257 lights); the 1 M canopy at
  // p = 64 (65 lights) to keep its run in minutes (stream_coherent only at 10 k: it is
  // 3× slower than stream and would take longer than all the others together).
  struct Size {
    std::size_t n;
    int p;
  };
  for (const Size s : {Size{10000, 256}, Size{100000, 256}, Size{1000000, 64}}) {
    const std::string prefix = s.n >= 1000000 ? "large/" : "";
    const std::string suffix = "/" + std::to_string(s.n) + "/p:" + std::to_string(s.p);
    for (Order order : {Order::kMorton, Order::kShuffled}) {
      for (RawMode mode : modes) {
        if (s.n >= 100000 && mode == RawMode::kStreamCoherent) continue;
        const RawCase rc{mode, order, Loop::kLightMajor};
        const std::string name = prefix + "rays/" + rc.name() + suffix;
        add(name, benchmark::RegisterBenchmark(name.c_str(), raw_benchmark, s.n, s.p, rc));
      }
    }
    for (RawCase rc : {RawCase{RawMode::kSingle, Order::kFile, Loop::kLightMajor},
                       RawCase{RawMode::kSingle, Order::kFile, Loop::kTriangleMajor},
                       RawCase{RawMode::kSingle, Order::kMorton, Loop::kTiled},
                       RawCase{RawMode::kPacket8, Order::kMorton, Loop::kTiled},
                       RawCase{RawMode::kStream, Order::kMorton, Loop::kTiled},
                       RawCase{RawMode::kStreamNp, Order::kMorton, Loop::kTiled}}) {
      const std::string name = prefix + "rays/" + rc.name() + suffix;
      add(name, benchmark::RegisterBenchmark(name.c_str(), raw_benchmark, s.n, s.p, rc));
    }
    const std::string name = prefix + "scoring" + suffix;
    add(name, benchmark::RegisterBenchmark(name.c_str(), scoring_benchmark, s.n, s.p));
  }
  // Against p at 100 k: the best raw loop and the scoring loop.
  for (int p : {16, 64, 1024}) {
    const RawCase rc{RawMode::kStream, Order::kMorton, Loop::kTiled};
    const std::string raw = "rays/" + rc.name() + "/100000/p:" + std::to_string(p);
    add(raw, benchmark::RegisterBenchmark(raw.c_str(), raw_benchmark, std::size_t{100000}, p, rc));
    const std::string score = "scoring/100000/p:" + std::to_string(p);
    add(score, benchmark::RegisterBenchmark(score.c_str(), scoring_benchmark, std::size_t{100000}, p));
  }
  // The targets, repeated for the spread: 100 k at p = 256 (3 repetitions), 1 M at
  // p = 64 (one: each pass takes minutes on a shared machine).
  const std::vector<RawCase> candidates = {{RawMode::kStream, Order::kMorton, Loop::kTiled},
                                           {RawMode::kStream, Order::kMorton, Loop::kLightMajor}};
  benchmark::RegisterBenchmark("targets/100000/p:256", targets_benchmark, std::size_t{100000}, 256, candidates)
      ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->UseRealTime();
  benchmark::RegisterBenchmark("large/targets/1000000/p:64", targets_benchmark, std::size_t{1000000}, 64,
                               std::vector<RawCase>{candidates[0]})
      ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
  // End to end at 1 M and p = 256 (257 lights), then raw Embree on the same rays.
  benchmark::RegisterBenchmark("large/end_to_end/1000000/p:256", end_to_end_benchmark, std::size_t{1000000}, 256)
      ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
}

}  // namespace skyleaf::bench
