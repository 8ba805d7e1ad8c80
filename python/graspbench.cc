// graspbench: the testbed's trials from Python (docs/python.md). A thin pybind11 layer over the
// code `grasp trial` runs (experiments/src/cli/trial_command.cc): the same asset loading, object
// library, GraspScene, scripted top-down grasp and lift, so a scene of (object, seed) here is the
// CLI's trial of (object, seed), bit for bit. Nothing here simulates on its own.
#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "batch/integer_text.h"
#include "grasp/adaption/action_set.h"
#include "grasp/adaption/grasp_adapter.h"
#include "grasp/common/error.h"
#include "grasp/common/random.h"
#include "grasp/perception/depth_image.h"
#include "grasp/perception/scene_perception.h"
#include "grasp/tactile/tactile_reading.h"
#include "grasp_sim/hand/hand.h"
#include "grasp_sim/objects/builtin_shapes.h"
#include "grasp_sim/objects/object_library.h"
#include "grasp_sim/objects/ycb_manifest.h"
#include "grasp_sim/render/png_io.h"
#include "grasp_sim/render/rgb_image.h"
#include "grasp_sim/render/snapshot.h"
#include "grasp_sim/scene/failure_anatomy.h"
#include "grasp_sim/scene/grasp_executor.h"
#include "grasp_sim/scene/grasp_scene.h"
#include "grasp_sim/scene/scene_assets.h"
#include "pipeline/pipeline_context.h"
#include "trials/trial_setup.h"

namespace py = pybind11;

namespace grasp::python {

namespace fs = std::filesystem;

// The assets folder: as the CLI finds it (cli::FindAssetsDir: GRASP_ASSETS_DIR, else above the
// working directory or the program, here the Python interpreter), else above this module's own
// file, so that the build tree's module finds the source tree's assets from any directory.
fs::path FindModuleAssetsDir() {
  try {
    return cli::FindAssetsDir();
  } catch (const InputError&) {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&FindModuleAssetsDir), &info) != 0 &&
        info.dli_fname != nullptr) {
      std::error_code ec;
      for (fs::path dir = fs::absolute(info.dli_fname, ec).parent_path(); !dir.empty();
           dir = dir.parent_path()) {
        if (fs::exists(dir / "assets" / "configs" / "reproduce.yaml", ec)) return dir / "assets";
        if (dir == dir.parent_path()) break;
      }
    }
    throw InputError(
        "cannot find the assets folder (assets/configs/reproduce.yaml) above the working "
        "directory, the program or the graspbench module; set GRASP_ASSETS_DIR or pass "
        "assets_dir");
  }
}

// --- Assets -------------------------------------------------------------------------------------

// What every scene shares: the scene assets (hand, sim, camera, scene configs), the assets
// folder and the YCB mirror. The object library is made on the first non-built-in object, as
// `grasp trial` makes it only then (a bad mirror does not stop a trial of a built-in shape).
class Assets {
 public:
  Assets(const std::optional<fs::path>& hand, const std::optional<fs::path>& sim,
         const std::optional<fs::path>& camera, const std::optional<fs::path>& scene,
         const std::optional<std::string>& ycb_dir, const std::vector<fs::path>& package_path,
         const std::optional<fs::path>& assets_dir)
      : assets_dir_(assets_dir ? *assets_dir : FindModuleAssetsDir()),
        ycb_flag_(ycb_dir),
        scene_(sim::SceneAssets::Load(hand.value_or(assets_dir_ / "hands/two_finger_adaptive.yaml"),
                                      sim.value_or(assets_dir_ / "configs/sim.yaml"),
                                      camera.value_or(assets_dir_ / "configs/camera.yaml"),
                                      scene.value_or(assets_dir_ / "configs/scene.yaml"),
                                      package_path)) {}

  const sim::SceneAssets& scene() const { return scene_; }
  const fs::path& assets_dir() const { return assets_dir_; }
  // The YCB mirror in use: the argument, else GRASP_YCB_DIR, else none (stand-ins).
  std::optional<fs::path> ycb_dir() const {
    return sim::ResolveYcbDir(ycb_flag_.has_value() && !ycb_flag_->empty() ? ycb_flag_
                                                                           : std::nullopt);
  }

  // The object `id` and where it came from ("built-in", "ycb" or "stand-ins"), as
  // trial_command.cc's LoadObject does for --object.
  std::pair<sim::ObjectModel, std::string> LoadObject(const std::string& id) {
    if (sim::IsBuiltInObject(id)) return {sim::BuiltInObject(id), "built-in"};
    if (!library_)
      library_ = std::make_unique<sim::ObjectLibrary>(ycb_dir(), assets_dir_ / "objects");
    sim::ObjectModel model = library_->Load(id);
    if (library_->using_stand_ins()) {
      std::cerr << "graspbench: WARNING: no YCB directory (ycb_dir or GRASP_YCB_DIR): '" << id
                << "' is a built-in primitive STAND-IN, not the YCB mesh\n";
      return {std::move(model), "stand-ins"};
    }
    return {std::move(model), "ycb"};
  }

 private:
  fs::path assets_dir_;
  std::optional<std::string> ycb_flag_;
  sim::SceneAssets scene_;
  std::unique_ptr<sim::ObjectLibrary> library_;
};

// --- Reading ------------------------------------------------------------------------------------

// A tactile + proprioceptive reading and how the closing that produced it ended.
struct Reading {
  TactileReading reading;
  std::vector<std::string> proprioception_names;
  bool touching = false;
  bool stalled = false;
  std::vector<int> contact_links;

  py::array_t<double> Taxels() const {
    const int pads = static_cast<int>(reading.pads.size());
    const int rows = pads > 0 ? static_cast<int>(reading.pads[0].rows()) : 0;
    const int cols = pads > 0 ? static_cast<int>(reading.pads[0].cols()) : 0;
    py::array_t<double> out({pads, rows, cols});
    auto view = out.mutable_unchecked<3>();
    for (int k = 0; k < pads; ++k) {
      for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < cols; ++c) view(k, r, c) = reading.pads[static_cast<size_t>(k)](r, c);
      }
    }
    return out;
  }
  std::vector<double> PadSums() const {
    std::vector<double> sums;
    for (int k = 0; k < static_cast<int>(reading.pads.size()); ++k)
      sums.push_back(reading.PadSum(k));
    return sums;
  }
  py::array_t<double> Proprioception() const { return Vector(0, reading.proprioception.size()); }
  // The joint angles: every entry but the last two (actuator_rad, opening_m).
  py::array_t<double> Joints() const {
    return Vector(0, std::max<Eigen::Index>(0, reading.proprioception.size() - 2));
  }
  double Tail(Eigen::Index from_end) const {
    const Eigen::Index n = reading.proprioception.size();
    return n >= from_end ? reading.proprioception[n - from_end] : 0.0;
  }

 private:
  py::array_t<double> Vector(Eigen::Index begin, Eigen::Index end) const {
    py::array_t<double> out(static_cast<py::ssize_t>(end - begin));
    auto view = out.mutable_unchecked<1>();
    for (Eigen::Index i = begin; i < end; ++i) view(i - begin) = reading.proprioception[i];
    return out;
  }
};

// --- Scene --------------------------------------------------------------------------------------

// The seed as the CLI's --seed parses it: a Python integer (or anything with __index__) in
// [0, 2^64 - 1]; anything else is a ValueError naming the seed, with ParseIntegerText's text.
std::uint64_t SeedFrom(const py::handle& seed) {
  if (py::isinstance<py::bool_>(seed) || PyIndex_Check(seed.ptr()) == 0) {
    throw InputError("graspbench.Scene: seed: '" + py::str(seed).cast<std::string>() +
                     "' is not a non-negative integer");
  }
  const py::int_ value = py::reinterpret_steal<py::int_>(PyNumber_Index(seed.ptr()));
  if (!value) throw py::error_already_set();
  return cli::ParseIntegerText<std::uint64_t>("graspbench.Scene: seed",
                                              py::str(py::handle(value)).cast<std::string>());
}

// The 4 x 4 matrix of a pose.
py::array_t<double> PoseMatrix(const Eigen::Isometry3d& X) {
  py::array_t<double> out({4, 4});
  auto view = out.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) view(r, c) = X.matrix()(r, c);
  }
  return out;
}

// --- Actions ------------------------------------------------------------------------------------

std::string Repr(const py::handle& value) { return py::repr(value).cast<std::string>(); }

std::string TypeName(const py::handle& value) {
  return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

// One number of a p_H: a Python or numpy real number (not a bool, not a string), finite.
std::optional<double> RealNumber(const py::handle& x) {
  if (py::isinstance<py::bool_>(x) || py::isinstance<py::str>(x) || PyNumber_Check(x.ptr()) == 0)
    return std::nullopt;
  if (PyComplex_Check(x.ptr()) != 0) return std::nullopt;
  const double v = PyFloat_AsDouble(x.ptr());
  if (v == -1.0 && PyErr_Occurred() != nullptr) {
    PyErr_Clear();
    return std::nullopt;
  }
  return v;
}

// An action as Python gives it: an index into `actions`, an action's name, or a 3-vector p_H
// [m] in the hand frame (a list, tuple or numpy array of 3 finite numbers, |p_H| at most
// ActionSetSettings::kMaxStepM, as for a custom action). Returns p_H and the action's name
// ("" for a free translation); throws InputError whose text starts with `who`.
std::pair<Eigen::Vector3d, std::string> ResolveAction(const std::string& who,
                                                      const py::handle& action,
                                                      const ActionSet& actions,
                                                      const std::string& also = "") {
  const std::string set = " (the action set: " + actions.Names() + ")";
  if (py::isinstance<py::str>(action)) {
    const Action& a = actions[actions.Find(action.cast<std::string>(), who)];
    return {a.p_H, a.name};
  }
  if (!py::isinstance<py::bool_>(action) && !py::isinstance<py::array>(action) &&
      PyIndex_Check(action.ptr()) != 0) {
    const py::int_ value = py::reinterpret_steal<py::int_>(PyNumber_Index(action.ptr()));
    if (!value) throw py::error_already_set();
    int overflow = 0;
    const long long i = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
    if (overflow != 0 || i < 0 || i >= actions.size()) {
      throw InputError(who + ": action index " + py::str(py::handle(value)).cast<std::string>() +
                       " is not in [0, " + std::to_string(actions.size()) + ")" + set);
    }
    const Action& a = actions[static_cast<int>(i)];
    return {a.p_H, a.name};
  }
  const std::string what =
      who + ": " + Repr(action) + " (" + TypeName(action) +
      ") is not an action: an index into the action set, an action's name or a 3-vector p_H [m]" +
      also;
  if (!py::isinstance<py::array>(action) && !py::isinstance<py::list>(action) &&
      !py::isinstance<py::tuple>(action)) {
    throw InputError(what);
  }
  const py::sequence items = py::isinstance<py::array>(action)
                                 ? py::sequence(action.attr("ravel")().attr("tolist")())
                                 : py::reinterpret_borrow<py::sequence>(action);
  const bool shaped =
      !py::isinstance<py::array>(action) || py::reinterpret_borrow<py::array>(action).ndim() == 1;
  if (!shaped || items.size() != 3) {
    throw InputError(who + ": p_H " + Repr(action) + " is not a 3-vector [m]");
  }
  Eigen::Vector3d p_H;
  for (int k = 0; k < 3; ++k) {
    const std::optional<double> v = RealNumber(items[static_cast<size_t>(k)]);
    if (!v || !std::isfinite(*v)) {
      throw InputError(who + ": p_H " + Repr(action) + " is not 3 finite numbers [m]");
    }
    p_H[k] = *v;
  }
  if (p_H.norm() > ActionSetSettings::kMaxStepM) {
    std::ostringstream text;
    text << who << ": p_H " << Repr(action) << " is " << p_H.norm() << " m long, more than "
         << ActionSetSettings::kMaxStepM << " m (the longest action an action set accepts)";
    throw InputError(text.str());
  }
  return {p_H, ""};
}

// The default action set: the paper's (ActionSetSettings' defaults, reproduce.yaml's `actions`).
const ActionSet& DefaultActions() {
  static const ActionSet actions;
  return actions;
}

py::array_t<double> ActionsP_H(const ActionSet& actions) {
  py::array_t<double> out({static_cast<py::ssize_t>(actions.size()), py::ssize_t{3}});
  auto view = out.mutable_unchecked<2>();
  for (int i = 0; i < actions.size(); ++i) {
    for (int a = 0; a < 3; ++a) view(i, a) = actions[i].p_H[a];
  }
  return out;
}

class Scene {
 public:
  Scene(std::shared_ptr<Assets> assets, const std::string& object_id, const py::handle& seed)
      : assets_(std::move(assets)), seed_(SeedFrom(seed)), object_id_(object_id) {
    auto [model, source] = assets_->LoadObject(object_id);
    model_ = std::move(model);
    source_ = std::move(source);
    py::gil_scoped_release release;
    scene_ = std::make_unique<sim::GraspScene>(assets_->scene(), model_, seed_);
  }

  const std::string& object_id() const { return object_id_; }
  std::uint64_t seed() const { return seed_; }
  const std::string& source() const { return source_; }
  py::array_t<double> InitialPose() const { return PoseMatrix(scene_->X_WO_initial()); }

  // The view of the scene before any grasp (GraspScene::Observe, camera stream 0), rendered on
  // the first call and kept: the robot looks once.
  const DepthImage& View() {
    if (!view_) {
      if (attempt_) throw std::logic_error("graspbench: the scene's view is taken before a grasp");
      py::gil_scoped_release release;
      view_ = scene_->Observe();
    }
    return *view_;
  }
  py::array_t<float> DepthArray() {
    const DepthImage& image = View();
    const auto rows = static_cast<py::ssize_t>(image.depth_m.rows());
    const auto cols = static_cast<py::ssize_t>(image.depth_m.cols());
    py::array_t<float> out({rows, cols});
    auto view = out.mutable_unchecked<2>();
    for (py::ssize_t r = 0; r < rows; ++r) {
      for (py::ssize_t c = 0; c < cols; ++c) view(r, c) = image.depth_m(r, c);
    }
    return out;
  }
  // The segmented object points of the view in W, as every trial perceives (trial_steps.cc's
  // ObserveScene): the planner's perception settings, Rng(DeriveSeed(seed, "perception", 0)).
  py::array_t<double> Cloud() {
    const DepthImage& image = View();
    PointCloud objects;
    {
      py::gil_scoped_release release;
      Rng rng(DeriveSeed(seed_, "perception", 0));
      objects = PerceiveScene(image, cli::PlannerSettings().perception, rng).objects_W;
    }
    const auto n = static_cast<py::ssize_t>(objects.size());
    py::array_t<double> out({n, py::ssize_t{3}});
    auto view = out.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < n; ++i) {
      for (int a = 0; a < 3; ++a) view(i, a) = objects.points_W[static_cast<size_t>(i)][a];
    }
    return out;
  }

  // `grasp trial`'s scripted grasp: top down on the object's TRUE pose (TopDownGraspPose),
  // opened fully, no wrist travel. A test grasp, not a method.
  Reading GraspScripted(double clearance_m) {
    if (attempt_)
      throw std::logic_error("graspbench: this scene has grasped already (one grasp a scene)");
    if (!(clearance_m >= 0.0 && clearance_m <= 0.5)) {
      throw InputError("graspbench.Scene.grasp_scripted: clearance " + std::to_string(clearance_m) +
                       " is not in [0, 0.5] m");
    }
    {
      py::gil_scoped_release release;
      const Eigen::Isometry3d X_WH =
          sim::TopDownGraspPose(model_, scene_->X_WO_true(), assets_->scene().hand, clearance_m);
      attempt_ = scene_->Grasp(X_WH, 1.0, 0.0);
    }
    return MakeReading(*attempt_);
  }

  // The adaption action p_H, as a trial's row executes it (GraspScene::ExecuteAction, as
  // paired_trial.cc's RowHand::Execute): open to the grasp's opening, translate the hand by p_H
  // in the hand frame, close, settle, read. `action` is an index into `actions`, an action's
  // name, or a 3-vector p_H [m]. Any number of times between the grasp and the lift; the lift
  // then lifts the last grasp.
  Reading Act(const py::handle& action, const ActionSet* actions_or_null) {
    const ActionSet& actions = actions_or_null != nullptr ? *actions_or_null : DefaultActions();
    const std::string who = "graspbench.Scene.act";
    if (!attempt_) throw std::logic_error(who + ": act() before a grasp");
    if (outcome_) throw std::logic_error(who + ": act() after the lift");
    if (attempt_->closing.status == sim::ClosingStatus::kSimFault) {
      throw std::logic_error(who + ": the last closing was a sim_fault (" +
                             sim::ToString(attempt_->closing.sim_status) +
                             "): the world is not to be used again; lift() to end the trial");
    }
    return ActP_H(ResolveAction(who, action, actions).first);
  }
  Reading ActP_H(const Eigen::Vector3d& p_H) {
    {
      py::gil_scoped_release release;
      attempt_ = scene_->ExecuteAction(p_H);
    }
    ++num_actions_;
    return MakeReading(*attempt_);
  }
  bool last_faulted() const {
    return attempt_ && attempt_->closing.status == sim::ClosingStatus::kSimFault;
  }
  int num_actions() const { return num_actions_; }
  // The measured hand pose, and the pose the hand is driven to (with the calibration error of
  // its placement): for logs and tests, never for a method.
  py::array_t<double> HandPose() const { return PoseMatrix(scene_->X_WH()); }
  std::optional<py::array_t<double>> HandTarget() const {
    if (!attempt_) return std::nullopt;
    return PoseMatrix(attempt_->X_WH_commanded);
  }

  // Lift, hold, shake and decide: the CLI line's "status" ("stable", "slipped", "dropped"), or,
  // when the closing touched nothing, the unlifted outcome ("no_contact", "sim_fault").
  std::string Lift() {
    if (!attempt_) throw std::logic_error("graspbench: lift() before a grasp");
    if (outcome_) throw std::logic_error("graspbench: this scene has lifted already");
    py::gil_scoped_release release;
    if (attempt_->closing.touching()) {
      const sim::LiftResult lift = scene_->Lift();
      lifted_ = true;
      outcome_ = sim::ToString(lift.status);
      anatomy_ = sim::AnalyseGrasp(attempt_->closing, attempt_->reading, &lift);
    } else {
      outcome_ = sim::ToString(attempt_->closing.UnliftedOutcome());
      anatomy_ = sim::AnalyseGrasp(attempt_->closing, attempt_->reading, nullptr);
    }
    return *outcome_;
  }

  // The panel `grasp trial --snapshots` writes of the scene's current state (TrialSnapshots::Take:
  // the colour camera's view, the object id and phase, the reading's pads after a grasp), as
  // rows x cols x 3 bytes, and as a PNG at `path` if given. Rendering draws no random numbers and
  // only reads the scene: a snapshot never changes the trial.
  py::array_t<std::uint8_t> Snapshot(const std::optional<fs::path>& path) {
    sim::RgbImage image;
    {
      py::gil_scoped_release release;
      std::string phase = "placed";
      const TactileReading* reading = nullptr;
      if (lifted_) {
        phase = "lift: " + *outcome_;
      } else if (attempt_) {
        phase =
            (num_actions_ == 0 ? std::string("grasp") : "action " + std::to_string(num_actions_)) +
            ": " + sim::ToString(attempt_->closing.status);
        reading = &attempt_->reading;
      }
      image =
          sim::ComposeSnapshot(scene_->RenderColour(), {object_id_, phase, std::nullopt}, reading);
      if (path) sim::WritePng(*path, image);
    }
    py::array_t<std::uint8_t> out({image.height, image.width, 3});
    std::copy(image.data.begin(), image.data.end(), out.mutable_data());
    return out;
  }

  // Why the grasp failed (failure_anatomy.h, from the simulator's truth: never for a method),
  // as the CLI line's "failure" and "lever_arm_m"; None before the lift.
  std::optional<std::string> Failure() const {
    if (!anatomy_) return std::nullopt;
    return sim::ToString(anatomy_->category);
  }
  std::optional<double> LeverArm() const {
    if (!anatomy_) return std::nullopt;
    return anatomy_->lever_arm_m;
  }

 private:
  Reading MakeReading(const sim::GraspAttempt& attempt) const {
    Reading r;
    r.reading = attempt.reading;
    r.proprioception_names = sim::HandProprioceptionNames(assets_->scene().hand);
    r.touching = attempt.closing.touching();
    r.stalled = attempt.closing.stalled;
    r.contact_links = attempt.closing.contact_links_at_reading;
    return r;
  }

  std::shared_ptr<Assets> assets_;
  std::uint64_t seed_;
  std::string object_id_;
  std::string source_;
  sim::ObjectModel model_;  // outlives scene_ (declared before it)
  std::unique_ptr<sim::GraspScene> scene_;
  std::optional<DepthImage> view_;
  std::optional<sim::GraspAttempt> attempt_;
  std::optional<std::string> outcome_;
  std::optional<sim::FailureAnatomy> anatomy_;
  bool lifted_ = false;  // Lift() ran (not after a closing that touched nothing)
  int num_actions_ = 0;  // Act() calls since the grasp
};

// --- A policy's loop ----------------------------------------------------------------------------

// graspbench.PolicyError (a RuntimeError), made by the module.
PyObject* policy_error = nullptr;

// What run_policy gives back: the lift's outcome, why the loop stopped, every reading (the
// grasp's first, then each action's) and the actions executed.
struct PolicyRun {
  std::string status;
  std::string stop;  // "lift", "max_actions" or "sim_fault"
  std::vector<Reading> readings;
  std::vector<std::string> action_names;  // "" for a free translation
  std::vector<Eigen::Vector3d> p_H;
  std::optional<std::string> failure;
  std::optional<double> lever_arm_m;

  py::array_t<double> P_H() const {
    py::array_t<double> out({static_cast<py::ssize_t>(p_H.size()), py::ssize_t{3}});
    auto view = out.mutable_unchecked<2>();
    for (size_t i = 0; i < p_H.size(); ++i) {
      for (int a = 0; a < 3; ++a) view(static_cast<py::ssize_t>(i), a) = p_H[i][a];
    }
    return out;
  }
};

// The paper's loop with a user's policy: the scripted grasp, then policy(reading) -> an action
// (as Scene.act takes it) or "lift", acted on, until "lift" or `max_actions` actions, then the
// lift. A closing that faulted ends the loop (the world is not to be used again).
PolicyRun RunPolicy(Scene& scene, const py::object& policy, int max_actions, double clearance_m,
                    const ActionSet* actions_or_null) {
  const ActionSet& actions = actions_or_null != nullptr ? *actions_or_null : DefaultActions();
  const std::string trial = "graspbench.run_policy: trial (object '" + scene.object_id() +
                            "', seed " + std::to_string(scene.seed()) + ")";
  if (max_actions < 0) {
    throw InputError(trial + ": max_actions " + std::to_string(max_actions) + " is negative");
  }
  PolicyRun run;
  run.readings.push_back(scene.GraspScripted(clearance_m));
  for (;;) {
    if (scene.last_faulted()) {
      run.stop = "sim_fault";
      break;
    }
    if (scene.num_actions() >= max_actions) {
      run.stop = "max_actions";
      break;
    }
    const std::string at = trial + ", reading " + std::to_string(run.readings.size() - 1);
    py::object answer;
    try {
      // A copy: the policy may keep it, and run.readings grows.
      answer = policy(Reading(run.readings.back()));
    } catch (py::error_already_set& e) {
      if (!e.matches(PyExc_Exception)) throw;  // KeyboardInterrupt, SystemExit: as they are
      const std::string text = at + ": the policy raised " + TypeName(e.value()) + ": " +
                               py::str(e.value()).cast<std::string>();
      py::raise_from(e, policy_error, text.c_str());
      throw py::error_already_set();
    }
    if (py::isinstance<py::str>(answer) && answer.cast<std::string>() == "lift") {
      run.stop = "lift";
      break;
    }
    const auto [p_H, name] =
        ResolveAction(at + ": the policy's answer", answer, actions, ", or \"lift\"");
    run.readings.push_back(scene.ActP_H(p_H));
    run.action_names.push_back(name);
    run.p_H.push_back(p_H);
  }
  run.status = scene.Lift();
  run.failure = scene.Failure();
  run.lever_arm_m = scene.LeverArm();
  return run;
}

}  // namespace grasp::python

PYBIND11_MODULE(graspbench, m) {
  using grasp::python::Assets;
  using grasp::python::Reading;
  using grasp::python::Scene;
  m.doc() =
      "The grasping testbed's trials from Python: the scene of (object, seed) exactly as "
      "`grasp trial` makes it, its depth image and segmented cloud, the scripted grasp's tactile "
      "reading and the lift's outcome (docs/python.md).";

  // Bad input (grasp::InputError, std::invalid_argument) is a ValueError with the C++ text; a
  // call out of order (std::logic_error) a RuntimeError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const grasp::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::logic_error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  py::class_<Assets, std::shared_ptr<Assets>>(
      m, "Assets",
      "What every trial shares: the hand, the sim, camera and scene configs (the project's "
      "defaults under the assets folder unless given) and the YCB mirror (ycb_dir, else "
      "GRASP_YCB_DIR, else the built-in stand-ins).")
      .def(py::init<const std::optional<std::filesystem::path>&,
                    const std::optional<std::filesystem::path>&,
                    const std::optional<std::filesystem::path>&,
                    const std::optional<std::filesystem::path>&, const std::optional<std::string>&,
                    const std::vector<std::filesystem::path>&,
                    const std::optional<std::filesystem::path>&>(),
           py::arg("hand") = py::none(), py::arg("sim") = py::none(),
           py::arg("camera") = py::none(), py::arg("scene") = py::none(),
           py::arg("ycb_dir") = py::none(),
           py::arg("package_path") = std::vector<std::filesystem::path>{},
           py::arg("assets_dir") = py::none())
      .def_property_readonly("assets_dir", &Assets::assets_dir,
                             "The assets folder (GRASP_ASSETS_DIR, else found above the working "
                             "directory, as the CLI finds it)")
      .def_property_readonly("ycb_dir", &Assets::ycb_dir, "The YCB mirror, or None (stand-ins)")
      .def_property_readonly(
          "hand_name", [](const Assets& a) { return a.scene().hand.name; }, "The hand's name")
      .def_property_readonly(
          "hand_notes", [](const Assets& a) { return a.scene().hand.notes; },
          "What the loader made of the hand's URDF (the CLI prints them on stderr)")
      .def_property_readonly(
          "config_hash", [](const Assets& a) { return a.scene().sim.hash; },
          "The sim config's hash (the CLI line's config_hash)")
      .def_property_readonly(
          "proprioception_names",
          [](const Assets& a) { return grasp::sim::HandProprioceptionNames(a.scene().hand); },
          "Names of a reading's proprioception entries");

  py::class_<Reading>(m, "Reading",
                      "A tactile + proprioceptive reading at the grasp's reading point")
      .def_property_readonly("taxels", &Reading::Taxels,
                             "The pads' taxels, float64 (pads x rows x cols), each in [0, 1]")
      .def_property_readonly("pad_sums", &Reading::PadSums,
                             "Sum of each pad's taxels (the CLI line's reading.pad_sums)")
      .def_property_readonly("joints", &Reading::Joints, "The hand's joint angles [rad]")
      .def_property_readonly(
          "actuator_rad", [](const Reading& r) { return r.Tail(2); }, "The actuator's position")
      .def_property_readonly(
          "opening_m", [](const Reading& r) { return r.Tail(1); },
          "The opening between the pads [m] (the CLI line's reading.opening_m)")
      .def_property_readonly("proprioception", &Reading::Proprioception,
                             "Joint angles, actuator position, opening (proprioception_names)")
      .def_readonly("proprioception_names", &Reading::proprioception_names)
      .def_readonly("touching", &Reading::touching,
                    "The hand touches the object (the grasp can be lifted)")
      .def_readonly("stalled", &Reading::stalled, "Closing ended in a stall (the CLI's stalled)")
      .def_readonly("contact_links", &Reading::contact_links,
                    "Hand links touching the object at the reading (the CLI's contact_links)");

  py::class_<grasp::ActionSet>(
      m, "ActionSet",
      "The discrete set of corrective actions (the paper's section III-C): whole-hand "
      "translations p_H in the hand frame, approach+, approach-, lateral+, lateral- (an axis "
      "with step 0 left out)")
      .def(py::init([](double approach_step_m, double lateral_step_m) {
             grasp::ActionSetSettings settings;
             settings.approach_step_m = approach_step_m;
             settings.lateral_step_m = lateral_step_m;
             return grasp::ActionSet(settings);
           }),
           py::arg("approach_step_m") = grasp::ActionSetSettings{}.approach_step_m,
           py::arg("lateral_step_m") = grasp::ActionSetSettings{}.lateral_step_m)
      .def("__len__", &grasp::ActionSet::size)
      .def_property_readonly(
          "names",
          [](const grasp::ActionSet& a) {
            std::vector<std::string> names;
            for (const grasp::Action& action : a.actions()) names.push_back(action.name);
            return names;
          },
          "The actions' names, in index order (approach+11mm, ...)")
      .def_property_readonly("p_H", &grasp::python::ActionsP_H,
                             "The actions' translations, float64 N x 3 [m], hand frame")
      .def("index_of", &grasp::ActionSet::IndexOf, py::arg("name"),
           "The index of the action called name, or -1")
      .def("__repr__",
           [](const grasp::ActionSet& a) { return "graspbench.ActionSet(" + a.Names() + ")"; });
  m.def(
      "default_action_set", [] { return grasp::python::DefaultActions(); },
      "The default action set: the paper's four actions, +/-11 mm along z_H and +/-8 mm along "
      "y_H (ActionSetSettings' defaults, reproduce.yaml's `actions`)");

  py::class_<Scene>(m, "Scene",
                    "One trial's scene: the object placed from the seed exactly as "
                    "`grasp trial --object ID --seed N` places it")
      .def(py::init([](std::shared_ptr<Assets> assets, const std::string& object_id,
                       const py::object& seed) {
             return std::make_unique<Scene>(std::move(assets), object_id, seed);
           }),
           py::arg("assets").none(false), py::arg("object_id"), py::arg("seed"))
      .def_property_readonly("object_id", &Scene::object_id)
      .def_property_readonly("seed", &Scene::seed)
      .def_property_readonly("objects", &Scene::source,
                             "Where the object came from: built-in, ycb or stand-ins (the CLI "
                             "line's objects)")
      .def_property_readonly("initial_pose", &Scene::InitialPose,
                             "The object's pose after settling, 4 x 4 (the CLI's X_WO_initial); "
                             "for logs, not for a method")
      .def("depth_image", &Scene::DepthArray,
           "The depth image before the grasp, float32 rows x cols [m], 0 where nothing was "
           "measured; rendered once, then the same array")
      .def("cloud", &Scene::Cloud,
           "The segmented object points of the depth image in the world frame, N x 3 [m]")
      .def("grasp_scripted", &Scene::GraspScripted, py::arg("clearance_m") = 0.015,
           "The CLI's scripted top-down grasp on the object's TRUE pose (a test grasp, not a "
           "method); returns the Reading")
      .def_property_readonly("failure", &Scene::Failure,
                             "After lift(): why the grasp failed, from the simulator's truth "
                             "(held, missed, ...: the CLI line's failure); not for a method")
      .def_property_readonly("lever_arm_m", &Scene::LeverArm,
                             "After lift(): gravity's lever arm about the closing axis at the "
                             "reading [m] (the CLI line's lever_arm_m)")
      .def("snapshot", &Scene::Snapshot, py::arg("path") = py::none(),
           "The panel of the scene's current state that `grasp trial --snapshots` writes "
           "(placed, after the grasp with the pads, after the lift): uint8 rows x cols x 3, and "
           "a PNG at path if given")
      .def("act", &Scene::Act, py::arg("action"), py::arg("actions") = nullptr,
           "After the grasp, one adaption action as a trial's row executes it "
           "(GraspScene::ExecuteAction): open, translate the hand by p_H in the hand frame, "
           "close, settle, read. action: an index into actions (default_action_set() unless "
           "given), an action's name, or a 3-vector p_H [m]. Returns the new Reading")
      .def_property_readonly("num_actions", &Scene::num_actions, "Actions executed since the grasp")
      .def_property_readonly("hand_pose", &Scene::HandPose,
                             "The measured hand pose X_WH, 4 x 4; for logs and tests, not for a "
                             "method")
      .def_property_readonly("hand_target", &Scene::HandTarget,
                             "The pose the hand was last driven to (with its placement's "
                             "calibration error), 4 x 4; None before the grasp; not for a method")
      .def("lift", &Scene::Lift,
           "Lift, hold, shake: the outcome, as the CLI line's status (stable, slipped, dropped, "
           "no_contact, sim_fault)");

  grasp::python::policy_error =
      PyErr_NewExceptionWithDoc("graspbench.PolicyError",
                                "A policy given to run_policy raised; the message names the trial "
                                "and the reading, __cause__ is the policy's exception",
                                PyExc_RuntimeError, nullptr);
  if (grasp::python::policy_error == nullptr) throw py::error_already_set();
  m.add_object("PolicyError", py::handle(grasp::python::policy_error));

  using grasp::python::PolicyRun;
  py::class_<PolicyRun>(m, "PolicyRun", "What run_policy did: the outcome and the readings")
      .def_readonly("status", &PolicyRun::status, "The lift's outcome (as Scene.lift())")
      .def_readonly("stop", &PolicyRun::stop,
                    "Why the loop ended: lift (the policy said so), max_actions, or sim_fault "
                    "(a closing faulted)")
      .def_readonly("readings", &PolicyRun::readings, "The grasp's Reading, then each action's")
      .def_readonly("actions", &PolicyRun::action_names,
                    "The executed actions' names ('' for a free translation)")
      .def_property_readonly("p_H", &PolicyRun::P_H,
                             "The executed actions' translations, N x 3 [m], hand frame")
      .def_readonly("failure", &PolicyRun::failure, "As Scene.failure after the lift")
      .def_readonly("lever_arm_m", &PolicyRun::lever_arm_m, "As Scene.lever_arm_m");
  m.def("run_policy", &grasp::python::RunPolicy, py::arg("scene"), py::arg("policy"),
        py::arg("max_actions") = grasp::GraspAdapterSettings{}.max_iterations,
        py::arg("clearance_m") = 0.015, py::arg("actions") = nullptr,
        "The paper's loop with a Python policy on a fresh scene: the scripted grasp, then "
        "policy(reading) -> an action (as Scene.act takes it) or \"lift\", acted on, until "
        "\"lift\" or max_actions actions, then the lift. Returns a PolicyRun. A policy that "
        "raises: PolicyError naming the trial, the policy's exception as __cause__; an answer "
        "that is not an action: ValueError naming the trial and the answer");
}
