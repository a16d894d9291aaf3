// Policy files: round trip, the numpy snippet of agents/README.md (run with /usr/bin/python3)
// against the C++ policy to 1e-5 for TD3, SAC and PPO policies of the paper's network size,
// and bad files (missing, truncated, not a zip, compressed, corrupt, wrong shapes, wrong
// observation size for the scenario) giving LoadErrors that say what does not match, and exit
// status 2 from `docksim run --controller`.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <regex>

#include "docksim/error.h"
#include "docksim/scenario.h"
#include "docksim/agents/policy_controller.h"
#include "rl_test_util.h"

namespace docksim::agents {
namespace {

using testing::read_text;
using testing::TempDir;

const std::string kSource = DOCKSIM_SOURCE_DIR;

Box space(int n, const std::string& prefix, float lo, float hi) {
  Box b;
  for (int i = 0; i < n; ++i) {
    b.names.push_back(prefix + std::to_string(i));
    b.low.push_back(lo);
    b.high.push_back(hi);
  }
  return b;
}

// A policy of the paper's shape (9 observations, [400, 300, 200, 100], 3 actions) with
// non-trivial normalisation statistics.
PolicyFile paper_sized_policy(const std::string& algo) {
  RunConfig c;
  c.algo = algo;
  auto agent = make_agent(c, 9, 3);
  nn::Rng rng(11);
  nn::Matrix obs(9, 50);
  nn::fill_uniform<float>(obs, rng, -8.0, 3.0);
  agent->normalizer().update(obs);
  PolicyFile p = agent->export_policy();
  p.observation_space = space(9, "o", -11, 11);
  p.action_space = space(3, "a", -1, 1);
  p.scenario_file = "scenarios/example.yaml";
  p.scenario_sha256 = std::string(64, '0');
  return p;
}

TEST(PolicyFile, RoundTripKeepsEverything) {
  TempDir dir("rt");
  for (const std::string algo : {"td3", "sac", "ppo"}) {
    const PolicyFile p = paper_sized_policy(algo);
    save_policy(dir / (algo + ".npz"), p);
    const PolicyFile q = load_policy(dir / (algo + ".npz"));
    EXPECT_EQ(q.algorithm, algo);
    EXPECT_EQ(q.net, p.net);
    EXPECT_EQ(q.observation_space.names, p.observation_space.names);
    EXPECT_EQ(q.observation_space.high, p.observation_space.high);
    EXPECT_EQ(q.obs_mean, p.obs_mean);
    EXPECT_EQ(q.obs_var, p.obs_var);
    EXPECT_EQ(q.squash, algo == "sac" ? "tanh" : "clip");
    EXPECT_EQ(q.action_take, 3);
    ASSERT_EQ(q.tensors.size(), 10u);
    for (std::size_t i = 0; i < q.tensors.size(); ++i) {
      EXPECT_EQ(q.tensors[i].name, p.tensors[i].name);
      EXPECT_EQ(q.tensors[i].data, p.tensors[i].data);
    }
    PolicyNet a(p), b(q);
    const std::vector<float> obs = {-6, 2, 0.3f, 0.5f, -0.1f, 0.02f, 0.4f, -0.2f, 0.1f};
    EXPECT_EQ(a.act(obs), b.act(obs));
  }
}

// The first ```python block after "## Policy files" in agents/README.md.
std::string readme_snippet() {
  const std::string md = read_text(kSource + "/agents/README.md");
  const auto section = md.find("## Policy files");
  const auto start = md.find("```python\n", section);
  const auto end = md.find("```\n", start + 10);
  if (section == std::string::npos || start == std::string::npos || end == std::string::npos) return "";
  return md.substr(start + 10, end - start - 10);
}

TEST(PolicyFile, ReadmeNumpySnippetMatchesCppTo1e5) {
  const std::string snippet = readme_snippet();
  ASSERT_FALSE(snippet.empty()) << "no python snippet under '## Policy files' in agents/README.md";
  TempDir dir("np");
  std::ofstream(dir / "run.py") << snippet << "\n"
      << "import sys\npolicy = load_policy(sys.argv[1])\n"
      << "for row in np.loadtxt(sys.argv[2], dtype=np.float32, ndmin=2):\n"
      << "    print(' '.join(repr(float(v)) for v in act(policy, row)))\n";
  nn::Rng rng(5);
  nn::Matrix obs(9, 20);
  nn::fill_uniform<float>(obs, rng, -10.0, 10.0);  // some beyond the clip of the normalisation
  {
    std::ofstream f(dir / "obs.txt");
    f.precision(9);
    for (nn::Index j = 0; j < obs.cols(); ++j) {
      for (nn::Index i = 0; i < obs.rows(); ++i) f << obs(i, j) << " ";
      f << "\n";
    }
  }
  for (const std::string algo : {"td3", "sac", "ppo"}) {
    PolicyFile p = paper_sized_policy(algo);
    if (algo == "ppo") p.normalize = false;  // both branches of the snippet
    save_policy(dir / "policy.npz", p);
    const std::string cmd = "/usr/bin/python3 " + (dir / "run.py") + " " + (dir / "policy.npz") + " " + (dir / "obs.txt") +
                            " > " + (dir / "out.txt") + " 2> " + (dir / "err.txt");
    ASSERT_EQ(std::system(cmd.c_str()), 0) << read_text(dir / "err.txt");
    std::ifstream out(dir / "out.txt");
    PolicyNet net(load_policy(dir / "policy.npz"));
    double worst = 0;
    for (nn::Index j = 0; j < obs.cols(); ++j) {
      const std::vector<float> o(obs.col(j).data(), obs.col(j).data() + 9);
      for (double a : net.act(o)) {
        double py = 0;
        ASSERT_TRUE(out >> py) << algo << ": python printed too few actions";
        worst = std::max(worst, std::abs(py - a));
      }
    }
    EXPECT_LT(worst, 1e-5) << algo;
  }
}

// ---- bad files ----------------------------------------------------------------------------
std::string load_error(const std::string& path) {
  try {
    load_policy(path);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "(no error)";
}

void write_bytes(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

TEST(PolicyFile, BadFilesSayWhatIsWrong) {
  TempDir dir("bad");
  const std::string good = dir / "good.npz";
  PolicyFile p = paper_sized_policy("td3");
  save_policy(good, p);
  const std::string bytes = read_text(good);

  EXPECT_NE(load_error(dir / "missing.npz").find("missing.npz: no such policy file"), std::string::npos);
  write_bytes(dir / "text.npz", "algorithm: td3\n");
  EXPECT_NE(load_error(dir / "text.npz").find("not a zip/.npz file"), std::string::npos) << load_error(dir / "text.npz");
  write_bytes(dir / "truncated.npz", bytes.substr(0, bytes.size() / 2));
  EXPECT_NE(load_error(dir / "truncated.npz").find("truncated"), std::string::npos) << load_error(dir / "truncated.npz");
  std::string corrupt = bytes;
  corrupt[bytes.size() / 2] ^= 0x55;
  write_bytes(dir / "corrupt.npz", corrupt);
  EXPECT_NE(load_error(dir / "corrupt.npz").find("CRC-32 mismatch"), std::string::npos) << load_error(dir / "corrupt.npz");
  std::string compressed = bytes;
  compressed[8] = 8;  // method of the first local header: deflate
  const auto cd = bytes.rfind(std::string("PK\x01\x02", 4), bytes.size());
  const auto first_cd = bytes.find(std::string("PK\x01\x02", 4));
  ASSERT_NE(cd, std::string::npos);
  compressed[first_cd + 10] = 8;
  write_bytes(dir / "deflate.npz", compressed);
  EXPECT_NE(load_error(dir / "deflate.npz").find("compressed zip entry"), std::string::npos) << load_error(dir / "deflate.npz");

  // A tensor of the wrong shape: the file, the tensor, the dimension, got and expected.
  PolicyFile wrong = p;
  wrong.tensors[2].cols = 200;
  wrong.tensors[2].data.resize(300 * 200);
  save_policy(dir / "shape.npz", wrong);
  EXPECT_NE(load_error(dir / "shape.npz").find("shape.npz: policy.layers.1.weight: cols mismatch (got 200, expected 400)"),
            std::string::npos) << load_error(dir / "shape.npz");
  PolicyFile missing = p;
  missing.tensors.pop_back();
  save_policy(dir / "notensor.npz", missing);
  EXPECT_NE(load_error(dir / "notensor.npz").find("policy.layers.4.bias: tensor missing (expected shape 3)"),
            std::string::npos) << load_error(dir / "notensor.npz");
  PolicyFile stats = p;
  stats.obs_var.pop_back();
  save_policy(dir / "stats.npz", stats);
  EXPECT_NE(load_error(dir / "stats.npz").find("obs_var: rows mismatch (got 8, expected 9)"), std::string::npos)
      << load_error(dir / "stats.npz");

  // A valid policy for another observation size than the scenario's.
  auto scenario = std::make_shared<const ScenarioDef>(load_scenario(kSource + "/scenarios/paper-2d.yaml"));
  DockingEnv env(scenario);
  PolicyFile small = p;
  small.observation_space = space(2, "x", -1, 1);
  small.net = {2, {8}, 3, nn::Activation::kReLU, nn::Activation::kTanh};
  small.obs_mean = {0, 0};
  small.obs_var = {1, 1};
  small.tensors = {{"policy.layers.0.weight", 8, 2, std::vector<float>(16, 0.1f)}, {"policy.layers.0.bias", 8, 1, std::vector<float>(8)},
                   {"policy.layers.1.weight", 3, 8, std::vector<float>(24, 0.1f)}, {"policy.layers.1.bias", 3, 1, std::vector<float>(3)}};
  save_policy(dir / "toy.npz", small);
  try {
    load_policy_controller(dir / "toy.npz", env);
    ADD_FAILURE() << "a 2-observation policy was accepted for paper-2d";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("observation size does not fit the scenario"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(got 2, expected 9)"), std::string::npos) << e.what();
  }

  // The CLI: exit status 2 and the message.
  for (const std::string f : {"missing.npz", "truncated.npz", "toy.npz"}) {
    const std::string cmd = std::string(DOCKSIM_CLI) + " run " + kSource + "/scenarios/paper-2d.yaml --episodes 1 --controller " +
                            (dir / f) + " --out " + (dir / "run") + " > /dev/null 2> " + (dir / "err.txt");
    const int status = std::system(cmd.c_str());
    EXPECT_EQ(WEXITSTATUS(status), 2) << f;
    EXPECT_NE(read_text(dir / "err.txt").find(f), std::string::npos) << read_text(dir / "err.txt");
  }
}

// A policy met with a scenario other than the one it was trained on: the same task with another
// reward (paper-2d-shaped.yaml against paper-2d.yaml) is a note naming the keys; another task (a
// current) is a warning naming them.
TEST(PolicyFile, AnotherScenarioFileIsANoteWhenOnlyTheRewardDiffers) {
  const std::string policy = kSource + "/assets/policies/paper-2d-td3.npz";
  const PolicyFile p = load_policy(policy);
  ASSERT_EQ(p.scenario_file, "scenarios/paper-2d-shaped.yaml");
  auto fits = [&](const std::string& scenario, std::vector<std::string>& notes) {
    DockingEnv env(std::make_shared<const ScenarioDef>(load_scenario(scenario)));
    return check_policy_fits(p, env.observation_space(), env.action_space(), scenario, policy, &notes);
  };
  std::vector<std::string> notes;
  EXPECT_TRUE(fits(kSource + "/scenarios/paper-2d-shaped.yaml", notes).empty());
  EXPECT_TRUE(notes.empty());
  EXPECT_TRUE(fits(kSource + "/scenarios/paper-2d.yaml", notes).empty());
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("only in name, description, task.reward.shaping, outputs.dir: the same task with another reward"),
            std::string::npos) << notes[0];
  notes.clear();
  const auto warnings = fits(kSource + "/scenarios/cross-current-2d.yaml", notes);
  EXPECT_TRUE(notes.empty());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("trained on a scenario file with other content"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("current.type"), std::string::npos) << warnings[0];
}

}  // namespace
}  // namespace docksim::agents
