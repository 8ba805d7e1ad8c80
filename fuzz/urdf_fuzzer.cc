// libFuzzer harness: the hand URDF (sim: ParseHandUrdf, through urdfdom and TinyXML).
//
// Every rejection must be an InputError (or std::invalid_argument) naming the source. An accepted
// hand must also be usable: forward kinematics at the zero posture and the mimic relations at a
// half-closed actuator give finite poses and joint positions.

#include <cstddef>
#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "fuzz_support.h"
#include "grasp_sim/hand/urdf_hand_loader.h"

namespace {
constexpr const char* kSource = "fuzz_hand.urdf";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(grasp::fuzz::AsText(data, size));
  grasp::sim::HandDescription hand;
  if (!grasp::fuzz::AcceptsOrRejectsCleanly(
          [&] { hand = grasp::sim::ParseHandUrdf(text, kSource); }, kSource)) {
    return 0;
  }
  grasp::fuzz::Check(hand.links.size() == hand.joints.size() + 1, "links != joints + 1");
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<int>(hand.joints.size()));
  for (const Eigen::Isometry3d& X_HL : hand.LinkPosesInHand(q)) {
    grasp::fuzz::Check(X_HL.matrix().allFinite(), "non-finite link pose at q = 0");
  }
  hand.actuator.joint = 0;
  grasp::fuzz::Check(hand.JointPositionsForActuator(0.5).allFinite(),
                     "non-finite mimic joint positions");
  return 0;
}
