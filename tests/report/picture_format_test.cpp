#include "skyleaf/report/picture_format.h"

#include "skyleaf/core/error.h"

#include <gtest/gtest.h>

namespace skyleaf {
namespace {

TEST(PictureFormat, FromTheFlagElseTheFileNameElsePng) {
  EXPECT_EQ(choose_picture_format("", ""), PictureFormat::kPng);
  EXPECT_EQ(choose_picture_format("svg", ""), PictureFormat::kSvg);
  EXPECT_EQ(choose_picture_format("PDF", ""), PictureFormat::kPdf);
  EXPECT_EQ(choose_picture_format("", "out/plant.pdf"), PictureFormat::kPdf);
  EXPECT_EQ(choose_picture_format("", "plant.SVG"), PictureFormat::kSvg);
  EXPECT_EQ(choose_picture_format("", "plant.png"), PictureFormat::kPng);
  EXPECT_EQ(choose_picture_format("", "picture"), PictureFormat::kPng);  // no extension
  EXPECT_EQ(choose_picture_format("svg", "plant.svg"), PictureFormat::kSvg);
  EXPECT_EQ(choose_picture_format("pdf", "plant.picture"), PictureFormat::kPdf);  // the flag names it
  EXPECT_STREQ(picture_extension(PictureFormat::kSvg), "svg");
}

TEST(PictureFormat, BadFormatsSayWhatIsAccepted) {
  for (const auto& [flag, path] : {std::pair<std::string, std::string>{"jpg", ""}, {"", "plant.jpg"},
                                   {"svg", "plant.pdf"}, {"png ", ""}}) {
    try {
      choose_picture_format(flag, path);
      ADD_FAILURE() << "no error for '" << flag << "', '" << path << "'";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_TRUE(what.find("png") != std::string::npos || what.find("disagrees") != std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace skyleaf
