// The pipeline's shared context: configs, assets, object sets, the config hash, and the batch
// stage runner (pipeline_context.h).
#include "pipeline/pipeline_context.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <utility>

#include "batch/trial_log.h"
#include "grasp/common/error.h"
#include "grasp/common/random.h"
#include "grasp_sim/objects/object_set.h"
#include "grasp_sim/objects/ycb_manifest.h"
#include "grasp_sim/world/world.h"
#include "trials/trial_steps.h"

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

std::vector<nlohmann::json> RunStage(const PipelineContext& ctx, const std::string& name,
                                     const std::vector<TrialKey>& keys, const TrialFunction& trial,
                                     bool sharded) {
  return RunStageIn(ctx, ctx.out_dir, ctx.config_hash, name, keys, trial, sharded);
}

std::vector<nlohmann::json> RunStageIn(const PipelineContext& ctx, const std::filesystem::path& dir,
                                       const std::string& config_hash, const std::string& name,
                                       const std::vector<TrialKey>& keys,
                                       const TrialFunction& trial, bool sharded) {
  BatchOptions options = ctx.batch;
  if (!sharded) options.shard = ShardSpec{};
  options.log_path = dir / (name + ".log.jsonl");
  options.canonical_path = dir / (name + ".jsonl");
  options.config_hash = config_hash;
  std::fprintf(stderr, "grasp: stage %s: %zu trials\n", name.c_str(), keys.size());
  // The run's accounting (docs/performance.md): each line's timing says how many grasps its
  // trial judged, how many of them it simulated, and how many seconds it simulated.
  const double dt = ctx.assets.sim.physics.time_step_s;  // every world of a run steps by it
  const TrialFunction counted = [&trial, dt](const TrialKey& key) {
    const GraspCounts grasps0 = ThreadGraspCounts();
    const long steps0 = sim::ThreadSimulatedSteps();
    nlohmann::json line = trial(key);
    if (!line.is_object()) return line;  // RunBatch says what is wrong
    nlohmann::json& timing = line[kTimingField];
    timing["grasps"] = ThreadGraspCounts().judged - grasps0.judged;
    timing["grasps_simulated"] = ThreadGraspCounts().simulated - grasps0.simulated;
    timing["simulated_s"] = static_cast<double>(sim::ThreadSimulatedSteps() - steps0) * dt;
    return line;
  };
  const BatchReport report = RunBatch(keys, counted, options);
  // A shard that selected nothing has no canonical file.
  if (report.selected == 0) return {};
  return ReadTrialLines(options.canonical_path);
}

PipelineContext::PipelineContext(ReproduceConfig config_in, sim::SceneAssets assets_in)
    : config(std::move(config_in)), assets(std::move(assets_in)), hand_frame(assets.hand) {}

PipelineContext MakePipelineContext(const std::filesystem::path& assets_dir,
                                    const std::filesystem::path& config_file, bool quick,
                                    const std::optional<std::filesystem::path>& ycb_dir,
                                    const std::filesystem::path& out_dir,
                                    const BatchOptions& batch) {
  ReproduceConfig config = LoadReproduceConfig(config_file, quick);
  sim::SceneAssets assets = sim::SceneAssets::LoadDefaults(assets_dir);
  PipelineContext ctx(std::move(config), std::move(assets));
  std::optional<std::string> flag;
  if (ycb_dir) flag = ycb_dir->string();
  ctx.library =
      std::make_unique<sim::ObjectLibrary>(sim::ResolveYcbDir(flag), assets_dir / "objects");
  ctx.actions = ActionSet(ctx.config.actions);
  ctx.out_dir = out_dir;
  ctx.batch = batch;

  const std::filesystem::path test_set = assets_dir / "objects" / "test_set.yaml";
  const std::filesystem::path training_set_file = assets_dir / "objects" / "training_set.yaml";
  const sim::ObjectSet test = sim::LoadObjectSet(test_set);
  const sim::ObjectSet training = sim::LoadObjectSet(
      training_set_file, ctx.config.procedural_objects, ctx.config.off_centre_objects);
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
  // The config hash covers the reproduce config, the object source and every file the loaders
  // read: the scene assets' (hand YAML and URDF, sim, camera, scene), the object library's
  // (materials, stand-ins, decomposition, YCB manifest) and the object sets.
  ctx.hashed_files = ctx.assets.source_files;
  for (const std::filesystem::path& f : ctx.library->config_files()) ctx.hashed_files.push_back(f);
  ctx.hashed_files.push_back(test_set);
  ctx.hashed_files.push_back(training_set_file);
  std::string all = ctx.config.text_hash + "|" + ctx.library->SourceDescription();
  for (const std::filesystem::path& f : ctx.hashed_files) {
    all += '|';  // (not "|" + ...: GCC 12's -Wrestrict misfires on operator+(const char*, &&))
    all += ContentForHash(f);
  }
  std::ostringstream hash;
  hash << std::hex << HashString(all);
  ctx.config_hash = hash.str();
  ctx.run.assets_dir = std::filesystem::absolute(assets_dir);
  ctx.run.config_file = std::filesystem::absolute(config_file);
  ctx.run.quick = quick;
  if (ctx.library->manifest()) ctx.run.ycb_dir = ctx.library->manifest()->dir();
  ctx.run.config_hash = ctx.config_hash;
  ctx.run.stable_threshold = ctx.config.adaption.stable_threshold;
  ctx.run.facts = RunFacts{ctx.library->SourceDescription(),
                           ctx.library->using_stand_ins(),
                           ctx.config.source,
                           ctx.config.test_seeds,
                           ctx.config.num_prototypes,
                           static_cast<int>(ctx.training_objects.size())};
  return ctx;
}

namespace {

// The test lift's settings with the adapter's contact threshold.
TestLiftSettings TestLiftOf(const ReproduceConfig& config) {
  TestLiftSettings t = config.test_lift;
  t.contact_threshold = config.adaption.contact_threshold;
  return t;
}

}  // namespace

TrialSetup PipelineContext::trial_setup_on(const sim::SceneAssets& scene_assets) const {
  return {.assets = scene_assets,
          .library = *library,
          .hand_frame = hand_frame,
          .actions = actions,
          .perception = PlannerSettings().perception,
          .base_seed = config.base_seed,
          .test_lift = TestLiftOf(config)};
}

PairedTrialSettings PipelineContext::paired_trial_settings() const {
  return {.adaption = config.adaption,
          .methods = config.methods,
          .replan_attempts = config.replan_attempts,
          .ceiling_depth = config.ceiling_depth};
}

std::set<std::string> PipelineContext::HeldOutObjects() const {
  std::vector<std::string> sorted = training_objects;
  std::sort(sorted.begin(), sorted.end());
  std::set<std::string> held;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    if (static_cast<int>(i % config.holdout_every) == config.holdout_every - 1) {
      held.insert(sorted[i]);
    }
  }
  return held;
}

}  // namespace grasp::cli
