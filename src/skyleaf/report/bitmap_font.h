#pragma once
/// The embedded bitmap font of the chart renderers: 5 columns × 7 rows above the
/// baseline plus 2 descender rows, covering printable ASCII 32–126 and the few
/// non-ASCII signs that units need (° ² ³ µ). Drawn by rgb_image.cpp; kept apart
/// only because the table is long.
///
/// Glyphs are written as pictures ('#' = ink, '.' = paper), one 5-character group
/// per row from the top; rows not written are blank. The table is parsed at
/// compile time, so a malformed glyph is a compile error, not a rendering bug.
#include <array>
#include <cstdint>

namespace skyleaf::bitmap_font {

inline constexpr int kColumns = 5;    ///< glyph cell width in font pixels
inline constexpr int kRows = 9;       ///< glyph cell height: 7 body rows + 2 descender rows
inline constexpr int kCapHeight = 7;  ///< rows above the baseline
inline constexpr int kSpaceWidth = 3; ///< advance of ' ' before the letter gap, font pixels

/// One parsed glyph: `rows[r]` bit (kColumns-1-c) is column c of row r;
/// `left`..`right` are the inked columns (what proportional spacing keeps).
struct Glyph {
  std::array<std::uint8_t, kRows> rows{};
  int left = 0;
  int right = kColumns - 1;
};

namespace detail {

// Printable ASCII 32..126, in order.
inline constexpr const char* kAscii[95] = {
    "",                                                   // ' '
    "..#.. ..#.. ..#.. ..#.. ..#.. ..... ..#..",          // !
    ".#.#. .#.#.",                                        // "
    ".#.#. .#.#. ##### .#.#. ##### .#.#. .#.#.",          // #
    "..#.. .#### #.#.. .###. ..#.# ####. ..#..",          // $
    "##... ##..# ...#. ..#.. .#... #..## ...##",          // %
    ".##.. #..#. #.#.. .#... #.#.# #..#. .##.#",          // &
    "..#.. ..#.. .#...",                                  // '
    "...#. ..#.. .#... .#... .#... ..#.. ...#.",          // (
    ".#... ..#.. ...#. ...#. ...#. ..#.. .#...",          // )
    "..... ..#.. #.#.# .###. #.#.# ..#.. .....",          // *
    "..... ..#.. ..#.. ##### ..#.. ..#.. .....",          // +
    "..... ..... ..... ..... ..... .##.. ..#.. .#...",    // ,
    "..... ..... ..... ####. ..... ..... .....",          // -
    "..... ..... ..... ..... ..... .##.. .##..",          // .
    "..... ....# ...#. ..#.. .#... #.... .....",          // /
    ".###. #...# #..## #.#.# ##..# #...# .###.",          // 0
    "..#.. .##.. ..#.. ..#.. ..#.. ..#.. .###.",          // 1
    ".###. #...# ....# ...#. ..#.. .#... #####",          // 2
    "##### ...#. ..#.. ...#. ....# #...# .###.",          // 3
    "...#. ..##. .#.#. #..#. ##### ...#. ...#.",          // 4
    "##### #.... ####. ....# ....# #...# .###.",          // 5
    "..##. .#... #.... ####. #...# #...# .###.",          // 6
    "##### ....# ...#. ..#.. .#... .#... .#...",          // 7
    ".###. #...# #...# .###. #...# #...# .###.",          // 8
    ".###. #...# #...# .#### ....# ...#. .##..",          // 9
    "..... .##.. .##.. ..... ..... .##.. .##..",          // :
    "..... .##.. .##.. ..... ..... .##.. ..#.. .#...",    // ;
    "...#. ..#.. .#... #.... .#... ..#.. ...#.",          // <
    "..... ..... ##### ..... ##### ..... .....",          // =
    ".#... ..#.. ...#. ....# ...#. ..#.. .#...",          // >
    ".###. #...# ....# ...#. ..#.. ..... ..#..",          // ?
    ".###. #...# ....# .##.# #.#.# #.#.# .###.",          // @
    ".###. #...# #...# ##### #...# #...# #...#",          // A
    "####. #...# #...# ####. #...# #...# ####.",          // B
    ".###. #...# #.... #.... #.... #...# .###.",          // C
    "###.. #..#. #...# #...# #...# #..#. ###..",          // D
    "##### #.... #.... ####. #.... #.... #####",          // E
    "##### #.... #.... ####. #.... #.... #....",          // F
    ".###. #...# #.... #.### #...# #...# .####",          // G
    "#...# #...# #...# ##### #...# #...# #...#",          // H
    ".###. ..#.. ..#.. ..#.. ..#.. ..#.. .###.",          // I
    "..### ...#. ...#. ...#. ...#. #..#. .##..",          // J
    "#...# #..#. #.#.. ##... #.#.. #..#. #...#",          // K
    "#.... #.... #.... #.... #.... #.... #####",          // L
    "#...# ##.## #.#.# #.#.# #...# #...# #...#",          // M
    "#...# #...# ##..# #.#.# #..## #...# #...#",          // N
    ".###. #...# #...# #...# #...# #...# .###.",          // O
    "####. #...# #...# ####. #.... #.... #....",          // P
    ".###. #...# #...# #...# #.#.# #..#. .##.#",          // Q
    "####. #...# #...# ####. #.#.. #..#. #...#",          // R
    ".#### #.... #.... .###. ....# ....# ####.",          // S
    "##### ..#.. ..#.. ..#.. ..#.. ..#.. ..#..",          // T
    "#...# #...# #...# #...# #...# #...# .###.",          // U
    "#...# #...# #...# #...# #...# .#.#. ..#..",          // V
    "#...# #...# #...# #.#.# #.#.# #.#.# .#.#.",          // W
    "#...# #...# .#.#. ..#.. .#.#. #...# #...#",          // X
    "#...# #...# .#.#. ..#.. ..#.. ..#.. ..#..",          // Y
    "##### ....# ...#. ..#.. .#... #.... #####",          // Z
    ".###. .#... .#... .#... .#... .#... .###.",          // [
    "..... #.... .#... ..#.. ...#. ....# .....",          // backslash
    ".###. ...#. ...#. ...#. ...#. ...#. .###.",          // ]
    "..#.. .#.#. #...#",                                  // ^
    "..... ..... ..... ..... ..... ..... ..... #####",    // _
    ".#... ..#..",                                        // `
    "..... ..... .###. ....# .#### #...# .####",          // a
    "#.... #.... #.##. ##..# #...# #...# ####.",          // b
    "..... ..... .###. #.... #.... #...# .###.",          // c
    "....# ....# .##.# #..## #...# #...# .####",          // d
    "..... ..... .###. #...# ##### #.... .###.",          // e
    "..##. .#..# .#... ###.. .#... .#... .#...",          // f
    "..... ..... .#### #...# #...# #...# .#### ....# .###.",  // g
    "#.... #.... #.##. ##..# #...# #...# #...#",          // h
    "..#.. ..... .##.. ..#.. ..#.. ..#.. .###.",          // i
    "...#. ..... ..##. ...#. ...#. ...#. ...#. #..#. .##..",  // j
    "#.... #.... #..#. #.#.. ##... #.#.. #..#.",          // k
    ".##.. ..#.. ..#.. ..#.. ..#.. ..#.. .###.",          // l
    "..... ..... ##.#. #.#.# #.#.# #...# #...#",          // m
    "..... ..... #.##. ##..# #...# #...# #...#",          // n
    "..... ..... .###. #...# #...# #...# .###.",          // o
    "..... ..... ####. #...# #...# #...# ####. #.... #....",  // p
    "..... ..... .#### #...# #...# #...# .#### ....# ....#",  // q
    "..... ..... #.##. ##..# #.... #.... #....",          // r
    "..... ..... .###. #.... .###. ....# ####.",          // s
    ".#... .#... ###.. .#... .#... .#..# ..##.",          // t
    "..... ..... #...# #...# #...# #..## .##.#",          // u
    "..... ..... #...# #...# #...# .#.#. ..#..",          // v
    "..... ..... #...# #...# #.#.# #.#.# .#.#.",          // w
    "..... ..... #...# .#.#. ..#.. .#.#. #...#",          // x
    "..... ..... #...# #...# #...# #...# .#### ....# .###.",  // y
    "..... ..... ##### ...#. ..#.. .#... #####",          // z
    "...#. ..#.. ..#.. .#... ..#.. ..#.. ...#.",          // {
    "..#.. ..#.. ..#.. ..#.. ..#.. ..#.. ..#..",          // |
    ".#... ..#.. ..#.. ...#. ..#.. ..#.. .#...",          // }
    "..... ..... .#... #.#.# ...#.",                      // ~
};

// Non-ASCII signs that units and angles need, by Unicode code point.
struct Extra {
  std::uint32_t codepoint;
  const char* picture;
};
inline constexpr Extra kExtras[] = {
    {0x00B0, ".##.. #..#. #..#. .##.."},                          // ° degree
    {0x00B2, ".##.. #..#. ..#.. .#... ####."},                    // ² superscript two
    {0x00B3, "###.. ...#. .##.. ...#. ###.."},                    // ³ superscript three
    {0x00B5, "..... ..... #...# #...# #...# #..## ###.# #.... #...."},  // µ micro
};
inline constexpr int kExtraCount = static_cast<int>(sizeof(kExtras) / sizeof(kExtras[0]));

// Throwing inside a constexpr evaluation makes a malformed picture a compile error.
constexpr Glyph parse(const char* picture, bool monospace) {
  Glyph g;
  int row = 0;
  int col = 0;
  for (const char* p = picture; *p != '\0'; ++p) {
    if (*p == ' ') {
      if (col != kColumns) throw "glyph row must have 5 columns";
      ++row;
      col = 0;
      continue;
    }
    if (row >= kRows || col >= kColumns) throw "glyph too large";
    if (*p == '#') {
      auto& bits = g.rows[static_cast<std::size_t>(row)];
      bits = static_cast<std::uint8_t>(bits | (1u << (kColumns - 1 - col)));
    } else if (*p != '.') {
      throw "glyph pictures use only '#', '.' and ' '";
    }
    ++col;
  }
  if (col != 0 && col != kColumns) throw "glyph row must have 5 columns";
  // Proportional spacing: keep only the inked columns, except for digits, whose
  // equal widths keep columns of numbers aligned.
  if (!monospace) {
    int left = kColumns;
    int right = -1;
    for (int r = 0; r < kRows; ++r)
      for (int c = 0; c < kColumns; ++c)
        if (g.rows[static_cast<std::size_t>(r)] & (1u << (kColumns - 1 - c))) {
          left = c < left ? c : left;
          right = c > right ? c : right;
        }
    if (right < 0) {  // blank glyph (space)
      left = 0;
      right = kSpaceWidth - 1;
    }
    g.left = left;
    g.right = right;
  }
  return g;
}

constexpr std::array<Glyph, 95 + kExtraCount> parse_all() {
  std::array<Glyph, 95 + kExtraCount> glyphs{};
  for (int i = 0; i < 95; ++i) {
    const bool digit = i >= '0' - 32 && i <= '9' - 32;
    glyphs[static_cast<std::size_t>(i)] = parse(kAscii[i], digit);
  }
  for (int i = 0; i < kExtraCount; ++i)
    glyphs[static_cast<std::size_t>(95 + i)] = parse(kExtras[i].picture, false);
  return glyphs;
}

inline constexpr std::array<Glyph, 95 + kExtraCount> kGlyphs = parse_all();

}  // namespace detail

/// True when the font has a glyph of its own for `codepoint` (ASCII 32–126, ° ² ³ µ).
constexpr bool has_glyph(std::uint32_t codepoint) {
  if (codepoint >= 32 && codepoint <= 126) return true;
  for (int i = 0; i < detail::kExtraCount; ++i)
    if (detail::kExtras[i].codepoint == codepoint) return true;
  return false;
}

/// The glyph for a Unicode code point; '?' for anything the font lacks.
constexpr const Glyph& glyph(std::uint32_t codepoint) {
  if (codepoint >= 32 && codepoint <= 126) return detail::kGlyphs[codepoint - 32];
  for (int i = 0; i < detail::kExtraCount; ++i)
    if (detail::kExtras[i].codepoint == codepoint)
      return detail::kGlyphs[static_cast<std::size_t>(95 + i)];
  return detail::kGlyphs['?' - 32];
}

}  // namespace skyleaf::bitmap_font
