// Every reported dock has the nose in the bore: `docksim run` of the shipped policy, of the old
// TD3 policy whose "docks" lay beside the tube (tests/agents/data/, trained under the paper's
// box), and of the baseline in 6 DOF; each episode's "docked" in summary.json is recomputed
// from the last row of its trajectory CSV with the bore's numbers written out here (x in
// [-1.8, 0], |y| <= 0.16 m, and |z| in 6 DOF, |yaw|, |pitch| <= 0.3 rad), independently of the
// engine's success test.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "docksim/csv_io.h"
#include "rl_test_util.h"

namespace docksim::agents {
namespace {

using testing::read_text;
using testing::TempDir;

const std::string kSource = DOCKSIM_SOURCE_DIR;

struct RunCheck {
  int episodes = 0, docked = 0, outside_contacts = 0;
};

// Runs `docksim run ARGS --out DIR` and checks every episode against its trajectory's last row.
RunCheck run_and_check(const std::string& args, const TempDir& dir, bool six_dof) {
  const std::string out = dir / "run";
  const std::string cmd = std::string(DOCKSIM_CLI) + " run " + args + " --out " + out + " > " + (dir / "out.txt") +
                          " 2> " + (dir / "err.txt");
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0) << read_text(dir / "err.txt");
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(out + "/summary.json"));
  RunCheck c;
  for (const auto& e : j["records"]) {
    const int k = e["episode"].get<int>();
    const CsvTable t = read_numeric_csv(fmt::format("{}/episodes/episode_{:03d}.csv", out, k));
    auto col = [&](const char* name) {
      for (std::size_t i = 0; i < t.header.size(); ++i)
        if (t.header[i] == name) return t.rows.back()[i];
      ADD_FAILURE() << "no column " << name;
      return std::nan("");
    };
    const double x = col("nose_x"), y = col("nose_y"), z = col("nose_z"), yaw = col("psi"), pitch = col("theta");
    const double off_axis = six_dof ? std::hypot(y, z) : std::fabs(y);
    const bool in_bore = x >= -1.8 && x <= 0.0 && off_axis <= 0.16 && std::fabs(yaw) <= 0.3 &&
                         (!six_dof || std::fabs(pitch) <= 0.3);
    const bool docked = e["success"].get<bool>();
    EXPECT_EQ(docked, in_bore) << "episode " << k << ": nose (" << x << ", " << y << ", " << z << "), yaw " << yaw;
    EXPECT_EQ(e["inside_capture"].get<bool>(), x >= -1.8 && x <= 0.0 && off_axis <= 0.16) << "episode " << k;
    EXPECT_NEAR(e["final_nose_m"][1].get<double>(), y, 1e-12);
    ++c.episodes;
    c.docked += docked;
    c.outside_contacts += e["contacts_outside"].get<int>();
  }
  EXPECT_EQ(c.docked, j["docked"].get<int>());
  return c;
}

TEST(TrueDocks, TheOldTd3PolicyNoLongerDocksBesideTheTube) {
  TempDir dir("beside");
  const RunCheck c = run_and_check(kSource + "/scenarios/paper-2d.yaml --controller " + kSource +
                                       "/tests/agents/data/td3-docks-beside-the-tube.npz --episodes 10",
                                   dir, false);
  EXPECT_EQ(c.episodes, 10);
  EXPECT_LE(c.docked, 3) << "under the paper's box it 'docked' 99/100, about 90 of them beside the tube";
  EXPECT_GT(c.outside_contacts, 10) << "it rubs the outside of the station";
}

TEST(TrueDocks, TheShippedPoliciesDockInTheBore) {
  for (const std::string policy : {"paper-2d-ppo.npz", "paper-2d-td3.npz", "paper-2d-sac.npz"}) {  // td3: the README's main job
    TempDir dir("shipped");
    const RunCheck c = run_and_check(kSource + "/scenarios/paper-2d.yaml --controller " + kSource +
                                         "/assets/policies/" + policy + " --episodes 20 --seed 2000",
                                     dir, false);
    EXPECT_GE(c.docked, 19) << policy;
  }
}

TEST(TrueDocks, TheShipped6DofPoliciesDockInTheBore) {
  for (const std::string policy : {"pyramid-3d-ppo.npz", "pyramid-3d-td3.npz", "pyramid-3d-sac.npz"}) {
    TempDir dir("shipped3d");
    const RunCheck c = run_and_check(kSource + "/scenarios/pyramid-3d.yaml --controller " + kSource +
                                         "/assets/policies/" + policy + " --episodes 20 --seed 2000",
                                     dir, true);
    EXPECT_GE(c.docked, 18) << policy;
  }
}

TEST(TrueDocks, TheBaselineDocksInTheBoreIn6Dof) {
  TempDir dir("six");
  const RunCheck c = run_and_check(kSource + "/scenarios/pyramid-3d.yaml --episodes 10 --seed 5", dir, true);
  EXPECT_EQ(c.docked, 10);
}

}  // namespace
}  // namespace docksim::agents
