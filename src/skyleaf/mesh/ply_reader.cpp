// PLY reader: ascii, binary_little_endian and binary_big_endian. Reads vertex x, y, z
// (any numeric type, any property order) and red/green/blue; face vertex_indices (or
// vertex_index) lists with any integer count and index types, and leaf_id / organ_id;
// skips every other property and element. Declared counts are checked against the
// file size before anything is reserved, so a lying header cannot cause a huge
// allocation, and every read is bounds-checked; data after the last declared element
// is an error (a count too small), not silently dropped.
#include "skyleaf/core/error.h"
#include "skyleaf/core/utf8_text.h"
#include "skyleaf/mesh/mesh_io_internal.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

namespace skyleaf::mesh_io {
namespace {

enum class Type { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };
enum class Format { kAscii, kBinaryLittle, kBinaryBig };

std::optional<Type> parse_type(std::string_view s) {
  if (s == "char" || s == "int8") return Type::kInt8;
  if (s == "uchar" || s == "uint8") return Type::kUint8;
  if (s == "short" || s == "int16") return Type::kInt16;
  if (s == "ushort" || s == "uint16") return Type::kUint16;
  if (s == "int" || s == "int32") return Type::kInt32;
  if (s == "uint" || s == "uint32") return Type::kUint32;
  if (s == "float" || s == "float32") return Type::kFloat32;
  if (s == "double" || s == "float64") return Type::kFloat64;
  return std::nullopt;
}

std::size_t type_size(Type t) {
  switch (t) {
    case Type::kInt8: case Type::kUint8: return 1;
    case Type::kInt16: case Type::kUint16: return 2;
    case Type::kInt32: case Type::kUint32: case Type::kFloat32: return 4;
    case Type::kFloat64: return 8;
  }
  return 1;
}

bool is_integer(Type t) { return t != Type::kFloat32 && t != Type::kFloat64; }

struct Property {
  std::string name;
  Type type = Type::kFloat32;
  bool is_list = false;
  Type count_type = Type::kUint8;
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
  uint32_t line = 0;
};

// What a property of the vertex or face element is used for.
enum class Role { kSkip, kX, kY, kZ, kRed, kGreen, kBlue, kCorners, kLeafId, kExtra };

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

// A value as read: integers exactly, floats as double.
struct Value {
  int64_t i = 0;
  double d = 0.0;
};

// Reads the data section: the elements in header order, ASCII or binary.
class BodyReader {
 public:
  BodyReader(const std::string& path, const std::string& bytes, std::size_t begin, Format format, uint32_t first_line)
      : path_(path), p_(bytes.data() + begin), end_(bytes.data() + bytes.size()), format_(format), line_(first_line) {}

  // Positions the reader on element `index` (0-based) of `element`: for ASCII, the next
  // non-blank line. Fails when the file ends first.
  void begin_element(const Element& element, uint64_t index) {
    index_ = index;
    element_ = &element;
    if (format_ != Format::kAscii) return;
    for (;;) {
      while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r')) ++p_;
      if (p_ < end_ && *p_ == '\n') {
        ++p_;
        ++line_;
        continue;
      }
      break;
    }
    if (p_ == end_) truncated();
    element_line_ = line_;
  }

  // Ends the element: for ASCII, the rest of the line must be blank.
  void end_element() {
    if (format_ != Format::kAscii) return;
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r')) ++p_;
    if (p_ < end_ && *p_ != '\n')
      fail(path_, line_, where() + " has more values than the " + std::to_string(element_->properties.size()) +
                             " properties the header declares");
  }

  Value read(Type type) {
    Value v;
    if (format_ == Format::kAscii) {
      const std::string_view t = token();
      const bool ok = is_integer(type) ? parse_int(t, v.i) : parse_double(t, v.d);
      if (!ok)
        fail(path_, line_, where() + ": '" + std::string(t) + "' is not " +
                               (is_integer(type) ? "an integer" : "a number"));
      if (is_integer(type)) v.d = static_cast<double>(v.i);
      return v;
    }
    const std::size_t n = type_size(type);
    if (static_cast<std::size_t>(end_ - p_) < n) truncated();
    unsigned char b[8];
    std::memcpy(b, p_, n);
    p_ += n;
    if ((format_ == Format::kBinaryBig) != host_big_endian())
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (type) {
      case Type::kInt8: { int8_t x; std::memcpy(&x, b, 1); v.i = x; break; }
      case Type::kUint8: v.i = b[0]; break;
      case Type::kInt16: { int16_t x; std::memcpy(&x, b, 2); v.i = x; break; }
      case Type::kUint16: { uint16_t x; std::memcpy(&x, b, 2); v.i = x; break; }
      case Type::kInt32: { int32_t x; std::memcpy(&x, b, 4); v.i = x; break; }
      case Type::kUint32: { uint32_t x; std::memcpy(&x, b, 4); v.i = x; break; }
      case Type::kFloat32: { float x; std::memcpy(&x, b, 4); v.d = x; return v; }
      case Type::kFloat64: { std::memcpy(&v.d, b, 8); return v; }
    }
    v.d = static_cast<double>(v.i);
    return v;
  }

  // A list's length, checked against what is left of the file before it is read.
  uint64_t read_count(Type count_type, Type item_type) {
    const Value v = read(count_type);
    if (v.i < 0) fail(path_, line_, where() + ": negative list length " + std::to_string(v.i));
    const auto n = static_cast<uint64_t>(v.i);
    const uint64_t left = static_cast<uint64_t>(end_ - p_);
    const uint64_t min_item = format_ == Format::kAscii ? 2 : type_size(item_type);
    if (n > (left + 1) / min_item) truncated();
    return n;
  }

  // "vertex 12 (0-based)": the element being read, as PLY counts them.
  std::string where() const {
    std::string s = element_->name + " " + std::to_string(index_);
    s += format_ == Format::kAscii ? " (0-based)" : " (element index, 0-based)";
    return s;
  }
  std::size_t line() const { return format_ == Format::kAscii ? element_line_ : 0; }
  /// The line of the next non-blank character (ASCII), 0 for binary.
  std::size_t line_after() const {
    if (format_ != Format::kAscii) return 0;
    std::size_t line = line_;
    for (const char* q = p_; q < end_ && (*q == ' ' || *q == '\t' || *q == '\r' || *q == '\n'); ++q) line += *q == '\n';
    return line;
  }
  std::size_t bytes_left() const { return static_cast<std::size_t>(end_ - p_); }
  bool only_blank_left() const {
    for (const char* q = p_; q < end_; ++q)
      if (*q != ' ' && *q != '\t' && *q != '\r' && *q != '\n') return false;
    return true;
  }

  [[noreturn]] void truncated() const {
    fail(path_, format_ == Format::kAscii ? line_ : 0,
         "file ends inside " + where() + " of the " + std::to_string(element_->count) + " the header declares" +
             " (truncated file?)");
  }

 private:
  static bool host_big_endian() {
    const uint16_t one = 1;
    unsigned char b;
    std::memcpy(&b, &one, 1);
    return b == 0;
  }

  std::string_view token() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r')) ++p_;
    if (p_ == end_) truncated();
    if (*p_ == '\n')
      fail(path_, line_, where() + " has fewer values than the properties the header declares");
    const char* start = p_;
    while (p_ < end_ && *p_ != ' ' && *p_ != '\t' && *p_ != '\r' && *p_ != '\n') ++p_;
    return std::string_view(start, static_cast<std::size_t>(p_ - start));
  }

  const std::string& path_;
  const char* p_;
  const char* end_;
  Format format_;
  uint32_t line_;
  std::size_t element_line_ = 0;
  uint64_t index_ = 0;
  const Element* element_ = nullptr;
};

struct Header {
  Format format = Format::kAscii;
  std::vector<Element> elements;
  std::size_t body_begin = 0;
  uint32_t body_line = 0;  // 1-based line of the first data line (ASCII)
};

Header read_header(const std::string& path, const std::string& bytes, RawMesh& raw) {
  Header h;
  std::size_t pos = 0;
  uint32_t line_no = 0;
  bool format_seen = false, ended = false;
  while (!ended) {
    const std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) {
      if (line_no == 0) fail(path, 0, "not a PLY file (the first line is not 'ply')");
      fail(path, 0, "the PLY header has no end_header line (truncated file?)");
    }
    const std::string_view line(bytes.data() + pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    const std::vector<std::string_view> t = split(line);
    if (line_no == 1) {
      if (t.size() != 1 || t[0] != "ply") fail(path, 0, "not a PLY file (the first line is not 'ply')");
      continue;
    }
    if (t.empty()) continue;
    const std::string_view key = t[0];
    if (key == "format") {
      if (t.size() < 2) fail(path, line_no, "format line without a format");
      if (t[1] == "ascii") h.format = Format::kAscii;
      else if (t[1] == "binary_little_endian") h.format = Format::kBinaryLittle;
      else if (t[1] == "binary_big_endian") h.format = Format::kBinaryBig;
      else fail(path, line_no, "unknown PLY format '" + std::string(t[1]) +
                                   "'; expected ascii, binary_little_endian or binary_big_endian");
      format_seen = true;
    } else if (key == "comment") {
      // write_scored_ply's leaf names: "comment leaf_name <id> <name>".
      int64_t id = 0;
      if (t.size() >= 4 && t[1] == "leaf_name" && parse_int(t[2], id)) {
        const std::size_t start = static_cast<std::size_t>(t[3].data() - line.data());
        std::string_view name = line.substr(start);
        while (!name.empty() && (name.back() == ' ' || name.back() == '\r' || name.back() == '\t')) name.remove_suffix(1);
        check_utf8(name, path + ":" + std::to_string(line_no), "the leaf name");
        raw.id_names[id] = std::string(name);
      }
    } else if (key == "obj_info") {
    } else if (key == "element") {
      int64_t count = 0;
      if (t.size() != 3 || !parse_int(t[2], count) || count < 0)
        fail(path, line_no, "expected 'element <name> <count>' with a count >= 0");
      for (const Element& e : h.elements)
        if (e.name == t[1]) fail(path, line_no, "element '" + std::string(t[1]) + "' is declared twice");
      h.elements.push_back(Element{std::string(t[1]), static_cast<uint64_t>(count), {}, line_no});
    } else if (key == "property") {
      if (h.elements.empty()) fail(path, line_no, "property before any element");
      Property prop;
      std::optional<Type> type, count_type;
      if (t.size() == 5 && t[1] == "list") {
        count_type = parse_type(t[2]);
        type = parse_type(t[3]);
        if (!count_type || !is_integer(*count_type))
          fail(path, line_no, "list count type '" + std::string(t[2]) + "' is not an integer type");
        prop.is_list = true;
        prop.count_type = *count_type;
      } else if (t.size() == 3) {
        type = parse_type(t[1]);
      } else {
        fail(path, line_no, "expected 'property <type> <name>' or 'property list <count type> <type> <name>'");
      }
      if (!type) fail(path, line_no, "unknown property type in '" + std::string(line) + "'");
      prop.type = *type;
      prop.name = std::string(t.back());
      h.elements.back().properties.push_back(prop);
    } else if (key == "end_header") {
      ended = true;
    } else {
      fail(path, line_no, "unknown PLY header line '" + std::string(line) + "'");
    }
  }
  if (!format_seen) fail(path, 0, "the PLY header has no format line");
  h.body_begin = pos;
  h.body_line = line_no + 1;
  return h;
}

// Fails when the declared counts need more bytes than the file holds, before anything
// is reserved: a 1 kB file cannot hold 10^8 vertices.
void check_counts_fit(const std::string& path, const Header& h, std::size_t body_bytes) {
  const uint64_t available = body_bytes + 1;  // the last ASCII line may lack its newline
  uint64_t needed = 0;
  for (const Element& e : h.elements) {
    if (e.count == 0) continue;
    if (e.properties.empty())
      fail(path, e.line, "element '" + e.name + "' declares " + std::to_string(e.count) + " items but no properties");
    uint64_t min_size = 0;  // bytes per item at least
    for (const Property& p : e.properties)
      min_size += h.format == Format::kAscii ? 2 : type_size(p.is_list ? p.count_type : p.type);
    if (e.count > (available - needed) / min_size)
      fail(path, e.line, "the header declares " + std::to_string(e.count) + " " + e.name +
                             " elements, but the " + std::to_string(body_bytes) +
                             " bytes after the header cannot hold them (truncated file or wrong count)");
    needed += e.count * min_size;
  }
}

Role vertex_role(const Property& p, const std::string& path, const Element& e) {
  const bool coordinate = p.name == "x" || p.name == "y" || p.name == "z";
  if (coordinate && p.is_list) fail(path, e.line, "vertex property '" + p.name + "' is a list; expected a number");
  if (p.name == "x") return Role::kX;
  if (p.name == "y") return Role::kY;
  if (p.name == "z") return Role::kZ;
  if (!p.is_list && is_integer(p.type)) {
    if (p.name == "red") return Role::kRed;
    if (p.name == "green") return Role::kGreen;
    if (p.name == "blue") return Role::kBlue;
  }
  return Role::kSkip;
}

}  // namespace

RawMesh read_ply(const std::string& path, const std::string& bytes, bool want_extra_properties) {
  RawMesh raw;
  const Header h = read_header(path, bytes, raw);
  check_counts_fit(path, h, bytes.size() - h.body_begin);

  const Element* vertex = nullptr;
  const Element* face = nullptr;
  for (const Element& e : h.elements) {
    if (e.name == "vertex") vertex = &e;
    if (e.name == "face") face = &e;
  }
  if (vertex == nullptr) fail(path, 0, "the PLY header declares no vertex element");
  if (vertex->count > std::numeric_limits<uint32_t>::max()) fail(path, vertex->line, "more than 2^32 − 1 vertices");
  if (face == nullptr || face->count == 0) fail(path, 0, "no faces (the header declares no face elements)");
  if (face->count > std::numeric_limits<uint32_t>::max()) fail(path, face->line, "more than 2^32 − 1 faces");

  // Roles of the vertex properties.
  std::vector<Role> vroles;
  int have[10] = {};  // per Role
  for (const Property& p : vertex->properties) {
    vroles.push_back(vertex_role(p, path, *vertex));
    ++have[static_cast<int>(vroles.back())];
  }
  if (have[static_cast<int>(Role::kX)] != 1 || have[static_cast<int>(Role::kY)] != 1 ||
      have[static_cast<int>(Role::kZ)] != 1)
    fail(path, vertex->line, "the vertex element needs exactly one each of properties x, y and z");
  const bool colours = have[static_cast<int>(Role::kRed)] == 1 && have[static_cast<int>(Role::kGreen)] == 1 &&
                       have[static_cast<int>(Role::kBlue)] == 1;
  if (!colours)
    for (Role& r : vroles)
      if (r == Role::kRed || r == Role::kGreen || r == Role::kBlue) r = Role::kSkip;
  for (const Property& p : vertex->properties)
    if ((p.name == "red" || p.name == "green" || p.name == "blue") && !is_integer(p.type))
      raw.warnings.push_back(path + ": vertex colours are not integers; not used as leaf labels");

  // Roles of the face properties.
  std::vector<Role> froles;
  const Property* corners = nullptr;
  std::size_t leaf_prop = face->properties.size();
  for (std::size_t i = 0; i < face->properties.size(); ++i) {
    const Property& p = face->properties[i];
    Role r = Role::kSkip;
    if (p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index") && corners == nullptr) {
      if (!is_integer(p.type))
        fail(path, face->line, "face property '" + p.name + "' must hold integers, not floats");
      corners = &p;
      r = Role::kCorners;
    } else if (!p.is_list && (p.name == "leaf_id" || p.name == "organ_id")) {
      if (!is_integer(p.type))
        fail(path, face->line, "face property '" + p.name + "' must be an integer type, not float/double");
      const bool better = leaf_prop == face->properties.size() || p.name == "leaf_id";
      if (leaf_prop != face->properties.size())
        raw.warnings.push_back(path + ": faces have both leaf_id and organ_id; leaves follow leaf_id");
      if (better) leaf_prop = i;
    } else if (!p.is_list && want_extra_properties) {
      r = Role::kExtra;
    }
    froles.push_back(r);
  }
  if (corners == nullptr) fail(path, face->line, "the face element has no vertex_indices list");
  if (leaf_prop != face->properties.size()) {
    froles[leaf_prop] = Role::kLeafId;
    raw.face_id_source = "ply face " + face->properties[leaf_prop].name;
  }

  // Counts are bounded by the file size now, so reserving is safe.
  const auto nv = static_cast<std::size_t>(vertex->count);
  const auto nf = static_cast<std::size_t>(face->count);
  raw.positions.reserve(nv);
  if (colours) raw.vertex_colour.reserve(nv);
  raw.face_start.reserve(nf + 1);
  raw.corners.reserve(3 * nf);
  if (h.format == Format::kAscii) raw.face_line.reserve(nf);
  if (leaf_prop != face->properties.size()) raw.face_id.reserve(nf);
  for (std::size_t i = 0; i < froles.size(); ++i)
    if (froles[i] == Role::kExtra) {
      raw.extra_face_properties.emplace_back(face->properties[i].name, std::vector<double>());
      raw.extra_face_properties.back().second.reserve(nf);
    }

  BodyReader in(path, bytes, h.body_begin, h.format, h.body_line);
  for (const Element& e : h.elements) {
    for (uint64_t k = 0; k < e.count; ++k) {
      in.begin_element(e, k);
      if (&e == vertex) {
        Vec3 p{0.0};
        std::array<uint8_t, 3> rgb{};
        for (std::size_t i = 0; i < e.properties.size(); ++i) {
          const Property& prop = e.properties[i];
          if (prop.is_list) {
            const uint64_t n = in.read_count(prop.count_type, prop.type);
            for (uint64_t j = 0; j < n; ++j) in.read(prop.type);
            continue;
          }
          const Value v = in.read(prop.type);
          switch (vroles[i]) {
            case Role::kX: p.x = v.d; break;
            case Role::kY: p.y = v.d; break;
            case Role::kZ: p.z = v.d; break;
            case Role::kRed: case Role::kGreen: case Role::kBlue: {
              if (v.i < 0 || v.i > 255)
                fail(path, in.line(), in.where() + ": colour " + std::to_string(v.i) + " is outside 0..255");
              rgb[static_cast<int>(vroles[i]) - static_cast<int>(Role::kRed)] = static_cast<uint8_t>(v.i);
              break;
            }
            default: break;
          }
        }
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
          fail(path, in.line(), in.where() + " has a non-finite coordinate; expected finite x, y, z");
        raw.positions.push_back(p);
        if (colours) raw.vertex_colour.push_back(rgb);
      } else if (&e == face) {
        std::size_t extra = 0;
        for (std::size_t i = 0; i < e.properties.size(); ++i) {
          const Property& prop = e.properties[i];
          if (prop.is_list) {
            const uint64_t n = in.read_count(prop.count_type, prop.type);
            for (uint64_t j = 0; j < n; ++j) {
              const Value v = in.read(prop.type);
              if (&prop != corners) continue;
              if (v.i < 0 || static_cast<uint64_t>(v.i) >= vertex->count)
                fail(path, in.line(), in.where() + ": vertex index " + std::to_string(v.i) +
                                          " is out of range; the file has " + std::to_string(vertex->count) +
                                          " vertices (indices from 0)");
              raw.corners.push_back(static_cast<uint32_t>(v.i));
            }
            continue;
          }
          const Value v = in.read(prop.type);
          if (froles[i] == Role::kLeafId) raw.face_id.push_back(v.i);
          if (froles[i] == Role::kExtra) raw.extra_face_properties[extra++].second.push_back(v.d);
        }
        if (raw.corners.size() > std::numeric_limits<uint32_t>::max()) fail(path, 0, "too many face corners");
        raw.face_start.push_back(static_cast<uint32_t>(raw.corners.size()));
        if (h.format == Format::kAscii) raw.face_line.push_back(static_cast<uint32_t>(in.line()));
      } else {
        for (const Property& prop : e.properties) {
          const uint64_t n = prop.is_list ? in.read_count(prop.count_type, prop.type) : 1;
          for (uint64_t j = 0; j < n; ++j) in.read(prop.type);
        }
      }
      in.end_element();
    }
  }
  // Data after the last declared element means a header count is too small: reading
  // on would guess. Trailing blanks (a final newline some writers add) are harmless.
  if (!in.only_blank_left()) {
    const Element& last = h.elements.back();
    fail(path, in.line_after(),
         std::to_string(in.bytes_left()) + " bytes of data follow the last of the " + std::to_string(last.count) +
             " " + last.name + " elements the header declares (a header count is too small?)");
  }
  return raw;
}

}  // namespace skyleaf::mesh_io
