// Runs experiments/report/make_report.py on the summary of the hand-made trial lines. Skips when
// no python3 with matplotlib is found.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "batch/trial_log.h"
#include "experiments/batch/batch_test_utilities.h"
#include "experiments/summary/summary_fixture.h"
#include "grasp/common/atomic_file.h"
#include "records/experience_record.h"
#include "summary/build_summary.h"
#include "summary/calibration_summary.h"
#include "summary/class_summary.h"
#include "summary/decomposition.h"
#include "summary/summary.h"
#include "test_utilities/test_utilities.h"

namespace grasp::cli {
namespace {

using grasp::testing::ReadBytes;
using grasp::testing::ScratchDir;

std::string Quote(const std::string& text) { return "'" + text + "'"; }

// Interpreters to try: GRASP_PYTHON, python3, then Debian's own (where python3-matplotlib lives
// even when another python3 comes first on PATH).
std::vector<std::string> PythonCandidates() {
  std::vector<std::string> candidates;
  if (const char* python = std::getenv("GRASP_PYTHON"); python != nullptr && *python != '\0') {
    candidates.push_back(python);
  }
  candidates.push_back("python3");
  candidates.push_back("/usr/bin/python3");
  return candidates;
}

int RunScript(const std::string& python, const std::filesystem::path& summary,
              const std::filesystem::path& run_dir, const std::filesystem::path& out) {
  const std::filesystem::path script =
      grasp::testing::SourceDir() / "experiments" / "report" / "make_report.py";
  const std::string command = Quote(python) + " " + Quote(script.string()) + " --summary " +
                              Quote(summary.string()) + " --run-dir " + Quote(run_dir.string()) +
                              " --out-dir " + Quote(out.string()) + " 2>" +
                              Quote((out.parent_path() / "stderr.txt").string());
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Report, WritesTheHtmlAndFiguresAndRejectsABadSummary) {
  ScratchDir dir;
  const auto lines = grasp::testing::HandMadeTrialLines();
  std::map<std::string, nlohmann::json> by_key;
  for (const auto& line : lines) by_key[line["key"].get<std::string>()] = line;
  const auto trials = dir.path() / "trials.jsonl";
  WriteCanonicalFile(trials, by_key);
  // The per-class blocks, with one held-out training object of one planned, stable grasp, and
  // the held-out classifier's calibration on four samples, three touching.
  WriteFileAtomically(
      dir.path() / "training_report.json",
      nlohmann::json(
          {{"held_out_objects", {"proc_box_0004"}},
           {"calibration", CalibrationSetsJson({0.1, 0.8, 0.8, 0.8}, {false, true, true, false},
                                               {false, true, true, true})}})
          .dump());
  ExperienceRecord planned;  // one planned, stable grasp, as trials/experience_trial.cc makes it
  planned.header = {"proc_box_0004#000", "proc_box_0004", 0, 5, "ok", std::nullopt};
  planned.plan_status.status = GraspPlanStatus::kOk;
  planned.plan = ExperiencePlanRecord{0, PoseRecord::Of(Eigen::Isometry3d::Identity()), 0.08,
                                      GraspType::kPinch, 0.0};
  TactileReading reading;
  reading.pads = {Eigen::MatrixXd::Constant(2, 2, 0.25)};
  reading.X_HP = {Eigen::Isometry3d::Identity()};
  reading.proprioception = Eigen::VectorXd::Constant(1, 0.5);
  planned.initial = LabelledReading{reading, sim::GraspStatus::kStable, std::nullopt};
  WriteCanonicalFile(dir.path() / "experience.jsonl", {{planned.header.key, planned}});
  // A snapshot sheet of trial C#001 where grasp reproduce --snapshots puts it.
  std::filesystem::create_directories(dir.path() / "snapshots" / "C_001");
  std::ofstream(dir.path() / "snapshots" / "C_001" / "sheet.png") << "\x89PNG";
  // The run's summary, as grasp summarize writes it (no run.json: the threshold is given). The
  // script gets only the summary, in a folder of its own: it reads no other file.
  SummaryOptions options;
  options.stable_threshold = 0.5;
  options.objects_dir = grasp::testing::SourceDir() / "assets" / "objects";
  nlohmann::json computed = BuildSummary(dir.path(), options);
  // The hand-made objects' classes: A, B, D and E boxes, C a flat tool.
  AddClassSummary(
      grasp::testing::HandMadeTrialRecords(), dir.path(), ReadTrainingReportIfAny(dir.path()),
      [](const std::string& id) { return id == "C" ? "flat_tool" : "box"; }, computed);
  computed["decomposition"] =
      DecompositionJson(grasp::testing::HandMadeTrialRecords(), 0.5,
                        [](const std::string& id) { return id == "C" ? "flat_tool" : "box"; });
  std::filesystem::create_directories(dir.path() / "alone");
  const auto summary_alone = dir.path() / "alone" / "summary.json";
  WriteFileAtomically(summary_alone, computed.dump(2));
  const auto out = dir.path() / "report";
  // The script exits 3 without matplotlib (127: no such interpreter): try the next one.
  std::optional<std::string> python;
  for (const std::string& candidate : PythonCandidates()) {
    const int status = RunScript(candidate, summary_alone, dir.path(), out);
    if (status == 3 || status == 127) continue;
    ASSERT_EQ(status, 0) << ReadBytes(dir.path() / "stderr.txt");
    python = candidate;
    break;
  }
  if (!python) GTEST_SKIP() << "no python3 with matplotlib found (set GRASP_PYTHON)";
  for (const char* figure : {"fig4_iterations.png", "fig5_estimates.png", "fig6_a_b1_b2.png",
                             "calibration.png", "reliability.png"}) {
    EXPECT_EQ(ReadBytes(out / figure).substr(1, 3), "PNG") << figure;
  }
  const std::string html = ReadBytes(out / "report.html");
  EXPECT_NE(html.find("<td>37 (88.1%)</td><td>5</td>"), std::string::npos);  // Paper, with.
  EXPECT_NE(html.find("<td>8 (44.4%)</td><td>10</td>"), std::string::npos);  // Paper, without.
  EXPECT_NE(html.find("<td>3 (42.9%)"), std::string::npos);                  // Ours, with, total.
  EXPECT_NE(html.find("NOT reproduced"), std::string::npos);  // +14.3 points but p = 1.
  EXPECT_NE(html.find("baseline: oracle"), std::string::npos);
  EXPECT_NE(html.find("C#001"), std::string::npos);  // The per-trial table.
  EXPECT_NE(html.find("<h2>Snapshot sheets</h2>"), std::string::npos);
  EXPECT_NE(html.find("<a href='../snapshots/C_001/sheet.png'>sheet</a>"), std::string::npos);
  EXPECT_EQ(html.find("snapshots/C_000"), std::string::npos);  // no sheet, no link
  // Per class: A, B, D and E are boxes (5 counted trials), C a flat tool; the held-out box 1/1.
  EXPECT_NE(html.find("<h2>Grasp success per object class</h2>"), std::string::npos);
  EXPECT_NE(html.find("<tr><td>box</td><td>4</td><td>5</td><td>1 (20.0%)</td><td>3 (60.0%)</td>"
                      "<td>1/1 (1 object)</td></tr>"),
            std::string::npos);
  EXPECT_NE(html.find("<tr><td>flat_tool</td><td>1</td><td>2</td><td>1 (50.0%)</td><td>0 (0.0%)"
                      "</td><td>&ndash;</td></tr>"),
            std::string::npos);
  EXPECT_NE(html.find("<td>proc_box_0004</td><td>box</td><td>held-out training</td><td>1</td>"),
            std::string::npos);
  // Calibration on novel objects: the held-out touching samples 0.8 x 3, two stable.
  EXPECT_NE(html.find("<h2>Calibration on novel objects</h2>"), std::string::npos);
  EXPECT_NE(html.find("<tr><td>held-out training objects, touching samples</td><td>3</td>"
                      "<td>0.500</td><td>0.133</td><td>0.240</td><td>3 (100.0%)</td></tr>"),
            std::string::npos);

  // Why corrections help or not: the chain, the categories and the classes (decomposition_test.cc
  // works the counts out; here E#000 is a box).
  EXPECT_NE(html.find("<h2>Why corrections help or not</h2>"), std::string::npos);
  EXPECT_NE(
      html.find("<tr><td>flagged by the estimate (predicted unstable)</td><td>4 of 5 (80.0%)"),
      std::string::npos);
  EXPECT_NE(html.find("<tr><td>rescuable by the action set with at most 2 actions</td><td>2 of 5 "
                      "(40.0%)"),
            std::string::npos);
  EXPECT_NE(html.find("<tr><td>rescued by the random action</td><td>1 of 5 (20.0%)"),
            std::string::npos);
  EXPECT_NE(html.find("left out of it: random action: 2, naive predictor: 2, oracle: 2"),
            std::string::npos);
  EXPECT_NE(html.find("<th>rescued: method / random action / naive predictor / oracle</th>"),
            std::string::npos);
  EXPECT_NE(html.find("<tr><td>turned_out</td><td>2</td><td>2</td><td>1</td><td>2</td>"
                      "<td>2 / 1 / 1 / 2</td><td>70 / 80</td></tr>"),
            std::string::npos);
  EXPECT_NE(html.find("<tr><td>box</td><td>5</td><td>4</td><td>3</td><td>1</td><td>2</td>"
                      "<td>2 / 1 / 1 / 2</td><td>0 / 0 / 0 / 0</td></tr>"),
            std::string::npos);
  // The methods x classes table: each row's total with its p against without and random (the
  // random row has one pair only it holds, B#001; the naive row agrees with it on every pair).
  EXPECT_NE(html.find("<h2>Method rows per object class</h2>"), std::string::npos);
  EXPECT_NE(html.find("<td>random action <small>(random)</small></td>"), std::string::npos);
  EXPECT_NE(html.find("<td>2/5 (40.0%)<br><small>p 1 / &ndash;</small></td></tr>"),
            std::string::npos);
  EXPECT_NE(html.find("<td>2/5 (40.0%)<br><small>p 1 / 1</small></td></tr>"), std::string::npos);

  computed.erase("decomposition");  // a summary written before the block existed
  WriteFileAtomically(summary_alone, computed.dump(2));
  EXPECT_EQ(RunScript(*python, summary_alone, dir.path(), out), 2);
  EXPECT_NE(ReadBytes(dir.path() / "stderr.txt").find("missing field 'decomposition'"),
            std::string::npos);
  std::ofstream(summary_alone) << "{\"schema\": \"something-else\"}";
  EXPECT_EQ(RunScript(*python, summary_alone, dir.path(), out), 2);
  EXPECT_NE(ReadBytes(dir.path() / "stderr.txt").find("field 'schema' must be"), std::string::npos);
}

}  // namespace
}  // namespace grasp::cli
