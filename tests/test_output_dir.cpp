// Output directories (docksim/output_dir.h): refused when occupied, replaced whole with --force
// only when they are docksim's, never the protected paths; the staged replacement leaves the old
// directory untouched until commit().
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <sys/wait.h>
#include <unistd.h>

#include "docksim/output_dir.h"

using namespace docksim;
namespace fs = std::filesystem;

namespace {

class OutputDir : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("docksim_output_dir_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string make_run(const std::string& name, int episodes) {
    const fs::path d = root_ / name;
    fs::create_directories(d / "episodes");
    for (int k = 0; k < episodes; ++k) std::ofstream(d / "episodes" / ("episode_00" + std::to_string(k) + ".csv")) << "t\n";
    std::ofstream(d / "summary.json") << "{}";
    return d.string();
  }
  static std::string message(const std::string& dir, bool force, const OutputDirRules& rules = {}) {
    try {
      check_output_dir(dir, rules, force);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  }
  fs::path root_;
};

// Absent or empty: allowed without --force; the directory appears only at commit(), so a
// killed command leaves no half-written run directory behind (at most the sibling).
TEST_F(OutputDir, AbsentOrEmptyDirectoriesAppearComplete) {
  EXPECT_EQ(message((root_ / "new").string(), false), "");
  fs::create_directories(root_ / "empty");
  EXPECT_EQ(message((root_ / "empty").string(), false), "");
  for (const char* name : {"new/", "empty"}) {
    StagedDir s((root_ / name).string());
    EXPECT_NE(s.path(), (root_ / name).string());
    std::ofstream(fs::path(s.path()) / "summary.json") << "{}";
    EXPECT_FALSE(fs::exists(root_ / name / "summary.json"));
    s.commit();
    EXPECT_TRUE(fs::exists(root_ / name / "summary.json")) << name;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(root_), fs::directory_iterator()), 2) << "no sibling left";
}

TEST_F(OutputDir, AnOccupiedDirectoryIsRefusedWithoutForce) {
  const std::string run = make_run("run", 10);
  const std::string m = message(run, false);
  EXPECT_NE(m.find("--out " + run + ": the directory exists and is not empty: give --force"), std::string::npos) << m;
  EXPECT_EQ(message(run, true), "");
  // kept entries (a sweep cell's own files) do not make it occupied
  const fs::path cell = root_ / "cell";
  fs::create_directories(cell);
  std::ofstream(cell / "sweep_cell.json") << "{}";
  EXPECT_NE(message(cell.string(), false), "");
  EXPECT_EQ(message(cell.string(), false, {.kept = {"sweep_cell.json"}}), "");
}

TEST_F(OutputDir, ForceReplacesOnlyDocksimDirectoriesAndNeverProtectedOnes) {
  const fs::path mine = root_ / "thesis";
  fs::create_directories(mine);
  std::ofstream(mine / "chapter1.tex") << "precious";
  const std::string m = message(mine.string(), true);
  EXPECT_NE(m.find("--force replaces only a docksim output directory"), std::string::npos) << m;
  EXPECT_NE(message("/", true).find("the root directory"), std::string::npos);
  const fs::path cwd = fs::current_path();
  fs::current_path(make_run("cwd/sub", 1));
  EXPECT_NE(message(".", true).find("the working directory"), std::string::npos);
  std::ofstream(root_ / "cwd" / "summary.json") << "{}";  // a docksim marker in the parent too
  EXPECT_NE(message((root_ / "cwd").string(), true).find("its parents"), std::string::npos);
  fs::current_path(cwd);
  if (const char* home = std::getenv("HOME"); home && fs::is_directory(home) && !fs::is_empty(home)) {
    EXPECT_NE(message(home, true).find("the home directory"), std::string::npos);
  }
  std::ofstream(root_ / "file") << "x";
  EXPECT_NE(message((root_ / "file").string(), true).find("not a directory"), std::string::npos);
}

// `run --episodes 2 --force` into a directory of 10 episodes: the new directory replaces the old
// one whole at commit(), so no stale episode survives; without commit() (a failed run) the old
// one is left as it was.
TEST_F(OutputDir, StagedReplacementSwapsWholeAndFailsSafe) {
  const std::string run = make_run("run", 10);
  {
    StagedDir s(run);
    EXPECT_NE(s.path(), run);
    fs::create_directories(fs::path(s.path()) / "episodes");
    std::ofstream(fs::path(s.path()) / "episodes" / "episode_000.csv") << "t\n";
  }  // not committed: a failed run
  EXPECT_EQ(std::distance(fs::directory_iterator(fs::path(run) / "episodes"), fs::directory_iterator()), 10);
  EXPECT_EQ(std::distance(fs::directory_iterator(root_), fs::directory_iterator()), 1) << "the sibling is removed";
  StagedDir s(run);
  for (int k = 0; k < 2; ++k) {
    fs::create_directories(fs::path(s.path()) / "episodes");
    std::ofstream(fs::path(s.path()) / "episodes" / ("episode_00" + std::to_string(k) + ".csv")) << "t\n";
  }
  s.commit();
  EXPECT_EQ(std::distance(fs::directory_iterator(fs::path(run) / "episodes"), fs::directory_iterator()), 2);
  EXPECT_FALSE(fs::exists(fs::path(run) / "summary.json")) << "nothing of the old run is left";
  EXPECT_EQ(std::distance(fs::directory_iterator(root_), fs::directory_iterator()), 1) << "no old copy left beside it";
}

TEST_F(OutputDir, ClearKeepsTheKeptEntries) {
  const std::string run = make_run("cell", 3);
  std::ofstream(fs::path(run) / "claim.lock") << "";
  clear_output_dir(run, {.kept = {"claim.lock"}});
  EXPECT_TRUE(fs::exists(fs::path(run) / "claim.lock"));
  EXPECT_FALSE(fs::exists(fs::path(run) / "episodes"));
  EXPECT_FALSE(fs::exists(fs::path(run) / "summary.json"));
}

// One writer per directory: a second lock on it fails while the first is held (in another
// process, as a second `docksim train` would be, and in this one: flock is per open file), and is
// free again once the first is released — or once its process dies, with no lock file left.
TEST_F(OutputDir, ADirectoryLockRefusesASecondWriter) {
  const std::string run = (root_ / "train" / "seed_0").string();
  auto second_lock_message = [&] {
    try {
      DirLock again(run, "--out");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  {
    const DirLock lock(run, "--out");  // creates the directory
    EXPECT_TRUE(fs::is_directory(run));
    EXPECT_EQ(second_lock_message(), "--out " + run + ": another docksim process is writing this directory (it "
                                      "holds its lock); wait for it to end, or choose another --out");
    const pid_t child = ::fork();
    if (child == 0) {
      // The child shares the parent's locked descriptor (O_CLOEXEC closes it only at exec); its own
      // open is a second lock, refused like another process's.
      _exit(second_lock_message().empty() ? 1 : 0);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the child got the lock";
  }
  EXPECT_EQ(second_lock_message(), "");  // released
  // A process that dies holding the lock leaves nothing behind.
  const pid_t child = ::fork();
  if (child == 0) {
    const DirLock lock(run, "--out");
    _exit(0);  // no destructor: the kernel drops the lock
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_EQ(second_lock_message(), "");
  EXPECT_TRUE(fs::is_empty(run));
}

}  // namespace

// check_can_create: a writable place passes and keeps nothing of its probe; a path below a file
// names that file; an unwritable place names the system's reason (permissions are tested as a
// user in tests/cli/test_outputs_cli.sh: root ignores them).
TEST_F(OutputDir, CanCreateProbesTheNearestExistingDirectory) {
  auto message = [](const std::string& path) {
    try {
      check_can_create(path, "--out");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message((root_ / "new" / "deeper" / "run").string()), "");
  EXPECT_EQ(message((root_ / "file.csv").string()), "");
  EXPECT_TRUE(fs::is_empty(root_)) << "the probe or a directory was left behind";
  std::ofstream(root_ / "plain") << "x";
  EXPECT_EQ(message((root_ / "plain" / "run").string()),
            "--out " + (root_ / "plain" / "run").string() + ": cannot create it: " + (root_ / "plain").string() +
                " is not a directory");
  EXPECT_EQ(message("/proc/docksim-out"), "--out /proc/docksim-out: cannot write in /proc: No such file or directory");
}
