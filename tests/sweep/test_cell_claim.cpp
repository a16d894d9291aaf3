// Cell claims (agents/include/docksim/agents/sweep/cell_claim.h) between real processes: a held claim cannot be
// taken, claim_holder says who holds it, the kernel releases it when the holder is killed (no
// stale claim), a child that inherited the claim keeps it after its parent is killed, and a cell
// is done only with a complete evaluation JSON.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include "docksim/agents/sweep/cell_claim.h"

namespace docksim::sweep {
namespace {

namespace fs = std::filesystem;

class CellClaimTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("docksim_claim_" +
                                         std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                         "_" + std::to_string(::getpid())))
               .string();
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // A child process that claims the cell, tells us through a pipe, then runs `then` (or waits).
  pid_t claiming_child(bool exec_sleep = false) {
    int p[2];
    EXPECT_EQ(::pipe(p), 0);
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::close(p[0]);
      auto claim = CellClaim::try_claim(dir_, "test child");
      if (exec_sleep && ::fork() == 0) {  // a grandchild that inherits the lock, like docksim train
        ::close(p[1]);
        ::execlp("sleep", "sleep", "30", static_cast<char*>(nullptr));
        ::_exit(127);
      }
      const char ok = claim ? 'y' : 'n';
      (void)!::write(p[1], &ok, 1);
      ::pause();
      ::_exit(0);
    }
    ::close(p[1]);
    char ok = 0;
    EXPECT_EQ(::read(p[0], &ok, 1), 1);
    ::close(p[0]);
    EXPECT_EQ(ok, 'y');
    return pid;
  }
  std::string dir_;
};

TEST_F(CellClaimTest, HeldClaimIsExclusiveAndReleasedWhenTheHolderIsKilled) {
  EXPECT_FALSE(claim_holder(dir_));  // never claimed
  const pid_t child = claiming_child();
  EXPECT_FALSE(CellClaim::try_claim(dir_, "test parent"));
  const auto holder = claim_holder(dir_);
  ASSERT_TRUE(holder);
  EXPECT_EQ((*holder)["pid"], child);
  EXPECT_EQ((*holder)["executor"], "test child");
  ::kill(child, SIGKILL);  // no clean-up runs
  ::waitpid(child, nullptr, 0);
  EXPECT_FALSE(claim_holder(dir_));
  {
    auto mine = CellClaim::try_claim(dir_, "test parent");
    ASSERT_TRUE(mine);
    EXPECT_EQ((*claim_holder(dir_))["pid"], ::getpid());
  }
  EXPECT_FALSE(claim_holder(dir_));  // released by the destructor
  EXPECT_FALSE(fs::exists(fs::path(dir_) / "claim.json"));
}

TEST_F(CellClaimTest, AnInheritingChildKeepsTheClaimAfterItsParentIsKilled) {
  const pid_t child = claiming_child(/*exec_sleep=*/true);
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_TRUE(claim_holder(dir_)) << "the sleeping grandchild holds the lock's descriptor";
  EXPECT_FALSE(CellClaim::try_claim(dir_, "test parent"));
  // End the grandchild (an orphan now): find it as the process with the lock file open.
  bool killed = false;
  for (const auto& p : fs::directory_iterator("/proc")) {
    const std::string name = p.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::error_code ec;
    for (const auto& fd : fs::directory_iterator(p.path() / "fd", ec)) {
      std::error_code ec2;
      if (fs::read_symlink(fd.path(), ec2) == fs::path(dir_) / "claim.lock") {
        ::kill(std::stoi(name), SIGKILL);
        killed = true;
      }
    }
  }
  ASSERT_TRUE(killed);
  for (int i = 0; i < 100 && claim_holder(dir_); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(claim_holder(dir_));
  EXPECT_TRUE(CellClaim::try_claim(dir_, "test parent"));
}

TEST_F(CellClaimTest, DoneMeansACompleteEvaluation) {
  EvalSpec e;
  e.episodes = 3;
  fs::create_directories(dir_);
  EXPECT_FALSE(cell_done(dir_, e));
  std::ofstream(fs::path(dir_) / "eval_full.json") << R"({"runs": [{"episodes": 3, "success_rate": 0.5}]})";
  EXPECT_TRUE(cell_done(dir_, e));
  e.episodes = 100;  // another protocol's evaluation is not this one
  EXPECT_FALSE(cell_done(dir_, e));
  std::ofstream(fs::path(dir_) / "eval_full.json") << R"({"runs": [{"episodes": 100,)";
  EXPECT_FALSE(cell_done(dir_, e));
}

}  // namespace
}  // namespace docksim::sweep
