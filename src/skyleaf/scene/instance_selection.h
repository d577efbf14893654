#pragma once
/// `--instances LIST`: which copies of a scene receive, by 0-based instance index, as a
/// comma-separated list of indices and inclusive ranges ("3-5,8"). The index is the row of
/// each mesh's instance table, so in a scene whose foliage and trunk share one table,
/// `--instances 3` is the whole fourth tree. A mesh without a table is instance 0.
#include "skyleaf/scene/scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace skyleaf {

/// Per-instance flags, index → selected, for indices below `count`; indices at or above
/// `count` are refused. InputError naming the list for a bad token, an empty or reversed
/// range, or an index out of range.
std::vector<uint8_t> parse_instance_list(const std::string& list, std::size_t count);

/// Clears `receiver` (per triangle of the flattened scene) outside the listed instances.
/// An empty list keeps every instance. InputError as parse_instance_list, and when the
/// selection leaves no receiver triangle.
void select_instances(const SceneLayout& layout, const std::string& list, std::vector<uint8_t>& receiver);

}  // namespace skyleaf
