#include "skyleaf/core/text_file.h"

#include "skyleaf/core/error.h"

#include <fstream>
#include <sstream>

namespace skyleaf {

std::string read_text_file(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open " + what);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read " + what);
  return text.str();
}

}  // namespace skyleaf
