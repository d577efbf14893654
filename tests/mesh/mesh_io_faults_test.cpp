// Mesh files that lie or break off: header counts larger and smaller than the data
// (ASCII and binary), negative counts and list lengths, negative and too-large indices,
// every truncation of an ASCII PLY, and a 1 kB file declaring 10^8 vertices, which
// must be refused without reserving gigabytes (checked under an address-space limit).
// Each is an InputError naming the file and the element. mesh_io_test.cpp has the rest.
#include "skyleaf/core/error.h"
#include "skyleaf/mesh/mesh_io.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <new>
#include <string>
#include <vector>

namespace skyleaf {
namespace {

using test::TempDir;
using test::write_file;

// The message of the InputError load_mesh throws for `contents` saved as `path`
// ("" and a test failure if it loads or throws something else).
std::string load_error(const std::string& path, const std::string& contents) {
  write_file(path, contents);
  try {
    load_mesh(path, MeshLoadOptions{}, nullptr);
    ADD_FAILURE() << path << " loaded";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << "the message does not name the file: " << what;
    return what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": not an InputError: " << e.what();
  }
  return "";
}

#define EXPECT_CONTAINS(text, fragment) \
  EXPECT_NE(std::string(text).find(fragment), std::string::npos) << "expected '" << (fragment) << "' in: " << (text)

std::string ascii_header(int vertices, int faces) {
  return "ply\nformat ascii 1.0\nelement vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(faces) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
}
const char* const kAsciiVertices = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
const char* const kAsciiFaces = "3 0 1 2\n3 0 2 3\n3 1 2 3\n";  // header: lines 1-9, vertices 10-13, faces 14-16

template <typename T>
void put_le(std::string& out, T value) {  // the test machine is little endian (x86-64)
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  out.append(b, sizeof(T));
}

// Binary little endian: float x, y, z; `count_type` list count, int indices.
std::string binary_ply(uint64_t declared_vertices, uint64_t declared_faces, std::size_t vertices, std::size_t faces,
                       const std::string& count_type = "uchar") {
  std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(declared_vertices) +
                  "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                  std::to_string(declared_faces) + "\nproperty list " + count_type + " int vertex_indices\nend_header\n";
  const float xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (std::size_t v = 0; v < vertices; ++v)
    for (float c : xyz[v % 4]) put_le(s, c);
  const int32_t idx[3][3] = {{0, 1, 2}, {0, 2, 3}, {1, 2, 3}};
  for (std::size_t f = 0; f < faces; ++f) {
    if (count_type == "uchar") put_le(s, uint8_t{3});
    else put_le(s, int8_t{3});
    for (int32_t i : idx[f % 3]) put_le(s, i);
  }
  return s;
}

TEST(MeshIoFaults, ValidBaselinesLoad) {
  // The files the cases below break, whole: so each failure is the break, not the file.
  TempDir dir;
  write_file(dir / "a.ply", ascii_header(4, 3) + kAsciiVertices + kAsciiFaces + "\n\n");  // trailing blanks are fine
  EXPECT_EQ(load_mesh(dir / "a.ply", {}, nullptr).triangle_count(), 3u);
  write_file(dir / "b.ply", binary_ply(4, 3, 4, 3));
  EXPECT_EQ(load_mesh(dir / "b.ply", {}, nullptr).triangle_count(), 3u);
  write_file(dir / "c.ply", binary_ply(4, 3, 4, 3, "char"));
  EXPECT_EQ(load_mesh(dir / "c.ply", {}, nullptr).triangle_count(), 3u);
}

TEST(MeshIoFaults, HeaderCountsLargerThanTheData) {
  TempDir dir;
  // ASCII, more faces than present: the reader reaches the end inside face 3.
  std::string e = load_error(dir / "more_faces.ply", ascii_header(4, 4) + kAsciiVertices + kAsciiFaces);
  EXPECT_CONTAINS(e, "face 3 (0-based) of the 4 the header declares");
  // ASCII, more vertices: the face lines are read as vertices 4..6, then the file ends.
  e = load_error(dir / "more_vertices.ply", ascii_header(7, 3) + kAsciiVertices + kAsciiFaces);
  EXPECT_CONTAINS(e, "vertex");
  // Binary, more faces or vertices than present.
  e = load_error(dir / "more_faces_bin.ply", binary_ply(4, 5, 4, 3));
  EXPECT_CONTAINS(e, "file ends inside face 3 (element index, 0-based) of the 5 the header declares");
  e = load_error(dir / "more_vertices_bin.ply", binary_ply(9, 3, 4, 3));
  EXPECT_CONTAINS(e, "truncated");
}

TEST(MeshIoFaults, HeaderCountsSmallerThanTheData) {
  TempDir dir;
  // Data after the last declared element is refused, not dropped.
  std::string e = load_error(dir / "fewer_faces.ply", ascii_header(4, 2) + kAsciiVertices + kAsciiFaces);
  EXPECT_CONTAINS(e, "fewer_faces.ply:16: ");
  EXPECT_CONTAINS(e, "follow the last of the 2 face elements the header declares");
  e = load_error(dir / "fewer_faces_bin.ply", binary_ply(4, 2, 4, 3));
  EXPECT_CONTAINS(e, "13 bytes of data follow the last of the 2 face elements");
  // Fewer vertices: the last vertex line "0 1 0" is read as face 0, a list of 0 corners
  // followed by values the header has no property for.
  e = load_error(dir / "fewer_vertices.ply", ascii_header(3, 3) + kAsciiVertices + kAsciiFaces);
  EXPECT_CONTAINS(e, "fewer_vertices.ply:13: face 0 (0-based) has more values than the 1 properties");
  // Binary, fewer vertices: vertex 3's bytes shift every face; refused, naming a face.
  e = load_error(dir / "fewer_vertices_bin.ply", binary_ply(3, 3, 4, 3));
  EXPECT_CONTAINS(e, "face");
}

TEST(MeshIoFaults, NegativeCountsAndListLengths) {
  TempDir dir;
  std::string h = ascii_header(4, 3);
  h.replace(h.find("element vertex 4"), 16, "element vertex -4");
  std::string e = load_error(dir / "neg_count.ply", h + kAsciiVertices + kAsciiFaces);
  EXPECT_CONTAINS(e, "neg_count.ply:3: expected 'element <name> <count>' with a count >= 0");
  e = load_error(dir / "neg_list.ply", ascii_header(4, 3) + kAsciiVertices + "3 0 1 2\n-3 0 2 3\n3 1 2 3\n");
  EXPECT_CONTAINS(e, "neg_list.ply:15: face 1 (0-based): negative list length -3");
  std::string b = binary_ply(4, 3, 4, 3, "char");
  b[b.size() - 13] = static_cast<char>(-3);  // the last face's count byte
  e = load_error(dir / "neg_list_bin.ply", b);
  EXPECT_CONTAINS(e, "face 2 (element index, 0-based): negative list length -3");
}

TEST(MeshIoFaults, IndicesOutOfRange) {
  TempDir dir;
  std::string e = load_error(dir / "neg_index.ply", ascii_header(4, 3) + kAsciiVertices + "3 0 1 2\n3 0 -1 3\n3 1 2 3\n");
  EXPECT_CONTAINS(e, "neg_index.ply:15: face 1 (0-based): vertex index -1 is out of range; the file has 4 vertices");
  std::string b = binary_ply(4, 3, 4, 3);
  const int32_t big = 2147483647;
  std::memcpy(&b[b.size() - 4], &big, 4);  // the last index of the last face
  e = load_error(dir / "big_index_bin.ply", b);
  EXPECT_CONTAINS(e, "face 2 (element index, 0-based): vertex index 2147483647 is out of range");
  e = load_error(dir / "big_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n");
  EXPECT_CONTAINS(e, "big_index.obj:4: face corner '99999999999999999999'");
  e = load_error(dir / "min_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -9223372036854775808 1 2\n");
  EXPECT_CONTAINS(e, "min_index.obj:4: face vertex index -9223372036854775808 is out of range");
}

TEST(MeshIoFaults, EveryTruncationOfAnAsciiPlyIsRefused) {
  TempDir dir;
  const std::string full = ascii_header(4, 3) + kAsciiVertices + kAsciiFaces;
  const std::string path = dir / "cut.ply";
  // Up to the last index of the last face, a cut always loses data the header declares.
  const std::size_t complete = full.size() - 1;  // all but the final newline
  for (std::size_t n = 0; n < complete; ++n) {
    const std::string e = load_error(path, full.substr(0, n));
    if (e.empty()) ADD_FAILURE() << "prefix of " << n << " bytes";
  }
  write_file(path, full.substr(0, complete));
  EXPECT_EQ(load_mesh(path, {}, nullptr).triangle_count(), 3u);
}

TEST(MeshIoFaults, TruncatedObjStatementsAreRefused) {
  TempDir dir;
  std::string e = load_error(dir / "cut_v.obj", "v 0 0 0\nv 1 0 0\nv 0 1");
  EXPECT_CONTAINS(e, "cut_v.obj:3: vertex needs 3 coordinates");
  e = load_error(dir / "cut_f.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/");
  EXPECT_CONTAINS(e, "cut_f.obj:4: face corner '1/'");
  e = load_error(dir / "cut_continued.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 \\");
  EXPECT_CONTAINS(e, "no faces");  // "f 1 2": a face of two corners, skipped, and no other
}

// 10^8 declared vertices in about 1 kB. The header check refuses it before any reserve;
// a child process under an address-space limit 1 GiB above what it already maps proves
// nothing near the 2.4 GB those vertices would need is asked for.
std::string huge_ascii() {
  std::string s = ascii_header(100000000, 3);
  for (int i = 0; i < 40; ++i) s += kAsciiVertices;
  return s + kAsciiFaces;
}
std::string huge_binary() { return binary_ply(100000000, 3, 80, 3); }

TEST(MeshIoFaults, HugeDeclaredCountsAreRefusedByTheHeaderCheck) {
  TempDir dir;
  const std::string a = huge_ascii(), b = huge_binary();
  EXPECT_LT(a.size(), 1500u);
  EXPECT_LT(b.size(), 1500u);
  std::string e = load_error(dir / "huge.ply", a);
  EXPECT_CONTAINS(e, "declares 100000000 vertex elements");
  e = load_error(dir / "huge_bin.ply", b);
  EXPECT_CONTAINS(e, "declares 100000000 vertex elements");
  EXPECT_CONTAINS(e, "cannot hold them");
  e = load_error(dir / "huge_faces_bin.ply", binary_ply(4, 100000000, 4, 3));
  EXPECT_CONTAINS(e, "declares 100000000 face elements");
}

std::size_t mapped_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

TEST(MeshIoFaults, HugeDeclaredCountsAllocateLittleUnderAnAddressSpaceLimit) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ASan maps terabytes of shadow memory, so RLIMIT_AS cannot bound it; the normal build runs this";
#else
  TempDir dir;
  write_file(dir / "huge.ply", huge_ascii());
  write_file(dir / "huge_bin.ply", huge_binary());
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Exit codes: 0 refused cleanly, 3 bad_alloc (the limit was hit), 4 loaded, 5 other,
    // 6 the limit does not hold (the test would prove nothing).
    const rlim_t limit = mapped_bytes() + (rlim_t{1} << 30);
    const rlimit rl{limit, limit};
    if (::setrlimit(RLIMIT_AS, &rl) != 0) ::_exit(5);
    for (const std::string& path : {dir / "huge.ply", dir / "huge_bin.ply"}) {
      try {
        load_mesh(path, MeshLoadOptions{}, nullptr);
        ::_exit(4);
      } catch (const InputError& e) {
        if (std::string(e.what()).find("100000000 vertex elements") == std::string::npos) ::_exit(5);
      } catch (const std::bad_alloc&) {
        ::_exit(3);
      } catch (...) {
        ::_exit(5);
      }
    }
    try {
      std::vector<char> big(std::size_t{2} << 30);  // what a reserve of 10^8 vertices would be like
      ::_exit(big.empty() ? 5 : 6);
    } catch (const std::bad_alloc&) {
      ::_exit(0);
    }
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "child died of signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0) << "3: bad_alloc under the limit, 4: loaded, 5: other error, 6: limit inactive";
#endif
}

// Names reach the JSON summaries, which hold UTF-8 only (core/utf8_text.h).
TEST(MeshIoFaults, NamesThatAreNotUtf8AreRefusedWithTheLine) {
  test::TempDir dir;
  const std::string obj = dir / "bad.obj";
  EXPECT_EQ(load_error(obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\ng leaf\xFF\xFE\nf 1 2 3\n"),
            obj + ":4: the 'g' name is not UTF-8 text (byte 0xFF at byte 5); save the file as UTF-8");
  EXPECT_NE(load_error(obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\no caf\xE9\nf 1 2 3\n").find(obj + ":4: the 'o' name is not UTF-8"),
            std::string::npos);
  const std::string ply = dir / "bad.ply";
  EXPECT_NE(load_error(ply, "ply\nformat ascii 1.0\ncomment leaf_name 0 caf\xE9\nelement vertex 3\nproperty float x\n"
                            "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                            "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
                .find(ply + ":3: the leaf name is not UTF-8"),
            std::string::npos);
}

}  // namespace
}  // namespace skyleaf
