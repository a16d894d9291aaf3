// docksim — anything that turns observations into actions: the classical baseline, a trained
// policy. Controllers see only the environment's observation (env.h).
#pragma once

#include <span>
#include <string>
#include <vector>

namespace docksim::agents {

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  virtual void reset() = 0;  // start of an episode
  virtual std::vector<double> act(std::span<const float> obs) = 0;
};

}  // namespace docksim::agents
