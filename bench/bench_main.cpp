// main() of skyleaf_bench. Without a filter, the benchmarks named large/... (the 1 M
// triangle canopy, tens of minutes on 2 cores) are left out; select them explicitly,
// e.g. --benchmark_filter='^large/'. bench/run.sh wraps this.
#include <benchmark/benchmark.h>

#include <string>

namespace skyleaf::bench {
void register_ray_benchmarks();
void register_build_benchmarks();
}  // namespace skyleaf::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  skyleaf::bench::register_build_benchmarks();
  skyleaf::bench::register_ray_benchmarks();
  const std::string filter = benchmark::GetBenchmarkFilter();
  if (filter.empty() || filter == "." || filter == "all") benchmark::SetBenchmarkFilter("-^large/");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
