#pragma once
/// OpenEXR output of float images (and input, for tests and tools). This is the
/// only file of skyleaf that sees OpenEXR; everything else passes FloatImage.
#include "skyleaf/report/float_image.h"

#include <string>
#include <utility>
#include <vector>

namespace skyleaf {

/// Extra header attributes of an EXR file: provenance, units, parameters.
/// Names must be non-empty, unique across both lists, and not an attribute
/// OpenEXR itself writes ("channels", "compression", "dataWindow", …).
struct ExrMetadata {
  std::vector<std::pair<std::string, std::string>> strings;  ///< string attributes
  std::vector<std::pair<std::string, double>> numbers;       ///< double attributes
};

/// Writes `image` to `path` as a scan-line EXR with 32-bit FLOAT channels — "Y"
/// for 1 channel, "R","G","B" for 3, "R","G","B","A" for 4 — ZIP-compressed, with
/// each metadata entry as a string or double attribute. Row 0 is the top row.
/// Atomic: the file appears complete or not at all.
/// A non-finite pixel, a shape other than 1/3/4 channels of ≥ 1×1 pixels, or a
/// bad metadata name is a bug (std::logic_error); I/O failure throws IoError.
void write_exr(const std::string& path, const FloatImage& image, const ExrMetadata& metadata);

/// Reads an EXR file with a "Y" channel, or "R","G","B" (and "A"), of any pixel
/// type, as 32-bit floats; extra channels are ignored. Fills `metadata`, when
/// given, with every string and double attribute except OpenEXR's own, sorted by
/// name. Throws InputError naming the file when it cannot be read, has none of
/// those channel sets, or holds a NaN or infinite value.
FloatImage read_exr(const std::string& path, ExrMetadata* metadata = nullptr);

}  // namespace skyleaf
