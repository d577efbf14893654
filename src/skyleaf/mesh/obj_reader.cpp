// Wavefront OBJ reader: v and f (v, v/vt, v//vn, v/vt/vn, negative relative indices,
// polygons), g and o names, comments, CRLF and backslash continuation. Everything else
// (vt, vn, usemtl, mtllib, s, ...) is read past; materials never define leaves.
#include "skyleaf/core/error.h"
#include "skyleaf/core/utf8_text.h"
#include "skyleaf/mesh/mesh_io_internal.h"

#include <cmath>
#include <limits>
#include <set>
#include <string_view>
#include <unordered_map>

namespace skyleaf::mesh_io {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Splits a statement into whitespace-separated tokens; a '#' that starts a token starts
// a comment.
void tokenize(std::string_view line, std::vector<std::string_view>& tokens) {
  tokens.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    if (i >= line.size() || line[i] == '#') break;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    tokens.push_back(line.substr(start, i - start));
  }
}

// The rest of the statement after the keyword, trimmed: a g/o name may hold spaces.
std::string name_after_keyword(std::string_view line, std::string_view keyword) {
  std::size_t i = line.find(keyword) + keyword.size();
  std::size_t end = line.size();
  const std::size_t hash = line.find(" #", i);
  if (hash != std::string_view::npos) end = hash;
  while (i < end && is_space(line[i])) ++i;
  while (end > i && is_space(line[end - 1])) --end;
  return end > i ? std::string(line.substr(i, end - i)) : std::string("default");
}

class ObjParser {
 public:
  ObjParser(const std::string& path, RawMesh& raw) : path_(path), raw_(raw) {}

  std::string checked_name(std::string_view line, std::string_view keyword, uint32_t line_no) const {
    std::string name = name_after_keyword(line, keyword);
    check_utf8(name, path_ + ":" + std::to_string(line_no), "the '" + std::string(keyword) + "' name");
    return name;
  }

  void statement(std::string_view line, uint32_t line_no) {
    tokenize(line, tokens_);
    if (tokens_.empty()) return;
    const std::string_view key = tokens_[0];
    if (key == "v") {
      vertex(line_no);
    } else if (key == "f") {
      face(line_no);
    } else if (key == "g") {
      any_group_ = true;
      group_ = intern(checked_name(line, "g", line_no), groups_, raw_.group_names);
    } else if (key == "o") {
      any_object_ = true;
      object_ = intern(checked_name(line, "o", line_no), objects_, object_names_);
    } else if (key == "vt" || key == "vn" || key == "vp" || key == "usemtl" || key == "mtllib" || key == "s" ||
               key == "usemap" || key == "maplib" || key == "mg" || key == "lod") {
      // Attributes and materials: not needed to score leaves.
    } else if (ignored_.insert(std::string(key)).second) {
      raw_.warnings.push_back(path_ + ":" + std::to_string(line_no) + ": ignored '" + std::string(key) +
                              "' statements (not faces)");
    }
  }

  void finish() {
    const std::size_t nv = raw_.positions.size();
    for (std::size_t f = 0; f < raw_.face_count(); ++f)
      for (uint32_t c = raw_.face_start[f]; c < raw_.face_start[f + 1]; ++c)
        if (raw_.corners[c] >= nv)
          fail(path_, raw_.face_line[f], "face vertex index " + std::to_string(raw_.corners[c] + 1ull) +
                                             " is out of range; the file has " + std::to_string(nv) + " vertices");
    if (any_group_) {
      raw_.group_source = "obj groups";
    } else if (any_object_) {
      raw_.group_source = "obj objects";
      raw_.face_group = std::move(face_object_);
      raw_.group_names = std::move(object_names_);
    } else {
      raw_.face_group.clear();
      raw_.group_names.clear();
    }
  }

 private:
  static uint32_t intern(const std::string& name, std::unordered_map<std::string, uint32_t>& ids,
                         std::vector<std::string>& names) {
    const auto [it, inserted] = ids.emplace(name, static_cast<uint32_t>(names.size()));
    if (inserted) names.push_back(name);
    return it->second;
  }

  void vertex(uint32_t line_no) {
    if (tokens_.size() < 4) fail(path_, line_no, "vertex needs 3 coordinates (v x y z)");
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      const std::string_view t = tokens_[static_cast<std::size_t>(k) + 1];
      if (!parse_double(t, p[k]))
        fail(path_, line_no, "vertex coordinate '" + std::string(t) + "' is not a number");
      if (!std::isfinite(p[k]))
        fail(path_, line_no, "vertex " + std::to_string(raw_.positions.size() + 1) + " has a non-finite coordinate '" +
                                 std::string(t) + "'; expected a finite number");
    }
    if (raw_.positions.size() >= std::numeric_limits<uint32_t>::max())
      fail(path_, line_no, "more than 2^32 − 1 vertices");
    raw_.positions.push_back(p);
  }

  void face(uint32_t line_no) {
    const auto nv = static_cast<int64_t>(raw_.positions.size());
    for (std::size_t i = 1; i < tokens_.size(); ++i) {
      const std::string_view t = tokens_[i];
      // v, v/vt, v//vn or v/vt/vn: only v is used, the others must be integers or empty.
      const std::size_t s1 = t.find('/');
      const std::string_view v = t.substr(0, s1);
      int64_t index = 0, other = 0;
      bool ok = parse_int(v, index);
      if (ok && s1 != std::string_view::npos) {
        const std::string_view rest = t.substr(s1 + 1);
        const std::size_t s2 = rest.find('/');
        const std::string_view vt = rest.substr(0, s2);
        ok = vt.empty() ? s2 != std::string_view::npos : parse_int(vt, other);
        if (ok && s2 != std::string_view::npos) ok = parse_int(rest.substr(s2 + 1), other);
      }
      if (!ok) fail(path_, line_no, "face corner '" + std::string(t) + "' is not v, v/vt, v//vn or v/vt/vn");
      if (index == 0) fail(path_, line_no, "face vertex index 0 is out of range; OBJ indices start at 1");
      if (index < 0) {
        // Relative: −1 is the last vertex defined so far.
        if (index < -nv)  // not −index > nv: −INT64_MIN overflows
          fail(path_, line_no, "face vertex index " + std::to_string(index) + " is out of range; only " +
                                   std::to_string(nv) + " vertices are defined before it");
        index += nv;
      } else {
        // Absolute indices are checked against the whole file in finish().
        index -= 1;
        if (index >= static_cast<int64_t>(std::numeric_limits<uint32_t>::max()))
          fail(path_, line_no, "face vertex index " + std::string(v) + " is out of range");
      }
      raw_.corners.push_back(static_cast<uint32_t>(index));
    }
    raw_.face_start.push_back(static_cast<uint32_t>(raw_.corners.size()));
    raw_.face_line.push_back(line_no);
    if (group_ == kNone) group_ = intern("default", groups_, raw_.group_names);
    if (object_ == kNone) object_ = intern("default", objects_, object_names_);
    raw_.face_group.push_back(group_);
    face_object_.push_back(object_);
  }

  static constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
  const std::string& path_;
  RawMesh& raw_;
  std::vector<std::string_view> tokens_;
  std::unordered_map<std::string, uint32_t> groups_, objects_;
  std::vector<std::string> object_names_;
  std::vector<uint32_t> face_object_;
  uint32_t group_ = kNone, object_ = kNone;
  bool any_group_ = false, any_object_ = false;
  std::set<std::string> ignored_;
};

}  // namespace

RawMesh read_obj(const std::string& path, const std::string& text) {
  RawMesh raw;
  ObjParser parser(path, raw);
  std::string joined;  // a statement continued over lines with a trailing backslash
  uint32_t line_no = 0, first_line = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    std::string_view line(text.data() + pos, eol - pos);
    pos = eol + 1;
    if (++line_no == 0) fail(path, 0, "more than 2^32 lines");
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!line.empty() && line.back() == '\\') {
      if (joined.empty()) first_line = line_no;
      joined.append(line.substr(0, line.size() - 1)).push_back(' ');
      continue;
    }
    if (!joined.empty()) {
      joined.append(line);
      parser.statement(joined, first_line);
      joined.clear();
    } else {
      parser.statement(line, line_no);
    }
  }
  if (!joined.empty()) parser.statement(joined, first_line);
  parser.finish();
  return raw;
}

}  // namespace skyleaf::mesh_io
