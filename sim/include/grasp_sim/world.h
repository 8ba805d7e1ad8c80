#pragma once
/// @file
/// The Bullet world: z up, SI units, fixed time step. (Placeholder: filled by the sim work.)

namespace grasp::sim {

class World {
 public:
  World();
  double time_step_s() const { return time_step_s_; }

 private:
  double time_step_s_ = 1.0 / 480.0;
};

}  // namespace grasp::sim
