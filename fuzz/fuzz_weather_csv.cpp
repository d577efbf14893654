// libFuzzer target: the CSV weather reader, with and without a time zone and
// --skip-missing, and with DIRINT (times, closure, the Erbs and DIRINT splits and the
// night check all run).
#include "fuzz_check.h"
#include "weather_check.h"

#include "skyleaf/weather/csv_weather.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace skyleaf;
  const std::string name = "fuzz_weather.csv";
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (int variant = 0; variant < 3; ++variant) {
    fuzz::expect_clean(name, [&] {
      CsvWeatherOptions o;
      o.site = {41.98, -87.92, 201.0};
      o.time_zone = variant ? "Etc/GMT+6" : "";
      o.skip_missing = variant == 1;
      o.decomposition = variant == 2 ? DecompositionModel::kDirint : DecompositionModel::kErbs;
      const std::string broken = fuzz::weather_inconsistency(parse_csv_weather(text, name, o));
      if (!broken.empty()) fuzz::violated("weather_csv", broken);
    });
  }
  return 0;
}
