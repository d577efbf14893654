#pragma once
/// PNG output of 8-bit RGB images (and input, for tests and tools). This is the
/// only file of skyleaf that sees libpng.
#include "skyleaf/report/rgb_image.h"

#include <string>

namespace skyleaf {

/// Writes `image` (≥ 1×1 pixels) to `path` as an 8-bit RGB PNG. Atomic: the file
/// appears complete or not at all. Throws IoError when it cannot be written.
void write_png(const std::string& path, const RgbImage& image);

/// Reads an 8-bit RGB or RGBA PNG. Alpha is dropped, not composited; a file that
/// declares a gamma other than sRGB's is converted to sRGB by libpng.
/// Throws InputError naming the file when it cannot be opened, is not a PNG, is
/// truncated or corrupt, or is of another kind (grey, palette, 16-bit).
RgbImage read_png(const std::string& path);

}  // namespace skyleaf
