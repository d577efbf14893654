#include "skyleaf/core/utf8_text.h"

#include "skyleaf/core/error.h"

#include <utf8.h>

#include <cstdio>

namespace skyleaf {

void check_utf8(std::string_view text, const std::string& where, const std::string& what) {
  const auto bad = utf8::find_invalid(text.begin(), text.end());
  if (bad == text.end()) return;
  char byte[8];
  std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(*bad)));
  throw InputError(where + ": " + what + " is not UTF-8 text (byte " + byte + " at byte " +
                   std::to_string(bad - text.begin() + 1) + "); save the file as UTF-8");
}

}  // namespace skyleaf
