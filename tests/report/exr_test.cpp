#include "skyleaf/report/exr.h"

#include "skyleaf/core/atomic_file.h"
#include "skyleaf/core/error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace skyleaf {
namespace {

// A fresh, empty directory per test, so leftovers of one cannot hide in another.
std::string fresh_dir(const std::string& name) {
  const std::string dir = testing::TempDir() + "skyleaf_exr_test_" + name;
  std::filesystem::remove_all(dir);
  make_directories(dir);
  return dir;
}

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

FloatImage ramp(int width, int height, int channels) {
  FloatImage image = make_float_image(width, height, channels);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c)
        image.at(x, y, c) = static_cast<float>(x) * 0.1f - static_cast<float>(y) * 3.7f +
                            static_cast<float>(c) * 1e-3f + 1e-20f * static_cast<float>(x * y);
  return image;
}

template <class T>
std::vector<T> sorted(std::vector<T> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(Exr, RoundTripKeepsValuesAndMetadata) {
  const std::string path = fresh_dir("roundtrip") + "/image.exr";
  FloatImage image = ramp(7, 5, 3);
  image.at(6, 4, 2) = std::numeric_limits<float>::max();
  image.at(0, 4, 1) = std::numeric_limits<float>::denorm_min();
  ExrMetadata metadata;
  metadata.strings = {{"skyleaf:version", "0.1.0"}, {"units", "W/m\xC2\xB2"}, {"empty", ""}};
  metadata.numbers = {{"latitude_deg", 47.376887}, {"pi", 3.141592653589793}, {"tiny", 1e-300},
                      {"negative", -2.5}};
  write_exr(path, image, metadata);

  ExrMetadata read_metadata;
  const FloatImage back = read_exr(path, &read_metadata);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.channels, 3);
  EXPECT_EQ(back.pixels, image.pixels);  // bit-exact: 32-bit float, lossless ZIP
  EXPECT_EQ(read_metadata.strings, sorted(metadata.strings));
  EXPECT_EQ(read_metadata.numbers, sorted(metadata.numbers));
}

TEST(Exr, RoundTripSingleChannel) {
  const std::string path = fresh_dir("single") + "/y.exr";
  const FloatImage image = ramp(3, 9, 1);
  write_exr(path, image, {});
  ExrMetadata metadata;
  const FloatImage back = read_exr(path, &metadata);
  EXPECT_EQ(back.channels, 1);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 9);
  EXPECT_EQ(back.pixels, image.pixels);
  EXPECT_TRUE(metadata.strings.empty());
  EXPECT_TRUE(metadata.numbers.empty());
}

TEST(Exr, RoundTripFourChannels) {
  const std::string path = fresh_dir("rgba") + "/rgba.exr";
  const FloatImage image = ramp(4, 2, 4);
  write_exr(path, image, {});
  const FloatImage back = read_exr(path);
  EXPECT_EQ(back.channels, 4);
  EXPECT_EQ(back.pixels, image.pixels);
}

TEST(Exr, WriteLeavesNoTemporaryFiles) {
  const std::string dir = fresh_dir("no_tmp");
  write_exr(dir + "/a.exr", ramp(2, 2, 1), {});
  write_exr(dir + "/a.exr", ramp(3, 3, 3), {});  // overwriting is atomic too
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"a.exr"});
  EXPECT_EQ(read_exr(dir + "/a.exr").width, 3);
}

TEST(Exr, RejectsNonFinitePixelsAndWritesNothing) {
  const std::string dir = fresh_dir("nan");
  FloatImage image = ramp(4, 4, 3);
  image.at(2, 3, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(write_exr(dir + "/nan.exr", image, {}), std::logic_error);
  image.at(2, 3, 1) = std::numeric_limits<float>::infinity();
  EXPECT_THROW(write_exr(dir + "/inf.exr", image, {}), std::logic_error);
  EXPECT_TRUE(files_in(dir).empty());
}

TEST(Exr, NaNMessageNamesThePixel) {
  const std::string dir = fresh_dir("nan_message");
  FloatImage image = ramp(4, 4, 1);
  image.at(2, 3) = std::numeric_limits<float>::quiet_NaN();
  try {
    write_exr(dir + "/nan.exr", image, {});
    FAIL() << "no exception";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("pixel (2, 3)"), std::string::npos) << e.what();
  }
}

TEST(Exr, RejectsBadShapesAndMetadata) {
  const std::string dir = fresh_dir("bad");
  EXPECT_THROW(write_exr(dir + "/two.exr", ramp(2, 2, 2), {}), std::logic_error);
  EXPECT_THROW(write_exr(dir + "/empty.exr", make_float_image(0, 0, 1), {}), std::logic_error);
  ExrMetadata reserved;
  reserved.strings = {{"compression", "none"}};
  EXPECT_THROW(write_exr(dir + "/r.exr", ramp(2, 2, 1), reserved), std::logic_error);
  ExrMetadata twice;
  twice.strings = {{"key", "a"}};
  twice.numbers = {{"key", 1.0}};
  EXPECT_THROW(write_exr(dir + "/t.exr", ramp(2, 2, 1), twice), std::logic_error);
  ExrMetadata nan_number;
  nan_number.numbers = {{"x", std::nan("")}};
  EXPECT_THROW(write_exr(dir + "/n.exr", ramp(2, 2, 1), nan_number), std::logic_error);
  EXPECT_TRUE(files_in(dir).empty());
}

TEST(Exr, UnwritableDirectoryThrowsIoError) {
  const std::string path = fresh_dir("unwritable") + "/missing/dir/a.exr";
  EXPECT_THROW(write_exr(path, ramp(2, 2, 1), {}), IoError);
}

TEST(Exr, UnreadableFileThrowsInputErrorNamingIt) {
  const std::string dir = fresh_dir("unreadable");
  const std::string missing = dir + "/missing.exr";
  const std::string text = dir + "/text.exr";
  std::ofstream(text) << "this is not an EXR file\n";
  const std::string truncated = dir + "/truncated.exr";
  write_exr(dir + "/good.exr", ramp(64, 64, 3), {});
  {
    std::ifstream in(dir + "/good.exr", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  for (const std::string& path : {missing, text, truncated}) {
    try {
      read_exr(path);
      ADD_FAILURE() << "no exception for " << path;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace skyleaf
