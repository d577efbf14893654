// `skyleaf batch` killed with SIGKILL at pseudo-random moments (fixed seed) and rerun:
// no final-named file is ever partial, and the finished outputs equal those of an
// uninterrupted run byte for byte. Drives the real binary (SKYLEAF_BINARY).
#include "batch_test_util.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <regex>
#include <thread>

namespace skyleaf {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

pid_t spawn_batch(const std::string& jobs, const std::string& out) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    const char* argv[] = {SKYLEAF_BINARY, "batch", jobs.c_str(), "-o", out.c_str(), "-q", nullptr};
    ::execv(SKYLEAF_BINARY, const_cast<char* const*>(argv));
    ::_exit(127);
  }
  return pid;
}

// Exit code of a finished run, or -signal.
int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

int run_batch(const std::string& jobs, const std::string& out) { return wait_for(spawn_batch(jobs, out)); }

bool is_temporary(const fs::path& p) {
  static const std::regex temporary(R"(.*\.tmp\.[0-9]+\.[0-9]+)");
  return std::regex_match(p.filename().string(), temporary);
}

std::vector<fs::path> files_under(const fs::path& root) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), root));
  std::sort(files.begin(), files.end());
  return files;
}

// After a kill: every file under its final name is whole — the same bytes as the
// reference run's file of that name, or (for the JSON files that hold timings and
// counts) valid JSON.
void expect_no_partial_file(const fs::path& out, const fs::path& reference, const std::string& when) {
  if (!fs::exists(out)) return;
  for (const fs::path& f : files_under(out)) {
    if (is_temporary(f) || f == ".lock") continue;
    const std::string ext = f.extension().string();
    if (ext == ".json") {
      EXPECT_TRUE(nlohmann::json::accept(test::read_file((out / f).string()))) << when << ": " << f;
    } else {
      ASSERT_TRUE(fs::exists(reference / f)) << when << ": unexpected file " << f;
      EXPECT_EQ(test::read_file((out / f).string()), test::read_file((reference / f).string())) << when << ": " << f;
    }
  }
}

// The finished outputs: every table, PLY and manifest name as in the reference, the
// tables and meshes byte for byte, no temporary file left.
void expect_same_outputs(const fs::path& out, const fs::path& reference, const std::string& when) {
  std::vector<fs::path> mine = files_under(out), theirs = files_under(reference);
  for (const fs::path& f : mine) EXPECT_FALSE(is_temporary(f)) << when << ": left behind " << f;
  EXPECT_EQ(mine, theirs) << when;
  for (const fs::path& f : theirs) {
    const std::string ext = f.extension().string();
    if (ext == ".csv" || ext == ".ply") {
      EXPECT_EQ(test::read_file((out / f).string()), test::read_file((reference / f).string())) << when << ": " << f;
    }
  }
}

TEST(BatchKill, SigkillAtRandomMomentsThenRerunEqualsAnUninterruptedRun) {
  test::TempDir dir;
  const std::string rosette = test::bundled_plant("rosette.obj");
  std::string jobs = "id,plant,lights,steps,from,to,samples\n";
  // About 1 s of CPU: 10 rosette rows of p = 64 over a day in 8 steps, every third
  // with 4 samples per triangle, and one failing row.
  for (int i = 0; i < 10; ++i) {
    const std::string day = std::to_string(10 + i);
    jobs += "r" + std::to_string(i) + "," + rosette + ",64,8,2026-06-" + day + "T00:00Z,2026-06-" + day + "T23:59Z," +
            (i % 3 == 0 ? "4" : "1") + "\n";
  }
  jobs += "bad,missing.obj,64,8,,,\n";
  test::write_text(dir / "jobs.csv", jobs);

  const auto t0 = Clock::now();
  ASSERT_EQ(run_batch(dir / "jobs.csv", dir / "reference"), 2) << "the missing plant fails its row";
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  std::cout << "uninterrupted run: " << seconds << " s\n";
  ASSERT_TRUE(fs::exists(dir / "reference/leaves.csv"));

  // Kill moments as fractions of the uninterrupted run: very early, very late, and
  // pseudo-random ones between (fixed seed, so a failure can be replayed).
  std::mt19937 random(20261213);
  std::vector<double> fractions = {0.0, 0.02, 0.97};
  std::uniform_real_distribution<double> between(0.05, 0.95);
  for (int i = 0; i < 4; ++i) fractions.push_back(between(random));
  int killed = 0, resumed = 0;
  for (std::size_t k = 0; k < fractions.size(); ++k) {
    const std::string out = dir / ("killed" + std::to_string(k));
    const std::string when = "kill at " + std::to_string(fractions[k]) + " of the run";
    // A run that finished before its kill (the machine got faster) is tried again
    // sooner, so that the kills land inside runs however the load changes.
    double delay = fractions[k] * seconds;
    for (int attempt = 0; attempt < 4; ++attempt, delay /= 2) {
      fs::remove_all(out);
      const pid_t pid = spawn_batch(dir / "jobs.csv", out);
      std::this_thread::sleep_for(std::chrono::duration<double>(delay));
      ::kill(pid, SIGKILL);
      if (wait_for(pid) == -SIGKILL) {
        ++killed;
        break;
      }
    }
    expect_no_partial_file(out, dir / "reference", when);
    EXPECT_EQ(run_batch(dir / "jobs.csv", out), 2) << when;
    expect_same_outputs(out, dir / "reference", when);
    const nlohmann::json summary = nlohmann::json::parse(test::read_file(out + "/batch.json"))["summary"];
    resumed += summary["skipped"].get<int>() > 0 && summary["done"].get<int>() > 0;
  }
  EXPECT_EQ(killed, static_cast<int>(fractions.size())) << "every run must really be killed mid-way";
  EXPECT_GE(resumed, 1) << "some reruns must resume: skip the rows done before the kill, redo the rest";

  // Killed again and again on one output folder, then finished.
  const std::string out = dir / "killed_repeatedly";
  for (double f : {0.3, 0.1, 0.5}) {
    const pid_t pid = spawn_batch(dir / "jobs.csv", out);
    std::this_thread::sleep_for(std::chrono::duration<double>(f * seconds));
    ::kill(pid, SIGKILL);
    wait_for(pid);
    expect_no_partial_file(out, dir / "reference", "repeated kill");
  }
  EXPECT_EQ(run_batch(dir / "jobs.csv", out), 2);
  expect_same_outputs(out, dir / "reference", "after repeated kills");
}

}  // namespace
}  // namespace skyleaf
