#include "pipeline.h"

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp/common/random.h"
#include "grasp/planner/prototype_learner.h"
#include "grasp/stats/classification_metrics.h"
#include "grasp_sim/objects/object_set.h"
#include "grasp_sim/objects/ycb_manifest.h"
#include "summary.h"
#include "trial_functions.h"

namespace grasp::cli {

// GRASP_ASSETS_DIR, else the first "assets" with configs/reproduce.yaml walking up from the
// working directory, then from the program's folder.
std::filesystem::path FindAssetsDir() {
  if (const char* env = std::getenv("GRASP_ASSETS_DIR"); env != nullptr && *env != '\0') return env;
  namespace fs = std::filesystem;
  std::error_code ec;
  for (fs::path start :
       {fs::current_path(ec), fs::read_symlink("/proc/self/exe", ec).parent_path()}) {
    for (fs::path dir = start; !dir.empty(); dir = dir.parent_path()) {
      if (fs::exists(dir / "assets" / "configs" / "reproduce.yaml")) return dir / "assets";
      if (dir == dir.parent_path()) break;
    }
  }
  throw InputError(
      "cannot find the assets folder (assets/configs/reproduce.yaml) above the "
      "working directory or the program; set GRASP_ASSETS_DIR");
}

GraspPlannerSettings PlannerSettings() {
  GraspPlannerSettings s;
  s.min_score = -1e9;  // below any fit score (scores are fractions minus penalties)
  return s;
}

nlohmann::json PoseJson(const Eigen::Isometry3d& X) { return PoseToJson(X); }

std::vector<nlohmann::json> RunStage(const PipelineContext& ctx, const std::string& name,
                                     const std::vector<TrialKey>& keys, const TrialFunction& trial,
                                     bool sharded) {
  BatchOptions options = ctx.batch;
  if (!sharded) options.shard = ShardSpec{};
  options.log_path = ctx.out_dir / (name + ".log.jsonl");
  options.canonical_path = ctx.out_dir / (name + ".jsonl");
  options.config_hash = ctx.config_hash;
  std::fprintf(stderr, "grasp: stage %s: %zu trials\n", name.c_str(), keys.size());
  const BatchReport report = RunBatch(keys, trial, options);
  // A shard that selected nothing has no canonical file.
  if (report.selected == 0) return {};
  return ReadTrialLines(options.canonical_path);
}

double PalmFaceOffset(const sim::HandDescription& hand) {
  double face = 0.0;
  for (const sim::HandBox& box : hand.links.at(0).boxes) {
    face = std::max(face, box.X_LG.translation().z() + box.half_extents_m.z());
  }
  return face;
}

Eigen::Isometry3d PlannerToHandFrame(const Eigen::Isometry3d& X_WH_planner, double palm_face_m) {
  return X_WH_planner * Eigen::Translation3d(0.0, 0.0, -palm_face_m);
}

HandGeometry PlannerHandGeometry(const sim::HandDescription& hand) {
  const Eigen::VectorXd q = hand.JointPositionsForActuator(hand.actuator.open_position_rad);
  const std::vector<Eigen::Isometry3d> X_HL = hand.LinkPosesInHand(q);
  const std::vector<Eigen::Isometry3d> X_HP = hand.PadPosesInHand(q);
  // Pads 0 and 1 are the fingertip pads (a hand may add pads on other phalanges after them).
  GRASP_DEMAND(X_HP.size() >= 2, "the planner's hand model needs two fingertip pads");
  const double face = PalmFaceOffset(hand);
  HandGeometry g;
  const auto& palm = hand.links.at(0).boxes.at(0).half_extents_m;
  g.palm_half_length_m = palm.x();
  g.palm_width_m = 2.0 * palm.y();
  g.palm_depth_m = 2.0 * palm.z();
  g.max_opening_m = std::abs(X_HP[0].translation().x() - X_HP[1].translation().x());
  g.pad_center_z_m = X_HP[0].translation().z() - face;
  double reach = 0.0, width = 0.0, thickness = 0.0;
  for (std::size_t l = 1; l < hand.links.size(); ++l) {
    for (const sim::HandBox& box : hand.links[l].boxes) {
      const Eigen::Isometry3d X_HG = X_HL[l] * box.X_LG;
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d s((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1,
                                (corner & 4) ? 1 : -1);
        reach = std::max(reach, (X_HG * box.half_extents_m.cwiseProduct(s)).z() - face);
      }
      width = std::max(width, 2.0 * box.half_extents_m.y());
      thickness = std::max(thickness, 2.0 * box.half_extents_m.x());
    }
  }
  g.finger_reach_m = reach;
  g.finger_width_m = width;
  g.finger_thickness_m = thickness;
  g.Validate();
  return g;
}

PipelineContext MakePipelineContext(const std::filesystem::path& assets_dir,
                                    const std::filesystem::path& config_file, bool quick,
                                    const std::optional<std::filesystem::path>& ycb_dir,
                                    const std::filesystem::path& out_dir,
                                    const BatchOptions& batch) {
  PipelineContext ctx;
  ctx.config = LoadReproduceConfig(config_file, quick);
  ctx.assets = sim::SceneAssets::LoadDefaults(assets_dir);
  std::optional<std::string> flag;
  if (ycb_dir) flag = ycb_dir->string();
  ctx.library =
      std::make_unique<sim::ObjectLibrary>(sim::ResolveYcbDir(flag), assets_dir / "objects");
  ctx.planner_hand = PlannerHandGeometry(ctx.assets.hand);
  ctx.palm_face_m = PalmFaceOffset(ctx.assets.hand);
  ctx.actions = ActionSet(ctx.config.actions);
  ctx.out_dir = out_dir;
  ctx.batch = batch;

  const sim::ObjectSet test = sim::LoadObjectSet(assets_dir / "objects" / "test_set.yaml");
  const sim::ObjectSet training = sim::LoadObjectSet(assets_dir / "objects" / "training_set.yaml",
                                                     ctx.config.procedural_objects);
  sim::CheckDisjoint(test, training);
  ctx.test_objects = test.ids();
  int ycb_used = 0;
  for (const sim::ObjectSetEntry& e : training.entries) {
    if (!e.use) continue;
    if (!e.procedural) {
      // Without a mirror only the test objects have stand-ins: train on procedural shapes.
      if (ctx.library->using_stand_ins()) continue;
      if (ctx.config.training_ycb_objects >= 0 && ycb_used >= ctx.config.training_ycb_objects) {
        continue;
      }
      ++ycb_used;
    }
    ctx.training_objects.push_back(e.id);
  }
  // The config hash covers every file that shapes the results, and the object source.
  std::string all = ctx.config.text_hash + "|" + ctx.library->SourceDescription();
  for (const char* f :
       {"configs/sim.yaml", "configs/camera.yaml", "configs/scene.yaml",
        "hands/two_finger_adaptive.yaml", "hands/two_finger_adaptive.urdf",
        "objects/materials.yaml", "objects/test_set.yaml", "objects/training_set.yaml"}) {
    all += "|" + ContentForHash(assets_dir / f);
  }
  std::ostringstream hash;
  hash << std::hex << HashString(all);
  ctx.config_hash = hash.str();
  return ctx;
}

PrototypeDictionary LearnPrototypesStage(const PipelineContext& ctx) {
  const auto path = ctx.out_dir / "prototypes.json";
  if (std::filesystem::exists(path)) return PrototypeDictionary::Load(path);
  const auto lines = RunStage(
      ctx, "exploration", MakeTrialKeys(ctx.training_objects, ctx.config.exploration_placements),
      [&ctx](const TrialKey& key) { return ExplorationTrial(ctx, key); }, false);
  // The learner needs the cloud each successful grasp saw: re-observe the same seed (the image
  // is deterministic per seed, so this is the view the grasp was planned on).
  PrototypeLearner learner(ctx.planner_hand);
  int stable = 0, tried = 0;
  ReadingStageLines(ctx, "exploration", [&] {
    for (const nlohmann::json& line : lines) {
      if (line.at("status") != "ok") continue;
      std::optional<PerceivedScene> view;
      for (const nlohmann::json& g : line.at("grasps")) {
        ++tried;
        if (g.at("outcome") != "stable") continue;
        ++stable;
        if (!view) {
          const sim::ObjectModel model = ctx.library->Load(line.at("object").get<std::string>());
          sim::GraspScene scene(ctx.assets, model, line.at("seed").get<std::uint64_t>());
          view = ObserveScene(ctx, scene);
        }
        (void)learner.AddExample(view->objects_W, PoseFromJson(g.at("X_WH")),
                                 g.at("opening_m").get<double>());
      }
    }
  });
  std::fprintf(stderr, "grasp: exploration: %d of %d grasps stable, %d prototype examples\n",
               stable, tried, learner.num_examples());
  if (learner.num_examples() < ctx.config.num_prototypes) {
    throw InputError("exploration gave " + std::to_string(learner.num_examples()) +
                     " successful grasps with a shape, fewer than prototypes.count = " +
                     std::to_string(ctx.config.num_prototypes) +
                     ": raise training.exploration_grasps or the number of training objects");
  }
  Rng rng(DeriveSeed(ctx.config.base_seed, "prototypes", 0));
  PrototypeDictionary dictionary = learner.Learn(ctx.config.num_prototypes, rng).dictionary;
  dictionary.Save(path);
  return dictionary;
}

}  // namespace grasp::cli
