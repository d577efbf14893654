#include "skyleaf/report/exr.h"

#include "skyleaf/core/atomic_file.h"
#include "skyleaf/core/error.h"

// OpenEXR's and Imath's headers are not -Wconversion clean; when they are found
// through -I rather than -isystem (pkg-config), silence that for them alone.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#include <ImfChannelList.h>
#include <ImfDoubleAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStdIO.h>
#include <ImfStringAttribute.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <new>
#include <set>

namespace skyleaf {
namespace {

// Attributes that OpenEXR owns in single- or multi-part files but that may be of
// string type, so they are neither accepted as metadata nor reported as such.
const std::set<std::string>& reserved_names() {
  static const std::set<std::string> names = {"type", "name", "view", "version", "chunkCount",
                                              "tiles", "multiView", "preview"};
  return names;
}

std::vector<std::string> channel_names(int channels) {
  switch (channels) {
    case 1: return {"Y"};
    case 3: return {"R", "G", "B"};
    case 4: return {"R", "G", "B", "A"};
    default: break;
  }
  SKYLEAF_CHECK_MSG(false, "EXR images have 1, 3 or 4 channels, not " << channels);
  return {};
}

// Refuses a metadata name that is empty, repeated or already an attribute of the
// header (OpenEXR's standard ones); those are programming errors of the caller.
void check_metadata_name(const Imf::Header& header, const std::string& name,
                         std::set<std::string>& seen) {
  SKYLEAF_CHECK_MSG(!name.empty(), "empty EXR attribute name");
  SKYLEAF_CHECK_MSG(header.find(name) == header.end() && reserved_names().count(name) == 0,
                    "EXR attribute name '" << name << "' is reserved by OpenEXR");
  SKYLEAF_CHECK_MSG(seen.insert(name).second, "EXR attribute '" << name << "' given twice");
}

}  // namespace

void write_exr(const std::string& path, const FloatImage& image, const ExrMetadata& metadata) {
  SKYLEAF_CHECK_MSG(image.width >= 1 && image.height >= 1,
                    "EXR image must be at least 1x1, not " << image.width << "x" << image.height);
  const std::vector<std::string> names = channel_names(image.channels);
  const auto channels = static_cast<std::size_t>(image.channels);
  const auto width = static_cast<std::size_t>(image.width);
  const std::size_t expected = width * static_cast<std::size_t>(image.height) * channels;
  SKYLEAF_CHECK_MSG(image.pixels.size() == expected,
                    "FloatImage holds " << image.pixels.size() << " values for " << image.width
                                        << "x" << image.height << "x" << image.channels);
  // No output of skyleaf ever holds NaN or Inf: such a value is an upstream bug,
  // and finding it here, with its position, beats finding it in a viewer.
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const float v = image.pixels[i];
    SKYLEAF_CHECK_MSG(std::isfinite(v), "pixel (" << (i / channels) % width << ", "
                                                  << i / channels / width << ") channel "
                                                  << i % channels << " is " << v
                                                  << " in EXR image for '" << path << "'");
  }

  Imf::Header header(image.width, image.height);
  header.compression() = Imf::ZIP_COMPRESSION;
  header.lineOrder() = Imf::INCREASING_Y;  // row 0, the top, first
  for (const std::string& name : names) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
  std::set<std::string> seen;
  for (const auto& [name, value] : metadata.strings) {
    check_metadata_name(header, name, seen);
    header.insert(name, Imf::StringAttribute(value));
  }
  for (const auto& [name, value] : metadata.numbers) {
    check_metadata_name(header, name, seen);
    SKYLEAF_CHECK_MSG(std::isfinite(value), "EXR attribute '" << name << "' is " << value);
    header.insert(name, Imf::DoubleAttribute(value));
  }

  Imf::FrameBuffer frame;
  const std::size_t x_stride = sizeof(float) * channels;
  for (std::size_t c = 0; c < channels; ++c)
    frame.insert(names[c], Imf::Slice::Make(Imf::FLOAT, image.pixels.data() + c,
                                            IMATH_NAMESPACE::V2i(0, 0), image.width,
                                            image.height, x_stride, x_stride * width));

  write_file_atomically(path, [&](const std::string& temporary) {
    // Our own stream, because OpenEXR's file destructor swallows errors while it
    // writes the offset table; the stream's state still tells us.
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError("cannot create '" + temporary + "': " + std::strerror(errno));
    try {
      Imf::StdOFStream stream(out, temporary.c_str());
      Imf::OutputFile file(stream, header);
      file.setFrameBuffer(frame);
      file.writePixels(image.height);
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& e) {
      throw IoError("cannot write EXR '" + path + "': " + e.what());
    }
    out.close();
    if (!out) throw IoError("cannot write EXR '" + path + "' (disk full?)");
  });
}

FloatImage read_exr(const std::string& path, ExrMetadata* metadata) {
  try {
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    const IMATH_NAMESPACE::Box2i window = header.dataWindow();
    const std::int64_t w = std::int64_t{window.max.x} - window.min.x + 1;
    const std::int64_t h = std::int64_t{window.max.y} - window.min.y + 1;
    // Bounds a corrupt header's claim before it becomes an allocation.
    if (w < 1 || h < 1 || w * h > (std::int64_t{1} << 28))
      throw InputError("EXR '" + path + "' has an unsupported size " + std::to_string(w) + "x" +
                       std::to_string(h));

    const Imf::ChannelList& list = header.channels();
    std::vector<std::string> names;
    if (list.findChannel("R") && list.findChannel("G") && list.findChannel("B"))
      names = list.findChannel("A") ? channel_names(4) : channel_names(3);
    else if (list.findChannel("Y"))
      names = channel_names(1);
    else
      throw InputError("EXR '" + path + "' has neither a Y channel nor R, G and B channels");

    FloatImage image = make_float_image(static_cast<int>(w), static_cast<int>(h),
                                        static_cast<int>(names.size()));
    const std::size_t x_stride = sizeof(float) * names.size();
    Imf::FrameBuffer frame;
    for (std::size_t c = 0; c < names.size(); ++c)
      frame.insert(names[c], Imf::Slice::Make(Imf::FLOAT, image.pixels.data() + c, window,
                                              x_stride, x_stride * static_cast<std::size_t>(w)));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);

    const auto found = std::find_if(image.pixels.begin(), image.pixels.end(),
                                    [](float v) { return !std::isfinite(v); });
    if (found != image.pixels.end()) {
      const auto i = static_cast<std::size_t>(found - image.pixels.begin()) / names.size();
      throw InputError("EXR '" + path + "' holds a non-finite value at pixel (" +
                       std::to_string(i % static_cast<std::size_t>(w)) + ", " +
                       std::to_string(i / static_cast<std::size_t>(w)) + ")");
    }

    if (metadata != nullptr) {
      *metadata = ExrMetadata{};
      // Header iteration is in name order, which makes the result deterministic.
      for (auto it = header.begin(); it != header.end(); ++it) {
        if (reserved_names().count(it.name()) != 0) continue;
        if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
          metadata->strings.emplace_back(it.name(), s->value());
        else if (const auto* d = dynamic_cast<const Imf::DoubleAttribute*>(&it.attribute()))
          metadata->numbers.emplace_back(it.name(), d->value());
      }
    }
    return image;
  } catch (const InputError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError("cannot read EXR '" + path + "': " + e.what());
  }
}

}  // namespace skyleaf
