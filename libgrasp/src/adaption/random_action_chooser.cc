#include "grasp/adaption/random_action_chooser.h"

#include <stdexcept>
#include <string>

namespace grasp {

RandomActionChooser::RandomActionChooser(int num_actions, std::uint64_t seed)
    : num_actions_(num_actions), rng_(seed) {
  if (num_actions < 1) {
    throw std::invalid_argument(
        "RandomActionChooser: num_actions = " + std::to_string(num_actions) + " must be >= 1");
  }
}

ActionChoice RandomActionChooser::operator()(const TactileReading& /*current*/, double /*p*/,
                                             int /*n*/) {
  ActionChoice choice;
  choice.action_index = static_cast<int>(rng_.UniformInt(static_cast<std::uint64_t>(num_actions_)));
  return choice;
}

}  // namespace grasp
