#include "skyleaf/report/picture_format.h"

#include "skyleaf/core/error.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace skyleaf {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool known(const std::string& name, PictureFormat& out) {
  for (const PictureFormat f : {PictureFormat::kPng, PictureFormat::kSvg, PictureFormat::kPdf})
    if (lower(name) == picture_extension(f)) {
      out = f;
      return true;
    }
  return false;
}

}  // namespace

PictureFormat parse_picture_format(const std::string& name) {
  PictureFormat f = PictureFormat::kPng;
  if (!known(name, f)) throw InputError("--format '" + name + "' is not a picture format: give png, svg or pdf");
  return f;
}

const char* picture_extension(PictureFormat format) {
  switch (format) {
    case PictureFormat::kSvg: return "svg";
    case PictureFormat::kPdf: return "pdf";
    case PictureFormat::kPng: break;
  }
  return "png";
}

PictureFormat choose_picture_format(const std::string& flag, const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  if (!extension.empty()) extension.erase(0, 1);  // the dot
  PictureFormat from_name = PictureFormat::kPng;
  const bool named = known(extension, from_name);
  if (!flag.empty()) {
    const PictureFormat f = parse_picture_format(flag);
    if (named && f != from_name)
      throw InputError("--format " + lower(flag) + " disagrees with the file name '" + path + "'");
    return f;
  }
  if (named || extension.empty()) return from_name;
  throw InputError("cannot tell the picture format of '" + path + "' from its extension: name it .png, .svg or "
                   ".pdf, or give --format png|svg|pdf");
}

}  // namespace skyleaf
