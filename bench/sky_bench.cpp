// Sky generation cost against p and n (Google Benchmark). The headline case is the
// largest sky skyleaf makes: p = 65536 over a whole summer day at n = 1000.
#include "skyleaf/sky/sky.h"

#include <benchmark/benchmark.h>

namespace skyleaf {
namespace {

SkyConditions summer_day(int steps) {
  SkyConditions c;
  c.model = parse_sky_model("cie:12");
  c.site = {51.97, 5.67, 0.0};
  c.timing = SunTiming::kSpan;
  c.from = parse_utc_time("2026-06-21T00:00Z");
  c.to = parse_utc_time("2026-06-22T00:00Z");
  c.steps = steps;
  return c;
}

void BM_SkyDay(benchmark::State& state) {
  const SkyConditions c = summer_day(static_cast<int>(state.range(1)));
  DiscretizeOptions o;
  o.lights = static_cast<int>(state.range(0));
  std::size_t lights = 0;
  for (auto _ : state) {
    const Sky sky = make_sky(c, o);
    lights = sky.lights.size();
    benchmark::DoNotOptimize(sky.lights.data());
  }
  state.counters["lights"] = static_cast<double>(lights);
}
BENCHMARK(BM_SkyDay)
    ->ArgsProduct({{256, 4096, 65536}, {10, 100, 1000}})
    ->ArgNames({"p", "n"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
}  // namespace skyleaf
