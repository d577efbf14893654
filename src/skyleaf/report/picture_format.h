#pragma once
/// The file formats a picture can be saved in, and how a command picks one: an
/// explicit --format, else the file name's extension, else PNG.
#include <string>

namespace skyleaf {

enum class PictureFormat {
  kPng,  ///< raster, 8-bit RGB
  kSvg,  ///< vector (raster only where the data is a raster, as a sky map)
  kPdf,  ///< vector, one page
};

/// "png", "svg" or "pdf" (case-insensitive); anything else throws InputError
/// listing the three.
PictureFormat parse_picture_format(const std::string& name);

/// The extension without the dot: "png", "svg", "pdf".
const char* picture_extension(PictureFormat format);

/// The format to save `path` in. `flag` is the --format value ("" = not given):
/// it wins, but must agree with an extension of ours on `path` (out.pdf saved as
/// SVG would confuse every viewer). Without it, `path`'s extension .png, .svg or
/// .pdf decides, and a path without an extension (or "") is PNG; any other
/// extension throws InputError asking for --format.
PictureFormat choose_picture_format(const std::string& flag, const std::string& path);

}  // namespace skyleaf
