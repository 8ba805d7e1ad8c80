#include "summary/class_summary.h"

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "batch/trial_log.h"
#include "experiments/batch/batch_test_utilities.h"
#include "experiments/summary/summary_fixture.h"
#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "summary/summary.h"
#include "test_utilities/test_utilities.h"

namespace grasp::cli {
namespace {

using grasp::testing::HandMadeClass;
using grasp::testing::HandMadeTrialRecords;
using grasp::testing::ScratchDir;
using nlohmann::json;

// Rates of a few counts: one division, far below 1e-12.
constexpr double kRateTolerance = 1e-12;

// A small reading (one 2 x 2 pad), as the records carry it.
TactileReading SmallReading() {
  TactileReading reading;
  reading.pads = {Eigen::MatrixXd::Constant(2, 2, 0.25)};
  reading.X_HP = {Eigen::Isometry3d::Identity()};
  reading.proprioception = Eigen::VectorXd::Constant(1, 0.5);
  return reading;
}

// An experience line as trials/experience_trial.cc makes it: a plan and label0, or no plan
// (an empty label).
ExperienceRecord ExperienceLine(const std::string& object, int index, const std::string& label0) {
  ExperienceRecord r;
  r.header.key = object + "#00" + std::to_string(index);
  r.header.object = object;
  r.header.seed_index = index;
  r.header.seed = 11;
  if (label0.empty()) {
    r.header.status = "no_grasp_planned";
    return r;
  }
  r.plan_status.status = GraspPlanStatus::kOk;
  r.plan = ExperiencePlanRecord{2, PoseRecord::Of(Eigen::Isometry3d::Identity()), 0.08,
                                GraspType::kPinch, 0.0};
  const sim::GraspStatus label = label0 == "stable"    ? sim::GraspStatus::kStable
                                 : label0 == "dropped" ? sim::GraspStatus::kDropped
                                                       : sim::GraspStatus::kSimFault;
  r.initial = LabelledReading{SmallReading(), label, std::nullopt};
  r.closed0 = true;
  return r;
}

std::vector<ExperienceRecord> HandMadeExperience() {
  return {ExperienceLine("031_spoon", 0, "stable"),
          ExperienceLine("031_spoon", 1, "dropped"),
          ExperienceLine("proc_box_0012", 0, "stable"),
          ExperienceLine("proc_box_0012", 1, ""),
          ExperienceLine("proc_box_0012", 2, "sim_fault"),
          ExperienceLine("026_sponge", 0, "stable")};  // trained on, not held out
}

// An exploration line as trials/exploration_trial.cc makes it, with these outcomes.
ExplorationRecord ExplorationLine(const std::string& object,
                                  const std::vector<sim::GraspStatus>& outcomes) {
  ExplorationRecord r;
  r.header.key = object + "#000";
  r.header.object = object;
  r.num_candidates = outcomes.size() + 4;
  for (const sim::GraspStatus outcome : outcomes) {
    r.grasps.push_back(
        {PoseRecord::Of(Eigen::Isometry3d::Identity()), 0.08, GraspType::kPinch, 0.0, outcome});
  }
  return r;
}

std::vector<ExplorationRecord> HandMadeExploration() {
  using sim::GraspStatus;
  ExplorationRecord errored = ExplorationLine("proc_box_0013", {});
  errored.header.status = "error";
  return {ExplorationLine("031_spoon",
                          {GraspStatus::kStable, GraspStatus::kNoContact, GraspStatus::kSimFault}),
          ExplorationLine("proc_box_0012", {GraspStatus::kStable, GraspStatus::kStable}), errored};
}

// The line of `table` that starts with `name` and a blank ("" when none does).
std::string RowOf(const std::string& table, const std::string& name) {
  std::istringstream in(table);
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with(name + " ")) return line;
  }
  return "";
}

TEST(ClassSummary, CountsPerObjectAsTable1Does) {
  const json per_object = PerObjectJson(PerObjectTallies(HandMadeTrialRecords(), HandMadeClass));
  ASSERT_EQ(per_object.size(), 5u);  // A..E; D's only trial faulted, so n = 0
  EXPECT_EQ(per_object["A"],
            json({{"class", "box"}, {"n", 2}, {"stable_without", 1}, {"stable_with", 1}}));
  EXPECT_EQ(per_object["B"]["stable_without"], 0);
  EXPECT_EQ(per_object["B"]["stable_with"], 2);
  EXPECT_EQ(per_object["C"]["stable_without"], 1);
  EXPECT_EQ(per_object["C"]["stable_with"], 0);
  EXPECT_EQ(per_object["D"]["n"], 0);
  EXPECT_EQ(per_object["E"]["class"], kUnknownClass);
  EXPECT_EQ(per_object["E"]["n"], 1);
}

TEST(ClassSummary, PerClassSumsToTable1) {
  const json summary = ComputeSummary(HandMadeTrialRecords(), 0.5);
  const json per_class = PerClassJson(PerObjectTallies(HandMadeTrialRecords(), HandMadeClass));
  const json& box = per_class["box"];
  EXPECT_EQ(box["objects"], 2);
  EXPECT_EQ(box["n"], 4);
  EXPECT_EQ(box["stable_without"], 1);
  EXPECT_EQ(box["stable_with"], 3);
  EXPECT_NEAR(box["rate_without"].get<double>(), 0.25, kRateTolerance);
  EXPECT_NEAR(box["rate_with"].get<double>(), 0.75, kRateTolerance);
  EXPECT_EQ(per_class["cylinder"]["objects"], 1);
  EXPECT_TRUE(per_class["cylinder"]["rate_with"].is_null());  // n = 0
  EXPECT_EQ(per_class["open_container"]["objects"], 0);       // every class has a row
  EXPECT_EQ(per_class[kUnknownClass]["n"], 1);
  int n = 0, with = 0, without = 0;
  for (const auto& [name, c] : per_class.items()) {
    n += c["n"].get<int>();
    with += c["stable_with"].get<int>();
    without += c["stable_without"].get<int>();
  }
  EXPECT_EQ(n, summary["num_counted"]);
  EXPECT_EQ(with, summary["table1"]["with"]["total"]["stable"]);
  EXPECT_EQ(without, summary["table1"]["without"]["total"]["stable"]);
  // Without an "unknown" object there is no "unknown" row.
  EXPECT_FALSE(PerClassJson({}).contains(kUnknownClass));
  EXPECT_EQ(PerClassJson({}).size(), 5u);
}

TEST(ClassSummary, HeldOutTrainingCountsPlannedGrasps) {
  const json held = HeldOutTrainingJson({"031_spoon", "073-e_lego_duplo", "proc_box_0012"},
                                        HandMadeExperience(), HandMadeClass);
  EXPECT_EQ(held["per_object"]["031_spoon"],
            json({{"class", "flat_tool"}, {"n", 2}, {"stable", 1}, {"not_counted", 0}}));
  // No plan and a sim fault are not counted.
  EXPECT_EQ(held["per_object"]["proc_box_0012"]["n"], 1);
  EXPECT_EQ(held["per_object"]["proc_box_0012"]["not_counted"], 2);
  EXPECT_EQ(held["per_object"]["073-e_lego_duplo"]["n"], 0);  // held out, no lines
  EXPECT_FALSE(held["per_object"].contains("026_sponge"));
  EXPECT_EQ(held["per_class"]["box"],
            json({{"objects", 2}, {"n", 1}, {"stable", 1}, {"rate", 1.0}}));
  EXPECT_EQ(held["per_class"]["flat_tool"]["stable"], 1);
  EXPECT_EQ(held["total"]["objects"], 3);
  EXPECT_EQ(held["total"]["n"], 3);
  EXPECT_EQ(held["total"]["stable"], 2);
}

TEST(ClassSummary, ExplorationByClass) {
  const json by_class = ExplorationByClassJson(HandMadeExploration(), HandMadeClass);
  EXPECT_EQ(by_class["flat_tool"],
            json({{"objects", 1}, {"grasps", 2}, {"stable", 1}, {"rate", 0.5}, {"sim_fault", 1}}));
  EXPECT_EQ(by_class["box"]["grasps"], 2);  // proc_box_0013's line errored: not counted
  EXPECT_EQ(by_class["box"]["objects"], 1);
  EXPECT_FALSE(by_class.contains("cylinder"));  // nothing explored
}

TEST(ClassSummary, RunFolderWithAndWithoutStageFiles) {
  ScratchDir dir;
  const std::vector<PairedTrialRecord> records = HandMadeTrialRecords();
  json summary = ComputeSummary(records, 0.5);
  const json before = summary;
  AddClassSummary(records, dir.path(), ReadTrainingReportIfAny(dir.path()), HandMadeClass, summary);
  // A folder of trials only: the stage blocks are marked absent, nothing else changes.
  EXPECT_TRUE(summary["held_out_training"].contains("absent"));
  EXPECT_TRUE(summary["exploration_by_class"].contains("absent"));
  EXPECT_EQ(summary["per_class"]["box"]["n"], 4);
  for (const auto& [key, value] : before.items()) EXPECT_EQ(summary[key], value) << key;
  EXPECT_NE(FormatClassTable(summary).find("total"), std::string::npos);

  std::map<std::string, json> experience, exploration;
  for (const ExperienceRecord& r : HandMadeExperience()) experience[r.header.key] = r;
  for (const ExplorationRecord& r : HandMadeExploration()) exploration[r.header.key] = r;
  WriteCanonicalFile(dir.path() / "experience.jsonl", experience);
  WriteCanonicalFile(dir.path() / "exploration.jsonl", exploration);
  AddClassSummary(records, dir.path(), ReadTrainingReportIfAny(dir.path()), HandMadeClass, summary);
  EXPECT_TRUE(summary["held_out_training"].contains("absent"));  // no training_report.json
  EXPECT_EQ(summary["exploration_by_class"]["box"]["stable"], 2);

  WriteFileAtomically(dir.path() / "training_report.json",
                      json({{"held_out_objects", {"031_spoon", "proc_box_0012"}}}).dump());
  AddClassSummary(records, dir.path(), ReadTrainingReportIfAny(dir.path()), HandMadeClass, summary);
  EXPECT_EQ(summary["held_out_training"]["total"]["n"], 3);
  const std::string table = FormatClassTable(summary);
  const std::string box = RowOf(table, "box");
  EXPECT_NE(box.find(" 2       4 "), std::string::npos) << table;  // objects, trials
  EXPECT_NE(box.find(" 1 (25%) "), std::string::npos) << table;
  EXPECT_NE(box.find(" 3 (75%) "), std::string::npos) << table;
  EXPECT_TRUE(box.ends_with(" 1/1")) << table;  // held out: 1 of 1 planned grasps stable
  EXPECT_TRUE(RowOf(table, "flat_tool").ends_with(" 1/2")) << table;
  EXPECT_TRUE(RowOf(table, "total").ends_with(" 2/3")) << table;
  EXPECT_TRUE(RowOf(table, "sphere_fruit").ends_with(" -")) << table;  // no trials

  WriteFileAtomically(dir.path() / "training_report.json",
                      json({{"held_out_objects", "031_spoon"}}).dump());
  GRASP_EXPECT_THROW_MESSAGE(
      AddClassSummary(records, dir.path(), ReadTrainingReportIfAny(dir.path()), HandMadeClass,
                      summary),
      InputError, "training_report.json.held_out_objects: must be an array");
}

TEST(ClassSummary, LoadsTheClassesOfTheAssets) {
  const ObjectClassOf class_of =
      LoadObjectClasses(grasp::testing::SourceDir() / "assets" / "objects");
  EXPECT_EQ(class_of("002_master_chef_can"), "cylinder");
  EXPECT_EQ(class_of("065-c_cups"), "open_container");
  EXPECT_EQ(class_of("proc_ellipsoid_0003"), "sphere_fruit");
  EXPECT_EQ(class_of("A"), kUnknownClass);
}

}  // namespace
}  // namespace grasp::cli
