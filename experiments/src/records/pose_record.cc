#include "records/pose_record.h"

#include <string>
#include <vector>

#include "grasp/tactile/tactile_reading.h"

namespace grasp::cli {

PoseRecord PoseRecord::Of(const Eigen::Isometry3d& X) {
  return {X.translation(), Eigen::Quaterniond(X.rotation())};
}

Eigen::Isometry3d PoseRecord::ToIsometry() const { return PoseFromJson(PoseRecordJson(*this)); }

nlohmann::json PoseRecordJson(const PoseRecord& pose) {
  return {{"p", {pose.p.x(), pose.p.y(), pose.p.z()}},
          {"q", {pose.q.w(), pose.q.x(), pose.q.y(), pose.q.z()}}};
}

PoseRecord ReadPose(const JsonField& f) {
  f.OnlyKeys({"p", "q"});
  std::vector<double> p, q;
  for (const JsonField& v : f.At("p").Items()) p.push_back(v.Number());
  for (const JsonField& v : f.At("q").Items()) q.push_back(v.Number());
  if (p.size() != 3 || q.size() != 4) f.Fail("must be {\"p\": [x, y, z], \"q\": [w, x, y, z]}");
  PoseRecord pose;
  pose.p = Eigen::Vector3d(p[0], p[1], p[2]);
  pose.q = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  return pose;
}

GraspType ReadGraspType(const JsonField& f) {
  const std::string name = f.String();
  try {
    return GraspTypeFromString(name);
  } catch (const InputError&) {
    f.Fail("unknown grasp type '" + name + "'");
  }
}

}  // namespace grasp::cli
