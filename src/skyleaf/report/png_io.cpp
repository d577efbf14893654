#include "skyleaf/report/png_io.h"

#include "skyleaf/core/atomic_file.h"
#include "skyleaf/core/error.h"

#include <png.h>

#include <cstdint>
#include <string>
#include <vector>

namespace skyleaf {
namespace {

// libpng's simplified API reports errors through the png_image instead of
// longjmp, so no C++ object lives across a setjmp and none of it prints.
struct PngImage {
  png_image image{};
  PngImage() { image.version = PNG_IMAGE_VERSION; }
  ~PngImage() { png_image_free(&image); }
  PngImage(const PngImage&) = delete;
  PngImage& operator=(const PngImage&) = delete;
  std::string message() const { return image.message[0] != '\0' ? image.message : "unknown error"; }
};

}  // namespace

void write_png(const std::string& path, const RgbImage& image) {
  SKYLEAF_CHECK_MSG(image.width >= 1 && image.height >= 1,
                    "PNG image must be at least 1x1, not " << image.width << "x" << image.height);
  SKYLEAF_CHECK(image.rgb.size() ==
                static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3);
  write_file_atomically(path, [&](const std::string& temporary) {
    PngImage png;
    png.image.width = static_cast<png_uint_32>(image.width);
    png.image.height = static_cast<png_uint_32>(image.height);
    png.image.format = PNG_FORMAT_RGB;
    if (png_image_write_to_file(&png.image, temporary.c_str(), 0, image.rgb.data(),
                                static_cast<png_int_32>(image.width) * 3, nullptr) == 0)
      throw IoError("cannot write PNG '" + path + "': " + png.message());
  });
}

RgbImage read_png(const std::string& path) {
  PngImage png;
  if (png_image_begin_read_from_file(&png.image, path.c_str()) == 0)
    throw InputError("cannot read PNG '" + path + "': " + png.message());
  const png_uint_32 format = png.image.format;
  if ((format & PNG_FORMAT_FLAG_COLOR) == 0 || (format & PNG_FORMAT_FLAG_LINEAR) != 0 ||
      (format & PNG_FORMAT_FLAG_COLORMAP) != 0)
    throw InputError("PNG '" + path + "' is not 8-bit RGB or RGBA (grey, palette or 16-bit)");
  // Bounds a corrupt header's claim before it becomes an allocation.
  if (static_cast<std::uint64_t>(png.image.width) * png.image.height > (std::uint64_t{1} << 28))
    throw InputError("PNG '" + path + "' is too large: " + std::to_string(png.image.width) + "x" +
                     std::to_string(png.image.height));

  // Read RGBA as RGBA and drop alpha ourselves: asking libpng for RGB would
  // composite onto a background and change the stored colours.
  const bool alpha = (format & PNG_FORMAT_FLAG_ALPHA) != 0;
  png.image.format = alpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;
  const int components = alpha ? 4 : 3;
  std::vector<std::uint8_t> buffer(PNG_IMAGE_SIZE(png.image));
  if (png_image_finish_read(&png.image, nullptr, buffer.data(), 0, nullptr) == 0)
    throw InputError("cannot read PNG '" + path + "': " + png.message());

  RgbImage image = make_rgb_image(static_cast<int>(png.image.width),
                                  static_cast<int>(png.image.height));
  const std::size_t pixels = image.rgb.size() / 3;
  for (std::size_t i = 0; i < pixels; ++i)
    for (std::size_t c = 0; c < 3; ++c)
      image.rgb[i * 3 + c] = buffer[i * static_cast<std::size_t>(components) + c];
  return image;
}

}  // namespace skyleaf
