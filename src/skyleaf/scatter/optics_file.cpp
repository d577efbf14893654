// The checks both forms of the optics file share (optics_file_internal.h), and the
// reader that picks the form from the extension.
#include "skyleaf/scatter/optics_file_internal.h"

#include "skyleaf/core/error.h"
#include "skyleaf/core/name_pattern.h"
#include "skyleaf/core/text_file.h"
#include "skyleaf/scatter/optics_defaults.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <regex>
#include <sstream>

namespace skyleaf {
namespace optics_detail {
namespace {

// Shares within this of 1 add up to 1 (0.5 + 0.5 written as 0.5000000001 is a typo
// worth refusing; 1e-9 is far below any share a file would give).
constexpr double kShareSumSlack = 1e-9;

std::string band_list(const OpticsFile& file) {
  std::string out;
  for (const OpticsBand& b : file.bands) out += (out.empty() ? "" : ", ") + b.name;
  return out;
}

std::string number(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

bool valid_band_name(const std::string& name) {
  if (name.empty() || name.size() > 32) return false;
  return std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
  });
}

}  // namespace

void add_band(OpticsFile& file, const BandDraft& d) {
  if (!valid_band_name(d.name))
    throw InputError(d.where + ": band name '" + d.name +
                     "': expected 1 to 32 letters, digits, '-' or '_' (it names output columns)");
  for (const OpticsBand& b : file.bands)
    if (b.name == d.name) throw InputError(d.where + ": band '" + d.name + "' twice (first at " + b.where + ")");
  OpticsBand band;
  band.name = d.name;
  band.where = d.where;
  const BuiltinBand* builtin = find_builtin_band(d.name);
  band.builtin = builtin != nullptr;
  if (d.nm_min.has_value() != d.nm_max.has_value())
    throw InputError(d.range_where + ": band '" + d.name + "': give both ends of the wavelength range or neither");
  if (d.nm_min) {
    if (!(std::isfinite(*d.nm_min) && std::isfinite(*d.nm_max) && *d.nm_min > 0.0 && *d.nm_min < *d.nm_max))
      throw InputError(d.range_where + ": band '" + d.name + "': wavelength range " + number(*d.nm_min) + " to " +
                       number(*d.nm_max) + " nm: expected finite 0 < min < max");
    band.nm_min = *d.nm_min;
    band.nm_max = *d.nm_max;
  } else if (builtin) {
    band.nm_min = builtin->nm_min;
    band.nm_max = builtin->nm_max;
  }
  if (d.share) {
    if (!(std::isfinite(*d.share) && *d.share > 0.0 && *d.share <= 1.0))
      throw InputError(d.share_where + ": band '" + d.name + "': share " + number(*d.share) +
                       ": expected a share of the incoming shortwave > 0 and <= 1");
    band.share = *d.share;
  } else if (builtin && !d.nm_min) {
    band.share = builtin->share;
    band.share_default = true;
  } else if (builtin) {
    throw InputError(d.range_where + ": band '" + d.name +
                     "': a changed wavelength range needs its share (the built-in share is of " +
                     number(builtin->nm_min) + "-" + number(builtin->nm_max) + " nm)");
  } else {
    throw InputError(d.where + ": band '" + d.name + "' is not built in (" + builtin_band_names() +
                     "): give its share of the incoming shortwave");
  }
  file.bands.push_back(band);
}

std::size_t band_index(const OpticsFile& file, const std::string& name, const std::string& where) {
  for (std::size_t i = 0; i < file.bands.size(); ++i)
    if (file.bands[i].name == name) return i;
  throw InputError(where + ": unknown band '" + name + "' (bands of this file: " +
                   (file.bands.empty() ? std::string("none") : band_list(file)) + ")");
}

bool parse_side(const std::string& text, bool& front, bool& back) {
  front = text == "front" || text == "both";
  back = text == "back" || text == "both";
  return front || back;
}

void check_leaf_pattern(const std::string& pattern, const std::string& where) {
  if (pattern.empty()) throw InputError(where + ": the leaf pattern is empty (leave the selector out for any leaf)");
  compile_name_pattern(pattern, where, "leaf pattern");
}

int64_t check_instance(double value, const std::string& where) {
  if (!(std::isfinite(value) && value >= 0.0 && value <= 4e9 && std::floor(value) == value))
    throw InputError(where + ": instance " + number(value) + ": expected a whole number >= 0 (a 0-based table row)");
  return static_cast<int64_t>(value);
}

void set_side(SidesDraft& sides, bool front, const SideOptics& optics, const std::string& where) {
  std::optional<SideOptics>& slot = front ? sides.front : sides.back;
  std::string& slot_where = front ? sides.front_where : sides.back_where;
  if (sides.typical) throw InputError(where + ": this band is already 'typical' at " + sides.where);
  if (slot) throw InputError(where + ": the " + std::string(front ? "front" : "back") + " face of this band twice (first at " + slot_where + ")");
  slot = optics;
  slot_where = where;
  if (sides.where.empty()) sides.where = where;
}

OpticsEntry finish_entry(const OpticsFile& file, EntryDraft&& draft, bool typical_allowed) {
  OpticsEntry entry;
  entry.select = draft.select;
  entry.where = draft.where;
  for (std::size_t i = 0; i < file.bands.size(); ++i) {
    SidesDraft& d = draft.bands[i];
    const std::string& band = file.bands[i].name;
    BandSides sides;
    sides.where = d.where;
    if (d.where.empty())
      throw InputError(draft.where + ": gives nothing for band '" + band +
                       "' (every entry gives every band of the file: " + band_list(file) + ")");
    if (d.typical) {
      const BuiltinBand* builtin = find_builtin_band(band);
      if (!typical_allowed)
        throw InputError(d.where + ": 'typical' is a green leaf's; give the other organs' own values");
      if (!builtin)
        throw InputError(d.where + ": band '" + band + "' has no typical values (only " + builtin_band_names() + " have)");
      sides.front = sides.back = builtin->leaf;
      sides.typical = true;
    } else {
      if (!d.front || !d.back)
        throw InputError(d.where + ": band '" + band + "' gives the " + (d.front ? "front" : "back") +
                         " face but not the " + (d.front ? "back" : "front") + " (give both, or side both)");
      check_side_optics(*d.front, d.front_where);
      check_side_optics(*d.back, d.back_where);
      sides.front = *d.front;
      sides.back = *d.back;
    }
    entry.bands.push_back(sides);
  }
  return entry;
}

void finish_ground(OpticsFile& file, const std::vector<std::optional<double>>& albedo,
                   const std::vector<std::string>& wheres, const std::string& name) {
  file.ground_albedo.assign(file.bands.size(), 0.0);
  file.ground_default.assign(file.bands.size(), 0);
  for (std::size_t i = 0; i < file.bands.size(); ++i) {
    const std::string& band = file.bands[i].name;
    if (!albedo[i]) {
      const BuiltinBand* builtin = find_builtin_band(band);
      if (!builtin)
        throw InputError(name + ": ground: no albedo for band '" + band + "' (only " + builtin_band_names() +
                         " have a default)");
      file.ground_albedo[i] = builtin->soil_albedo;
      file.ground_default[i] = 1;
      continue;
    }
    const double a = *albedo[i];
    if (!(std::isfinite(a) && a >= 0.0 && a <= 1.0))
      throw InputError(wheres[i] + ": ground albedo " + number(a) + " for band '" + band + "': expected 0 to 1");
    file.ground_albedo[i] = a;
  }
}

void finish_bands(const OpticsFile& file, const std::string& name) {
  if (file.bands.empty()) throw InputError(name + ": no band (give at least one: " + builtin_band_names() + ", or your own)");
  // The heaviest set of bands with pairwise disjoint ranges (weighted interval
  // scheduling): a disjoint set is light that cannot be counted twice, so its shares
  // must not add past the whole. Bands without a range may overlap anything.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < file.bands.size(); ++i)
    if (file.bands[i].has_range()) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::make_pair(file.bands[a].nm_max, a) < std::make_pair(file.bands[b].nm_max, b);
  });
  std::vector<double> best(order.size() + 1, 0.0);
  std::vector<std::vector<std::size_t>> chosen(order.size() + 1);
  for (std::size_t k = 1; k <= order.size(); ++k) {
    const OpticsBand& b = file.bands[order[k - 1]];
    std::size_t p = k - 1;  // bands before k (in end order) that end at or before b starts
    while (p > 0 && file.bands[order[p - 1]].nm_max > b.nm_min) --p;
    const double with = best[p] + b.share;
    if (with > best[k - 1]) {
      best[k] = with;
      chosen[k] = chosen[p];
      chosen[k].push_back(order[k - 1]);
    } else {
      best[k] = best[k - 1];
      chosen[k] = chosen[k - 1];
    }
  }
  if (best.back() > 1.0 + kShareSumSlack) {
    std::string names;
    for (std::size_t i : chosen.back()) names += (names.empty() ? "" : " + ") + file.bands[i].name;
    throw InputError(name + ": bands " + names + " do not overlap but their shares add to " + number(best.back()) +
                     ", more than the whole incoming shortwave (1)");
  }
}

}  // namespace optics_detail

OpticsFile read_optics_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".json" && ext != ".csv") throw InputError(path + ": an optics file must end in .json or .csv (docs/optics.md)");
  const std::string text = read_text_file(path, "the optics file");
  return ext == ".json" ? parse_optics_json(text, path) : parse_optics_csv(text, path);
}

}  // namespace skyleaf
