// Atomic writes when the disk refuses them: a write past RLIMIT_FSIZE (EFBIG, as on a
// full disk) throws an IoError naming the file and the reason, leaves no temporary,
// and leaves an older file of that name whole. And the output-directory check.
#include "skyleaf/core/atomic_file.h"

#include "child_process.h"
#include "skyleaf/core/error.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace skyleaf {
namespace {

using test::TempDir;

std::size_t files_in(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, WritePastTheFileSizeLimitKeepsTheOldFile) {
  TempDir dir;
  const std::string path = dir / "table.csv";
  const std::string old_contents = "old,complete\n1,2\n";
  write_text_atomically(path, old_contents);
  const std::string err_path = dir / "message.txt";
  // Exit 0: IoError naming the file and EFBIG; 1: other message; 2: no exception.
  const int code = test::run_in_child_with_file_limit(4096, [&] {
    try {
      write_text_atomically(path, std::string(100000, 'x'));
      return 2;
    } catch (const IoError& e) {
      const std::string what = e.what();
      test::write_file(err_path, what);
      return what.find("'" + path + "'") != std::string::npos && what.find("File too large") != std::string::npos ? 0 : 1;
    }
  });
  EXPECT_EQ(code, 0) << test::read_file(err_path);
  EXPECT_EQ(test::read_file(path), old_contents);  // untouched
  EXPECT_EQ(files_in(dir.path()), 2u) << "a temporary was left behind";
  // The same write without the limit goes through: the limit was the cause.
  write_text_atomically(path, std::string(100000, 'x'));
  EXPECT_EQ(test::read_file(path).size(), 100000u);
}

TEST(AtomicFile, AFailingWriterLeavesNothing) {
  TempDir dir;
  const std::string path = dir / "out.bin";
  EXPECT_THROW(write_file_atomically(path, [](const std::string& tmp) {
                 test::write_file(tmp, "half");
                 throw IoError("writer failed");
               }),
               IoError);
  EXPECT_EQ(files_in(dir.path()), 0u);
  // A writer that creates nothing is caught at the sync, naming the file.
  try {
    write_file_atomically(path, [](const std::string&) {});
    ADD_FAILURE() << "no exception";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_EQ(files_in(dir.path()), 0u);
}

TEST(AtomicFile, OutputDirectoryCheck) {
  TempDir dir;
  EXPECT_NO_THROW(check_output_directory(dir / "new/deeper"));  // creatable
  EXPECT_FALSE(std::filesystem::exists(dir / "new"));           // and not created
  EXPECT_NO_THROW(check_output_directory(dir.path().string()));
  test::write_file(dir / "plain", "a file");
  for (const std::string& bad : {dir / "plain", dir / "plain/sub", dir / "plain/sub/deeper"}) {
    try {
      check_output_directory(bad);
      ADD_FAILURE() << bad;
    } catch (const IoError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("'" + bad + "'"), std::string::npos) << what;
      EXPECT_NE(what.find("'" + (dir / "plain") + "' is not a directory"), std::string::npos) << what;
    }
  }
  EXPECT_THROW(make_directories(dir / "plain/sub"), IoError);
}

}  // namespace
}  // namespace skyleaf
