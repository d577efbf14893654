// libFuzzer target: the EPW weather reader, with and without --skip-missing.
#include "fuzz_check.h"
#include "weather_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace skyleaf;
  const std::string name = "fuzz.epw";
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (bool skip : {false, true}) {
    fuzz::expect_clean(name, [&] {
      EpwOptions options;
      options.skip_missing = skip;
      const std::string broken = fuzz::weather_inconsistency(parse_epw(text, name, options));
      if (!broken.empty()) fuzz::violated("epw", broken);
    });
  }
  return 0;
}
