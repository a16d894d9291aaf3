// docksim compare's numbers (agents/include/docksim/agents/sweep/sweep_compare.h): score matrices of
// different sweeps, tasks renamed and intersected, the probability of improvement by hand, and
// one clear error for each bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "docksim/error.h"
#include "docksim/agents/sweep/sweep_compare.h"

namespace docksim::sweep {
namespace {

namespace fs = std::filesystem;

// A sweep output directory holding aggregate/scores/<method>.csv with the given text.
std::string sweep_dir(const std::string& name, const std::string& method, const std::string& csv) {
  const fs::path d = fs::temp_directory_path() / ("docksim_compare_" + std::to_string(::getpid())) / name;
  fs::create_directories(d / "aggregate" / "scores");
  std::ofstream(d / "aggregate" / "scores" / (method + ".csv")) << csv;
  return d.string();
}

std::string error_of(const CompareSpec& s) {
  try {
    compare_numbers(s);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SweepCompare, RenamedTasksIntersectAndThePairsAreMannWhitneyByHand) {
  // a: two tasks (its 2D one under another name), b: the 2D task only.
  const std::string a = sweep_dir("a", "td3", "paper-2d-shaped,pyramid-3d\n1,0.9\n1,1\n0.5,1\n");
  const std::string b = sweep_dir("b", "ppo", "paper-2d\n0.9\n1\n");
  CompareSpec s;
  s.sources = {{"td3", a, ""}, {"ppo", b, ""}};
  s.task_names = {{"paper-2d-shaped", "paper-2d"}};
  s.bootstrap = 200;
  const auto j = compare_numbers(s);
  EXPECT_EQ(j["tasks"], nlohmann::json({"paper-2d"}));
  EXPECT_EQ(j["methods"], nlohmann::json({"td3", "ppo"}));
  // td3 {1, 1, 0.5} against ppo {0.9, 1}: of 6 pairs, 1 > 0.9 twice, 1 = 1 twice (half each), 0.5 loses both: 3/6.
  ASSERT_EQ(j["probability_of_improvement"].size(), 2u);
  for (const auto& p : j["probability_of_improvement"]) {
    if (p["x"] == "td3") EXPECT_DOUBLE_EQ(p["point"].get<double>(), 3.0 / 6.0);
    else EXPECT_DOUBLE_EQ(p["point"].get<double>(), 1.0 - 3.0 / 6.0);
  }
  EXPECT_EQ(j["aggregate"]["td3"]["runs"].get<int>(), 3);
  EXPECT_EQ(j["aggregate"]["ppo"]["tasks"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(j["aggregate"]["ppo"]["mean"]["point"].get<double>(), 0.95);
}

TEST(SweepCompare, BadInputsNameTheFileOrTheLabel) {
  const std::string a = sweep_dir("c", "td3", "paper-2d\n1\n");
  const std::string b = sweep_dir("d", "ppo", "pyramid-3d\n1\n");
  const std::string bad = sweep_dir("e", "sac", "paper-2d\n1.5\n");
  const std::string two = sweep_dir("f", "sac", "paper-2d\n1\n");
  sweep_dir("f", "sac-authors", "paper-2d\n1\n");
  auto spec = [](std::vector<CompareSource> src) {
    CompareSpec s;
    s.sources = std::move(src);
    s.bootstrap = 100;
    return s;
  };
  EXPECT_NE(error_of(spec({{"x", a, ""}, {"y", b, ""}})).find("no task common to every method (got x: paper-2d; y: pyramid-3d)"),
            std::string::npos) << error_of(spec({{"x", a, ""}, {"y", b, ""}}));
  EXPECT_NE(error_of(spec({{"x", a, ""}, {"x", a, ""}})).find("x: label given twice"), std::string::npos);
  EXPECT_NE(error_of(spec({{"x", a, ""}, {"y", bad, ""}})).find("sac.csv:2:1: y: expected a success rate in [0, 1] (got 1.5)"),
            std::string::npos) << error_of(spec({{"x", a, ""}, {"y", bad, ""}}));
  EXPECT_NE(error_of(spec({{"x", a, ""}, {"y", two, ""}})).find("several methods (sac, sac-authors): name one"), std::string::npos);
  EXPECT_NE(error_of(spec({{"x", a, ""}, {"y", two, "ppo"}})).find("ppo.csv: y: cannot open file"), std::string::npos);
  EXPECT_NE(error_of(spec({{"x", a, ""}})).find("expected at least two methods"), std::string::npos);
  EXPECT_EQ(error_of(spec({{"x", a, ""}, {"y", two, "sac-authors"}})), "no error");
}

}  // namespace
}  // namespace docksim::sweep
