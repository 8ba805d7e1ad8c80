// `grasp trial`: one simulated grasp trial in a GraspScene, one JSON line on stdout.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/integer_option.h"
#include "cli/mesh_object_flags.h"
#include "grasp/adaption/action_set.h"
#include "grasp/common/error.h"
#include "grasp/common/random.h"
#include "grasp/planner/grasp_planner.h"
#include "grasp/planner/prototype_dictionary.h"
#include "grasp_sim/common/rpy.h"
#include "grasp_sim/hand/palm_face_frame.h"
#include "grasp_sim/objects/builtin_shapes.h"
#include "grasp_sim/objects/object_library.h"
#include "grasp_sim/scene/failure_anatomy.h"
#include "grasp_sim/scene/grasp_scene.h"
#include "grasp_sim/tactile/tactile_image_io.h"
#include "pipeline/pipeline_context.h"
#include "trials/trial_setup.h"
#include "trials/trial_snapshots.h"

namespace grasp::cli {
namespace {

namespace fs = std::filesystem;

struct TrialOptions {
  std::string object = "006_mustard_bottle";
  std::uint64_t seed = 0;
  std::string ycb_dir;                  // YCB mirror, or empty for GRASP_YCB_DIR / stand-ins
  std::string grasp_pose;               // "x,y,z,roll,pitch,yaw" of H in W, or empty
  std::string plan;                     // prototype dictionary JSON, or empty
  double scripted_clearance_m = 0.015;  // the scripted grasp's palm face above the object's top
  std::string dump_tactile;             // directory for the reading's PNG + text, or empty
  std::string snapshots;                // directory for the snapshot PNGs, or empty
  std::string config;                   // sim config, or empty for <assets>/configs/sim.yaml
  std::string hand;  // hand YAML, or empty for <assets>/hands/two_finger_adaptive.yaml
  std::vector<std::string> package_path;  // roots for the hand URDF's package:// meshes
  std::string camera;                // camera config, or empty for <assets>/configs/camera.yaml
  std::string scene;                 // scene config, or empty for <assets>/configs/scene.yaml
  std::vector<std::string> actions;  // names of the default action set, executed after the grasp
};

// The indices of `names` in the default action set (ActionSet(): the paper's, reproduce.yaml's
// `actions`); throws InputError naming an unknown one and the set.
std::vector<int> ActionIndices(const ActionSet& set, const std::vector<std::string>& names) {
  std::vector<int> out;
  for (const std::string& name : names) out.push_back(set.Find(name, "grasp trial: --action"));
  return out;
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
  if (v.size() != 6) {
    throw InputError("--grasp-pose '" + text + "': needs 6 numbers x,y,z,roll,pitch,yaw [m, rad]");
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  X.linear() = sim::RotationFromRpy({v[3], v[4], v[5]});
  return X;
}

// The object and where it came from: "ycb", "stand-ins", "built-in" or "mesh".
struct LoadedObject {
  sim::ObjectModel model;
  std::string source;
};

LoadedObject LoadObject(const TrialOptions& o, const MeshObjectFlags& mesh,
                        const fs::path& assets) {
  if (mesh.given()) {
    // An object in no manifest: the YCB mirror plays no part.
    const sim::ObjectLibrary library(std::nullopt, assets / "objects");
    const sim::ObjectLoadReport report = *LoadMeshObjectFromFlags(mesh, library);
    std::cerr << "grasp trial: " << mesh.mesh << ": " << report.model.parts.size()
              << " convex parts ("
              << (library.decomposition().decompositions() > 0 ? "decomposed now, cached"
                                                               : "from the cache")
              << "), mass " << report.model.mass_kg << " kg (" << report.mass_source << ")\n";
    return {report.model, "mesh"};
  }
  if (sim::IsBuiltInObject(o.object)) return {sim::BuiltInObject(o.object), "built-in"};
  const auto ycb =
      sim::ResolveYcbDir(o.ycb_dir.empty() ? std::nullopt : std::optional<std::string>(o.ycb_dir));
  const sim::ObjectLibrary library(ycb, assets / "objects");
  LoadedObject loaded{library.Load(o.object), library.using_stand_ins() ? "stand-ins" : "ycb"};
  if (library.using_stand_ins()) {
    std::cerr << "grasp trial: WARNING: no YCB directory (--ycb-dir or GRASP_YCB_DIR): '"
              << o.object << "' is a built-in primitive STAND-IN, not the YCB mesh\n";
  }
  return loaded;
}

fs::path OrDefault(const std::string& flag, const fs::path& fallback) {
  return flag.empty() ? fallback : fs::path(flag);
}

// Wall time of `f` [s].
double Seconds(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

nlohmann::json PhasesJson(const std::vector<sim::PhaseTiming>& phases) {
  nlohmann::json out = nlohmann::json::array();
  for (const sim::PhaseTiming& p : phases) {
    out.push_back({{"name", p.name}, {"sim_time_s", p.sim_time_s}, {"wall_time_s", p.wall_time_s}});
  }
  return out;
}

// The grasp to execute: its pose, opening and where it came from (fills the line's fields).
struct ChosenGrasp {
  std::optional<Eigen::Isometry3d> X_WH;  // nullopt when the planner found nothing
  double opening_m = 1.0;                 // clamped to fully open by ActuatorForOpening
  double wrist_travel_m = 0.0;            // the plan's (GraspPlan::max_wrist_travel_m)
};

ChosenGrasp ChooseGrasp(const TrialOptions& o, const std::optional<GraspPlanner>& planner,
                        const sim::SceneAssets& assets, sim::GraspScene& scene,
                        const sim::ObjectModel& model, nlohmann::json& line) {
  ChosenGrasp chosen;
  if (!o.grasp_pose.empty()) {
    line["grasp_source"] = "pose";
    chosen.X_WH = ParsePose(o.grasp_pose);
    return chosen;
  }
  if (!planner.has_value()) {
    // A scripted test grasp on the TRUE pose: not the method, which only sees the image.
    line["grasp_source"] = "scripted_top_down";
    chosen.X_WH =
        sim::TopDownGraspPose(model, scene.X_WO_true(), assets.hand, o.scripted_clearance_m);
    return chosen;
  }
  line["grasp_source"] = "planner";
  DepthImage image;
  line["timing"]["observe_s"] = Seconds([&] { image = scene.Observe(); });
  Rng rng(DeriveSeed(scene.seed(), "planner", 0));
  GraspPlan plan;
  line["timing"]["plan_s"] = Seconds([&] { plan = planner->Plan(image, rng); });
  line["plan"] = {{"status", std::string(ToString(plan.status))},
                  {"prototype_id", plan.prototype_id},
                  {"score", plan.score},
                  {"num_candidates", plan.num_candidates},
                  {"num_object_points", plan.num_object_points}};
  if (plan.status == GraspPlanStatus::kOk) {
    // The planner's pose is of its frame A (on the palm face): the hand's bridge gives X_WH.
    // Opened fully, as in the reproduction (chosen.opening_m's default).
    chosen.X_WH = sim::PalmFaceFrame(assets.hand).HandPose(plan.X_WA);
    chosen.wrist_travel_m = plan.max_wrist_travel_m;
    line["prototype_id"] = plan.prototype_id;
    line["plan"]["grasp_type"] = ToString(plan.grasp_type);
    line["plan"]["wrist_travel_m"] = plan.max_wrist_travel_m;
  }
  return chosen;
}

nlohmann::json ReadingSummary(const TactileReading& r) {
  nlohmann::json sums = nlohmann::json::array();
  for (int k = 0; k < static_cast<int>(r.pads.size()); ++k) sums.push_back(r.PadSum(k));
  const double opening =
      r.proprioception.size() > 0 ? r.proprioception[r.proprioception.size() - 1] : 0.0;
  return {{"pad_sums", sums}, {"opening_m", opening}};
}

void DumpTactile(const fs::path& dir, const TactileReading& reading) {
  fs::create_directories(dir);
  WriteReadingFiles(reading, dir / "tactile");
}

// Why the grasp failed, from the simulator's truth (failure_anatomy.h): the rule's category
// ("held" when it held) and gravity's lever arm about the closing axis at the reading.
void AddFailure(const sim::FailureAnatomy& anatomy, nlohmann::json& line) {
  line["failure"] = sim::ToString(anatomy.category);
  line["lever_arm_m"] = anatomy.lever_arm_m;
}

// Grasp, read, lift; fills the line's outcome fields.
void RunGraspAndLift(sim::GraspScene& scene, const ChosenGrasp& grasp, const TrialOptions& o,
                     const sim::SceneAssets& assets, TrialSnapshots& snapshots,
                     nlohmann::json& line) {
  sim::GraspAttempt attempt;
  line["timing"]["grasp_s"] =
      Seconds([&] { attempt = scene.Grasp(*grasp.X_WH, grasp.opening_m, grasp.wrist_travel_m); });
  line["X_WH_planned"] = PoseToJson(*grasp.X_WH);
  line["X_WH_commanded"] = PoseToJson(attempt.X_WH_commanded);
  line["preshape_rad"] = assets.ActuatorForOpening(grasp.opening_m);
  line["reading"] = ReadingSummary(attempt.reading);
  line["stalled"] = attempt.closing.stalled;
  line["contact_links"] = attempt.closing.contact_links_at_reading;
  if (!o.dump_tactile.empty()) DumpTactile(o.dump_tactile, attempt.reading);
  snapshots.Take(scene, "grasp", "grasp: " + sim::ToString(attempt.closing.status),
                 &attempt.reading);
  nlohmann::json phases = PhasesJson(attempt.closing.phases);
  // --action: each action in turn on the grasp the hand holds, as a trial's row executes it
  // (GraspScene::ExecuteAction); a closing that faulted ends them. The lift lifts the last.
  if (!o.actions.empty()) {
    const ActionSet set;
    const std::vector<int> indices = ActionIndices(set, o.actions);
    nlohmann::json acted = nlohmann::json::array();
    for (std::size_t k = 0; k < indices.size(); ++k) {
      if (attempt.closing.status == sim::ClosingStatus::kSimFault) break;
      const Action& action = set[indices[k]];
      attempt = scene.ExecuteAction(action.p_H);
      acted.push_back({{"action", action.name},
                       {"closing", sim::ToString(attempt.closing.status)},
                       {"X_WH_commanded", PoseToJson(attempt.X_WH_commanded)},
                       {"reading", ReadingSummary(attempt.reading)},
                       {"stalled", attempt.closing.stalled},
                       {"contact_links", attempt.closing.contact_links_at_reading}});
      if (!o.dump_tactile.empty()) {
        WriteReadingFiles(attempt.reading, fs::path(o.dump_tactile) /
                                               ("action" + std::to_string(k + 1) + "_tactile"));
      }
      for (const auto& p : PhasesJson(attempt.closing.phases)) phases.push_back(p);
    }
    line["actions"] = acted;
  }
  if (attempt.closing.touching()) {
    sim::LiftResult lift;
    line["timing"]["lift_s"] = Seconds([&] { lift = scene.Lift(); });
    for (const auto& p : PhasesJson(lift.phases)) phases.push_back(p);
    snapshots.Take(scene, "lift", "lift: " + sim::ToString(lift.status), nullptr);
    line["status"] = sim::ToString(lift.status);
    line["sim_status"] = sim::ToString(lift.sim_status);
    line["displacement_in_hand_m"] = lift.displacement_m;
    line["rotation_in_hand_rad"] = lift.rotation_rad;
    AddFailure(sim::AnalyseGrasp(attempt.closing, attempt.reading, &lift), line);
  } else {
    line["status"] = sim::ToString(attempt.closing.UnliftedOutcome());
    line["sim_status"] = sim::ToString(attempt.closing.sim_status);
    line["displacement_in_hand_m"] = 0.0;
    line["rotation_in_hand_rad"] = 0.0;
    AddFailure(sim::AnalyseGrasp(attempt.closing, attempt.reading, nullptr), line);
  }
  line["timing"]["phases"] = phases;
}

void RunTrial(const TrialOptions& o, const MeshObjectFlags& mesh) {
  const auto t0 = std::chrono::steady_clock::now();
  ActionIndices(ActionSet(), o.actions);  // an unknown --action before any simulation
  const fs::path assets_dir = FindAssetsDir();
  const sim::SceneAssets assets =
      sim::SceneAssets::Load(OrDefault(o.hand, assets_dir / "hands/two_finger_adaptive.yaml"),
                             OrDefault(o.config, assets_dir / "configs/sim.yaml"),
                             OrDefault(o.camera, assets_dir / "configs/camera.yaml"),
                             OrDefault(o.scene, assets_dir / "configs/scene.yaml"),
                             {o.package_path.begin(), o.package_path.end()});
  for (const std::string& note : assets.hand.notes) {  // what the loader made of the URDF
    sim::WriteNoteToStderr("hand '" + assets.hand.name + "': " + note);
  }
  const LoadedObject object = LoadObject(o, mesh, assets_dir);
  const std::string object_id = mesh.given() ? object.model.id : o.object;
  std::optional<GraspPlanner> planner;
  if (o.grasp_pose.empty() && !o.plan.empty())
    planner.emplace(PrototypeDictionary::Load(o.plan), PlannerSettings());
  nlohmann::json line = {{"object", object_id},
                         {"seed", o.seed},
                         {"objects", object.source},
                         {"config_hash", assets.sim.hash}};
  std::unique_ptr<sim::GraspScene> scene;
  line["timing"]["setup_s"] =
      Seconds([&] { scene = std::make_unique<sim::GraspScene>(assets, object.model, o.seed); });
  line["X_WO_initial"] = PoseToJson(scene->X_WO_initial());
  TrialSnapshots snapshots(o.snapshots, object_id);
  snapshots.Take(*scene, "placed", "placed", nullptr);
  const ChosenGrasp grasp = ChooseGrasp(o, planner, assets, *scene, object.model, line);
  if (grasp.X_WH.has_value()) {
    RunGraspAndLift(*scene, grasp, o, assets, snapshots, line);
  } else {
    line["status"] = "no_plan";
  }
  snapshots.WriteSheet();
  line["timing"]["total_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << line.dump() << "\n";
}

}  // namespace

void RegisterTrialCommand(CLI::App& app) {
  auto options = std::make_shared<TrialOptions>();
  auto* cmd = app.add_subcommand(
      "trial",
      "Run one simulated grasp trial (place the object at a seeded random pose, grasp, read the "
      "pads, lift 15 cm, hold, shake) and print one JSON line. The grasp comes from --grasp-pose, "
      "else from the prototype planner on the depth image if --plan is given, else from a "
      "SCRIPTED top-down grasp computed on the object's TRUE pose: a test grasp, not the method.");
  std::string names;
  for (const std::string& n : sim::BuiltInObjectNames()) names += (names.empty() ? "" : ", ") + n;
  CLI::Option* object =
      cmd->add_option("--object", options->object,
                      "Object id: a YCB id (e.g. 006_mustard_bottle), a procedural id "
                      "(proc_box_0003) or a built-in test shape (" +
                          names + ")")
          ->capture_default_str();
  AddIntegerOption(*cmd, "--seed", options->seed,
                   "Trial seed: draws the placement, depth noise, calibration error and tactile "
                   "noise (docs/protocol.md)");
  cmd->add_option("--ycb-dir", options->ycb_dir,
                  "YCB mirror (manifest.tsv + meshes); default $GRASP_YCB_DIR, else built-in "
                  "stand-ins (announced on stderr and as \"objects\": \"stand-ins\")");
  cmd->add_option("--grasp-pose", options->grasp_pose,
                  "Planned hand pose x,y,z,roll,pitch,yaw of H in W [m, rad] (the calibration "
                  "error is still applied), opened fully");
  cmd->add_option("--plan", options->plan,
                  "Prototype dictionary JSON (grasp learn-prototypes): plan on the depth image");
  cmd->add_option("--scripted-clearance", options->scripted_clearance_m,
                  "The scripted top-down grasp's clearance between the palm's face and the "
                  "object's top [m] (a hand with short fingers reaches deeper with less)")
      ->check(CLI::Range(0.0, 0.5))
      ->capture_default_str();
  cmd->add_option("--dump-tactile", options->dump_tactile,
                  "Directory to write the grasp's reading to (tactile.png heatmap, tactile.txt)");
  cmd->add_option("--action", options->actions,
                  "After the grasp, execute this action of the default action set (approach+11mm, "
                  "approach-11mm, lateral+8mm, lateral-8mm: open, translate the hand, close, read) "
                  "before the lift; repeatable, in order. The line's \"actions\" has each one's "
                  "reading, --dump-tactile writes them as actionK_tactile.*, and the lift lifts "
                  "the last");
  cmd->add_option("--snapshots", options->snapshots,
                  "Directory to write PNG snapshots of the phases and sheet.png to");
  cmd->add_option("--config", options->config,
                  "Simulation config YAML (default: assets/configs/sim.yaml)");
  cmd->add_option("--hand", options->hand,
                  "Hand YAML (default: assets/hands/two_finger_adaptive.yaml)");
  cmd->add_option("--package-path", options->package_path,
                  "Folders holding the packages of the hand URDF's package://NAME/... meshes, "
                  "':'-separated or repeated (default: $GRASP_PACKAGE_PATH)")
      ->delimiter(':');
  cmd->add_option("--camera", options->camera,
                  "Camera config YAML (default: assets/configs/camera.yaml)");
  cmd->add_option("--scene", options->scene,
                  "Scene config YAML (default: assets/configs/scene.yaml)");
  const std::shared_ptr<MeshObjectFlags> mesh = AddMeshObjectFlags(*cmd);
  cmd->get_option("--mesh")->excludes(object);
  cmd->callback([options, mesh] { RunTrial(*options, *mesh); });
}

}  // namespace grasp::cli
