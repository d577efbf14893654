// The bounds on user regular expressions (name_pattern.h), shared by --receivers and the
// optics file's leaf patterns.
#include "skyleaf/core/error.h"
#include "skyleaf/core/name_pattern.h"

#include <gtest/gtest.h>

#include <string>

namespace skyleaf {
namespace {

std::string error_of(const std::string& pattern) {
  try {
    compile_name_pattern(pattern, "--receivers", "pattern");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(NamePattern, CompilesOrdinaryPatterns) {
  EXPECT_TRUE(std::regex_match("leaf12", compile_name_pattern("leaf[0-9]{1,3}", "w", "pattern")));
  EXPECT_FALSE(std::regex_match("stem", compile_name_pattern("leaf.*", "w", "pattern")));
  EXPECT_EQ(error_of(std::string(kMaxNamePatternChars, 'a')), "(accepted)");
  EXPECT_EQ(error_of("(a{10}){100}"), "(accepted)");  // 1000 copies: the bound itself
}

TEST(NamePattern, RefusesPatternsThatWouldExhaustTheMatcher) {
  EXPECT_EQ(error_of(std::string(kMaxNamePatternChars + 1, 'a')), "--receivers: the pattern has 257 characters; at most 256");
  EXPECT_EQ(error_of("((a{99}){99}){99}"),
            "--receivers: pattern '((a{99}){99}){99}': its repetition counts multiply to more than 1000");
  EXPECT_EQ(error_of("a\\{9999}"), "(accepted)");  // an escaped brace is no count
  EXPECT_EQ(error_of("leaf[").rfind("--receivers: pattern 'leaf[' is not a valid regular expression: ", 0), 0u)
      << error_of("leaf[");
}

}  // namespace
}  // namespace skyleaf
