// libFuzzer target: the lights-file reader (lights.csv of a sky directory).
#include "fuzz_check.h"
#include "lights_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace skyleaf;
  const std::string name = "fuzz_lights.csv";
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_clean(name, [&] {
    const std::string broken = fuzz::lights_inconsistency(parse_lights_csv(text, name), name);
    if (!broken.empty()) fuzz::violated("lights", broken);
  });
  return 0;
}
