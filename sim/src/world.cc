#include "grasp_sim/world.h"

#include <btBulletDynamicsCommon.h>

namespace grasp::sim {

World::World() = default;

}  // namespace grasp::sim
