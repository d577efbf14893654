// libFuzzer target: the virtual-sensor file (name,x,y,z,nx,ny,nz[,x2,y2,z2,points]).
#include "fuzz_check.h"
#include "scene_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace skyleaf;
  const std::string name = "fuzz_sensors.csv";
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_clean(name, [&] {
    const std::string broken = fuzz::sensors_inconsistency(parse_sensor_csv(text, name));
    if (!broken.empty()) fuzz::violated("sensors", broken);
  });
  return 0;
}
