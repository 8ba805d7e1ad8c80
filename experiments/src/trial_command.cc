// `grasp trial`: one simulated grasp of a built-in object, one JSON line on stdout.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "grasp/common/error.h"
#include "grasp/common/random.h"
#include "grasp_sim/builtin_shapes.h"
#include "grasp_sim/grasp_executor.h"
#include "grasp_sim/hand.h"
#include "grasp_sim/sim_config.h"

namespace grasp::cli {
namespace {

namespace fs = std::filesystem;

// The object's yaw on the table is drawn uniformly in +-kMaxYawRad from the trial's seed [rad].
constexpr double kMaxYawRad = 15.0 * M_PI / 180.0;

struct TrialOptions {
  std::string object = "box";
  std::uint64_t seed = 0;
  std::string grasp_pose;  // "x,y,z,roll,pitch,yaw" of H in W, or empty for the default
  std::string config;      // sim config file, or empty for <assets>/configs/sim.yaml
  std::string hand;        // hand YAML, or empty for <assets>/hands/two_finger_adaptive.yaml
};

// The assets directory: GRASP_ASSETS_DIR, else the first "assets" found walking up from the
// executable's directory, else ./assets.
fs::path AssetsDir() {
  if (const char* env = std::getenv("GRASP_ASSETS_DIR"); env != nullptr && *env != '\0') return env;
  std::error_code ec;
  fs::path dir = fs::read_symlink("/proc/self/exe", ec).parent_path();
  for (int up = 0; !ec && up < 6 && !dir.empty(); ++up, dir = dir.parent_path()) {
    if (fs::exists(dir / "assets" / "configs" / "sim.yaml")) return dir / "assets";
    if (dir == dir.parent_path()) break;
  }
  return fs::path("assets");
}

Eigen::Isometry3d ParsePose(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    if (item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(value)) {
      throw InputError("--grasp-pose '" + text + "': '" + item + "' is not a number");
    }
    v.push_back(value);
  }
  if (v.size() != 6) throw InputError("--grasp-pose '" + text + "': needs 6 numbers x,y,z,roll,pitch,yaw [m, rad]");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  X.linear() = (Eigen::AngleAxisd(v[5], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(v[4], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(v[3], Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return X;
}

nlohmann::json PoseJson(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return {{"p", {X.translation().x(), X.translation().y(), X.translation().z()}}, {"q", {q.w(), q.x(), q.y(), q.z()}}};
}

void RunTrial(const TrialOptions& options) {
  const fs::path assets = AssetsDir();
  const sim::SimConfig config = sim::LoadSimConfig(options.config.empty() ? assets / "configs/sim.yaml" : fs::path(options.config));
  const sim::HandDescription hand_description =
      sim::LoadHandDescription(options.hand.empty() ? assets / "hands/two_finger_adaptive.yaml" : fs::path(options.hand));
  const sim::ObjectModel model = sim::BuiltInObject(options.object);
  const std::uint64_t trial_seed = DeriveSeed(options.seed, options.object, 0);
  Rng rng(trial_seed);
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.rotate(Eigen::AngleAxisd(rng.Uniform(-kMaxYawRad, kMaxYawRad), Eigen::Vector3d::UnitZ()));
  X_WO.translation().z() = sim::LowestPointBelowOrigin(model);

  sim::World world(config.physics);
  const sim::ObjectHandle object = world.AddObject(model, X_WO);
  const Eigen::Isometry3d X_WH_grasp = options.grasp_pose.empty()
                                           ? sim::TopDownGraspPose(model, X_WO, hand_description)
                                           : ParsePose(options.grasp_pose);
  const double preshape = hand_description.actuator.open_position_rad;
  const Eigen::Isometry3d X_WH_pre = X_WH_grasp * Eigen::Translation3d(0, 0, -config.executor.pregrasp_distance_m);
  sim::Hand hand(world, hand_description, X_WH_pre, preshape);
  sim::GraspExecutor executor(world, hand, object, config.executor);
  const sim::GraspOutcome out = executor.Run(X_WH_grasp, preshape);

  nlohmann::json phases = nlohmann::json::array();
  for (const sim::PhaseTiming& p : out.phases) {
    phases.push_back({{"name", p.name}, {"sim_time_s", p.sim_time_s}, {"wall_time_s", p.wall_time_s}});
  }
  const nlohmann::json line = {
      {"object", options.object},     {"stand_in", true},
      {"seed", options.seed},         {"trial_seed", trial_seed},
      {"status", sim::ToString(out.status)}, {"sim_status", sim::ToString(out.sim_status)},
      {"stalled", out.stalled},       {"contact_links", out.contact_links_at_reading},
      {"X_WH_grasp", PoseJson(X_WH_grasp)}, {"displacement_in_hand_m", out.displacement_m},
      {"rotation_in_hand_rad", out.rotation_rad}, {"phases", phases},
      {"time_step_s", config.physics.time_step_s}, {"config_hash", config.hash}};
  std::cout << line.dump() << "\n";
}

}  // namespace

void RegisterTrialCommand(CLI::App& app) {
  auto options = std::make_shared<TrialOptions>();
  auto* cmd = app.add_subcommand("trial", "Run one simulated grasp (place, approach, close, lift, hold, shake) "
                                          "and print one JSON line");
  std::string names;
  for (const std::string& n : sim::BuiltInObjectNames()) names += (names.empty() ? "" : ", ") + n;
  cmd->add_option("--object", options->object, "Object to grasp (built-in: " + names + ")")->capture_default_str();
  cmd->add_option("--seed", options->seed, "Seed of the trial (draws the object's yaw)")->capture_default_str();
  cmd->add_option("--grasp-pose", options->grasp_pose,
                  "Hand pose x,y,z,roll,pitch,yaw of H in W [m, rad]; default: top down, centred on the object");
  cmd->add_option("--config", options->config, "Simulation config YAML (default: assets/configs/sim.yaml)");
  cmd->add_option("--hand", options->hand, "Hand YAML (default: assets/hands/two_finger_adaptive.yaml)");
  cmd->callback([options] { RunTrial(*options); });
}

}  // namespace grasp::cli
