// The algorithm registry (agents/algorithms.h): every entry is complete and consistent, and the
// trainer's config, checks and factory go through it.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "docksim/agents/agent.h"
#include "docksim/agents/algorithms.h"
#include "docksim/agents/ppo.h"
#include "docksim/agents/td3.h"
#include "docksim/agents/trainer.h"

using namespace docksim::agents;

TEST(Algorithms, EveryEntryIsCompleteAndItsKeysCarryItsName) {
  std::set<std::string> names;
  ASSERT_EQ(algorithms().size(), algorithm_names().size());
  for (const Algorithm& a : algorithms()) {
    EXPECT_TRUE(names.insert(a.name).second) << "registered twice: " << a.name;
    ASSERT_TRUE(a.assign && a.fields && a.problem && a.make_agent && a.learning_starts) << a.name;
    std::any config = a.defaults;
    const ConfigFields fields = a.fields(config);
    EXPECT_FALSE(fields.empty()) << a.name;
    for (const ConfigField& f : fields) {
      EXPECT_EQ(f.key.rfind(a.name + ".", 0), 0u) << f.key;
      EXPECT_EQ(value_problem(f), "") << f.key << ": the default is outside its own domain";
    }
    EXPECT_EQ(a.problem(config, true), "") << a.name << ": its defaults break its own cross-key limits";
    const std::unique_ptr<Agent> agent = a.make_agent(config, 4, 2, 7);
    ASSERT_NE(agent, nullptr);
    EXPECT_EQ(agent->algorithm(), a.name);
    EXPECT_GE(a.learning_starts(config), 0);
    EXPECT_EQ(&algorithm(a.name), &a);
  }
  EXPECT_EQ(names, std::set<std::string>({"td3", "sac", "ppo"}));
  EXPECT_THROW(algorithm("dqn"), std::invalid_argument);
}

TEST(Algorithms, RunConfigHoldsEveryAlgorithmAndChecksThroughTheRegistry) {
  RunConfig c;
  EXPECT_EQ(c.algorithm_configs.size(), algorithms().size());
  // The keys: train.* first, then each algorithm's in registration order.
  const ConfigFields fields = run_fields(c);
  std::vector<std::string> order;
  for (const ConfigField& f : fields) {
    const std::string section = f.key.substr(0, f.key.find('.'));
    if (order.empty() || order.back() != section) order.push_back(section);
  }
  EXPECT_EQ(order, (std::vector<std::string>{"train", "td3", "sac", "ppo"}));
  // Setting a key through the fields changes the struct of()'s reference reads.
  set_config(fields, "td3.batch_size", "32", "--set");
  EXPECT_EQ(c.of<Td3Config>().batch_size, 32);
  // A cross-key limit applies to the algorithm that trains only; an unknown activation to any.
  c.of<Td3Config>().buffer_size = 1000;
  c.of<Td3Config>().batch_size = 1001;
  c.algo = "ppo";
  EXPECT_NO_THROW(check_run_config(c));
  c.algo = "td3";
  EXPECT_THROW(check_run_config(c), std::invalid_argument);
  c = RunConfig{};
  c.algo = "ppo";
  c.of<Td3Config>().activation = "swish";
  try {
    check_run_config(c);
    FAIL() << "an unknown activation of td3 passed";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "td3.activation: unknown activation (got 'swish', expected relu or tanh)");
  }
  // Copies are deep: a copy's change leaves the original as it was.
  RunConfig d = c;
  d.of<Td3Config>().activation = "tanh";
  EXPECT_EQ(c.of<Td3Config>().activation, "swish");
}

// `docksim train --resume` takes the fields of its config, assigns the checkpoint's config to it
// and then applies --set through those fields: assignment must keep them pointing at its values.
TEST(Algorithms, FieldsStayValidWhenTheConfigIsAssigned) {
  RunConfig c;
  const ConfigFields fields = run_fields(c);
  RunConfig recorded;
  recorded.of<Td3Config>().batch_size = 77;
  recorded.of<PpoConfig>().activation = "relu";
  c = recorded;
  EXPECT_EQ(c.of<Td3Config>().batch_size, 77);
  set_config(fields, "td3.batch_size", "78", "--set");
  set_config(fields, "ppo.activation", "tanh", "--set");
  EXPECT_EQ(c.of<Td3Config>().batch_size, 78);
  EXPECT_EQ(c.of<PpoConfig>().activation, "tanh");
  c = RunConfig{};  // move assignment as well
  set_config(fields, "td3.batch_size", "79", "--set");
  EXPECT_EQ(c.of<Td3Config>().batch_size, 79);
  EXPECT_EQ(recorded.of<Td3Config>().batch_size, 77);
}

TEST(Algorithms, DataParallelSplitIsTheAlgorithmsOwn) {
  RunConfig c;
  c.algo = "ppo";
  c.of<PpoConfig>().n_steps = 64;
  c.of<PpoConfig>().batch_size = 16;
  split_for_ranks(c, 2);
  EXPECT_EQ(c.of<PpoConfig>().n_steps, 32);
  EXPECT_EQ(c.of<PpoConfig>().batch_size, 8);
  EXPECT_THROW(split_for_ranks(c, 3), std::invalid_argument);  // 32 and 8 do not divide by 3
  c.algo = "td3";
  EXPECT_THROW(split_for_ranks(c, 2), std::invalid_argument);
  EXPECT_EQ(data_parallel_algorithms(), "PPO");
}
