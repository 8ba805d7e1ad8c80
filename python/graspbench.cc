// graspbench: the testbed's trials from Python (docs/python.md). A thin pybind11 layer over the
// code `grasp trial` runs (experiments/src/cli/trial_command.cc): the same asset loading, object
// library, GraspScene, scripted top-down grasp and lift, so a scene of (object, seed) here is the
// CLI's trial of (object, seed), bit for bit. Nothing here simulates on its own.
#include <dlfcn.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "batch/integer_text.h"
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
    for (const std::string& name : sim::BuiltInObjectNames()) {
      if (name == id) return {sim::BuiltInObject(id), "built-in"};
    }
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
        phase = "grasp: " + sim::ToString(attempt_->closing.status);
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
};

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
      .def("lift", &Scene::Lift,
           "Lift, hold, shake: the outcome, as the CLI line's status (stable, slipped, dropped, "
           "no_contact, sim_fault)");
}
