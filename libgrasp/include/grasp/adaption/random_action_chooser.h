#pragma once
/// @file
/// The random-action baseline's action chooser: at every decision a uniformly random action of A,
/// whatever the reading and its estimate. Passed to GraspAdapter::Run, it keeps the adapter's stop
/// rules 1-3 (grasp_adapter.h) and never stops by rule 4, so it tells how much of the method's
/// result comes from choosing the action by eq. 5 rather than from moving the hand at all.

#include <cstdint>

#include "grasp/adaption/grasp_adapter.h"
#include "grasp/common/random.h"
#include "grasp/tactile/tactile_reading.h"

namespace grasp {

/// A ChooseAction of uniformly random actions. Every decision draws one UniformInt(num_actions)
/// from the one stream Rng(seed), so the same seed gives the same actions; a copy carries its
/// own copy of the stream.
class RandomActionChooser {
 public:
  /// Throws std::invalid_argument if num_actions < 1.
  RandomActionChooser(int num_actions, std::uint64_t seed);

  /// The next random action; predicts nothing (predicted_p NaN, no scores).
  ActionChoice operator()(const TactileReading& current, double p, int n);

 private:
  int num_actions_;
  Rng rng_;
};

}  // namespace grasp
