#include "summary/decomposition.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "experiments/summary/summary_fixture.h"
#include "grasp/common/error.h"
#include "records/method_row.h"
#include "summary/summary.h"
#include "test_utilities/test_utilities.h"

// The effect decomposed on the hand-made trials (summary_fixture.h), worked out by hand, and the
// identities between its counts and the summary's rates on every block.
namespace grasp::cli {
namespace decomposition_test {  // named: the unity build joins this file with summary_test.cc

using grasp::testing::HandMadeClass;
using grasp::testing::HandMadeTrialRecords;
using nlohmann::json;

// The paper's threshold: p above it is predicted stable.
constexpr double kThreshold = 0.5;
// Medians of two lever arms: one addition and a halving, far below 1e-12 m.
constexpr double kLeverTolerance = 1e-12;

json Summary(const std::vector<PairedTrialRecord>& trials, double threshold = kThreshold) {
  return ComputeSummary(trials, threshold, 0.95, HandMadeClass);
}

int Count(const json& v) { return v.is_null() ? 0 : v.get<int>(); }

// "with" and every row a config may list (records/method_row.h).
std::vector<std::string> AllRows() {
  std::vector<std::string> rows = {"with"};
  for (const MethodRow& row : MethodRows()) rows.push_back(row.name);
  return rows;
}

// The identities of decomposition.h within one block (`where` names it in a failure).
void ExpectBlockIdentities(const json& b, int depth, const std::string& where) {
  SCOPED_TRACE(where);
  const int failures = b["failures"].get<int>();
  const int without_stable = b["without_stable"].get<int>();
  EXPECT_EQ(b["trials"].get<int>(), without_stable + failures);
  int categories = 0;
  for (const auto& [name, k] : b["categories"].items()) {
    categories += k.get<int>();
    EXPECT_EQ(b["by_category"][name]["failures"], k) << name;
  }
  EXPECT_EQ(categories, failures);
  EXPECT_EQ(b["rates"]["without"]["stable"].get<int>(), without_stable);
  EXPECT_EQ(b["rates"]["without"]["n"], b["trials"]);
  for (const std::string& row : AllRows()) {
    SCOPED_TRACE(row);
    if (!b["rates"].contains(row)) {  // the row did not run: absent throughout
      EXPECT_FALSE(b["rescued"].contains(row));
      EXPECT_FALSE(b["broken"].contains(row));
      EXPECT_FALSE(b["missing"].contains(row));
      continue;
    }
    const json& rate = b["rates"][row];
    const json missing = b["missing"].value(row, json());
    const int missing_stable = missing.is_null() ? 0 : missing["without_stable"].get<int>();
    const int missing_failures = missing.is_null() ? 0 : missing["failures"].get<int>();
    EXPECT_EQ(rate["stable"].get<int>(), without_stable - missing_stable -
                                             b["broken"][row].get<int>() +
                                             b["rescued"][row].get<int>());
    EXPECT_EQ(rate["n"].get<int>(), b["trials"].get<int>() - missing_stable - missing_failures);
  }
  for (const std::string& row : AllRows()) {  // the rows that gate on the estimate
    if (row != "replan" && b["rescued"].contains(row)) {
      EXPECT_LE(b["rescued"][row].get<int>(), b["flagged"].get<int>()) << row;
    }
  }
  EXPECT_LE(b["flagged"].get<int>(), failures);
  if (depth == 0) {
    EXPECT_TRUE(b["rescuable"].is_null());
    EXPECT_FALSE(b["rates"].contains("ceiling"));
    return;
  }
  int previous = 0;
  for (int d = 1; d <= depth; ++d) {
    const int r = b["rescuable"][std::to_string(d)].get<int>();
    EXPECT_LE(previous, r) << "depth " << d;
    previous = r;
  }
  EXPECT_LE(previous, failures);
  EXPECT_EQ(b["rates"]["ceiling"]["stable"].get<int>(), without_stable + previous);
}

// Sums `blocks` (per_class or per_object) field by field and compares with `total`.
void ExpectBlocksSumToTotal(const json& blocks, const json& total, int depth,
                            const std::string& where) {
  SCOPED_TRACE(where);
  std::map<std::string, int> sums;
  for (const auto& [name, b] : blocks.items()) {
    for (const char* field : {"trials", "without_stable", "failures", "flagged", "false_alarms"})
      sums[field] += b[field].get<int>();
    for (const auto& [category, k] : b["categories"].items())
      sums["category " + category] += k.get<int>();
    for (int d = 1; d <= depth; ++d)
      sums["rescuable"] += b["rescuable"][std::to_string(d)].get<int>();
    for (const std::string& row : AllRows()) {
      sums["rescued " + row] += Count(b["rescued"].value(row, json()));
      sums["broken " + row] += Count(b["broken"].value(row, json()));
      if (b["rates"].contains(row)) sums["stable " + row] += b["rates"][row]["stable"].get<int>();
    }
  }
  for (const char* field : {"trials", "without_stable", "failures", "flagged", "false_alarms"})
    EXPECT_EQ(sums[field], total[field].get<int>()) << field;
  for (const auto& [category, k] : total["categories"].items())
    EXPECT_EQ(sums["category " + category], k.get<int>()) << category;
  int rescuable = 0;
  for (int d = 1; d <= depth; ++d) rescuable += total["rescuable"][std::to_string(d)].get<int>();
  EXPECT_EQ(sums["rescuable"], rescuable);
  for (const std::string& row : AllRows()) {
    EXPECT_EQ(sums["rescued " + row], Count(total["rescued"].value(row, json()))) << row;
    EXPECT_EQ(sums["broken " + row], Count(total["broken"].value(row, json()))) << row;
    if (total["rates"].contains(row)) {
      EXPECT_EQ(sums["stable " + row], total["rates"][row]["stable"].get<int>()) << row;
    }
  }
}

// Every identity of decomposition.h on `summary`, and its rates against Table 1 and the
// method rows.
void ExpectIdentities(const json& summary) {
  const json& d = summary["decomposition"];
  const int depth = d["ceiling_depth"].get<int>();
  const json& total = d["total"];
  ExpectBlockIdentities(total, depth, "total");
  for (const auto& [name, b] : d["per_class"].items()) ExpectBlockIdentities(b, depth, name);
  for (const auto& [id, b] : d["per_object"].items()) ExpectBlockIdentities(b, depth, id);
  ExpectBlocksSumToTotal(d["per_class"], total, depth, "per_class");
  ExpectBlocksSumToTotal(d["per_object"], total, depth, "per_object");
  EXPECT_EQ(total["trials"], summary["num_counted"]);
  EXPECT_EQ(total["rates"]["with"], summary["table1"]["with"]["total"]);
  EXPECT_EQ(total["rates"]["without"], summary["table1"]["without"]["total"]);
  EXPECT_EQ(d["rows"].size(), summary["methods"].size());
  for (const std::string& row : AllRows()) {
    if (summary["methods"].contains(row)) {
      EXPECT_EQ(total["rates"][row], summary["methods"][row]["total"]) << row;
    } else {
      EXPECT_FALSE(total["rates"].contains(row)) << row;
    }
  }
}

TEST(Decomposition, TotalsByHand) {
  const json summary = Summary(HandMadeTrialRecords());
  const json& d = summary["decomposition"];
  EXPECT_EQ(d["ceiling_depth"], 2);
  const json& total = d["total"];
  EXPECT_EQ(total["trials"], 7);  // D#001's sim fault is not counted (nor its rescuing ceiling)
  EXPECT_EQ(total["without_stable"], 2);  // A#000, C#000
  EXPECT_EQ(total["failures"], 5);        // A#001, B#000, B#001, C#001, E#000
  EXPECT_EQ(total["categories"], json({{"missed", 1},
                                       {"touched_without_pad", 0},
                                       {"pushed_away", 0},
                                       {"turned_out", 2},
                                       {"slid_out", 1},
                                       {"dropped_in_shake", 0},
                                       {"no_grasp_planned", 1}}));
  EXPECT_EQ(total["flagged"], 4);       // all but A#001 (p 0.9)
  EXPECT_EQ(total["false_alarms"], 1);  // C#000 (p 0.4) held without corrections
  EXPECT_EQ(total["gate"]["recall"], 0.8);
  EXPECT_EQ(total["gate"]["precision"], 0.8);
  EXPECT_EQ(total["rescuable"], json({{"1", 1}, {"2", 2}}));  // B#000 with one action, B#001 two
  EXPECT_EQ(d["rows"], json({"with", "random", "naive", "oracle"}));
  EXPECT_EQ(total["rescued"], json({{"with", 2}, {"random", 1}, {"naive", 1}, {"oracle", 2}}));
  EXPECT_EQ(total["broken"],
            json({{"with", 1}, {"random", 0}, {"naive", 0}, {"oracle", 0}}));  // C#000
  // C#000 and C#001 have no method rows (lines of a config without them).
  EXPECT_EQ(total["missing"]["random"], json({{"without_stable", 1}, {"failures", 1}}));
  EXPECT_EQ(total["missing"]["oracle"], json({{"without_stable", 1}, {"failures", 1}}));
  EXPECT_EQ(total["rates"]["with"]["stable"], 3);
  EXPECT_EQ(total["rates"]["random"]["stable"], 2);
  EXPECT_EQ(total["rates"]["random"]["n"], 5);
  EXPECT_EQ(total["rates"]["ceiling"]["stable"], 4);
  EXPECT_EQ(total["rates"]["ceiling"]["n"], 7);
  const json& turned = total["by_category"]["turned_out"];
  EXPECT_EQ(turned["flagged"], 2);
  EXPECT_EQ(turned["rescuable"], json({{"1", 1}, {"2", 2}}));
  EXPECT_EQ(turned["rescued"], json({{"with", 2}, {"random", 1}, {"naive", 1}, {"oracle", 2}}));
  EXPECT_EQ(turned["lever_arm_m"]["n"], 2);
  EXPECT_NEAR(turned["lever_arm_m"]["median"].get<double>(), 0.07, kLeverTolerance);  // |.|
  EXPECT_EQ(turned["lever_arm_m"]["max_abs"], 0.08);
  EXPECT_EQ(total["by_category"]["slid_out"]["flagged"], 0);  // A#001: predicted stable
  EXPECT_TRUE(total["by_category"]["no_grasp_planned"]["lever_arm_m"]["median"].is_null());
}

TEST(Decomposition, PerClassAndPerObjectByHand) {
  const json d = Summary(HandMadeTrialRecords())["decomposition"];
  const json& box = d["per_class"]["box"];  // A#000, A#001, B#000, B#001
  EXPECT_EQ(box["trials"], 4);
  EXPECT_EQ(box["failures"], 3);
  EXPECT_EQ(box["flagged"], 2);
  EXPECT_EQ(box["rescuable"], json({{"1", 1}, {"2", 2}}));
  EXPECT_EQ(box["rescued"], json({{"with", 2}, {"random", 1}, {"naive", 1}, {"oracle", 2}}));
  const json& tools = d["per_class"]["flat_tool"];  // C#000 broken, C#001 missed
  EXPECT_EQ(tools["broken"]["with"], 1);
  EXPECT_EQ(tools["categories"]["missed"], 1);
  EXPECT_EQ(d["per_class"]["cylinder"]["trials"], 0);  // D's one trial is a sim fault
  EXPECT_EQ(d["per_class"]["unknown"]["categories"]["no_grasp_planned"], 1);
  EXPECT_EQ(d["per_class"]["unknown"]["rates"]["random"]["n"], 1);  // E#000 fails every row
  EXPECT_EQ(d["per_object"].size(), 5u);                            // A..E, D with no counted trial
  EXPECT_EQ(d["per_object"]["D"]["trials"], 0);
  EXPECT_EQ(d["per_object"]["B"]["rescued"]["with"], 2);
}

TEST(Decomposition, TotalsAddUpToTheRates) {
  ExpectIdentities(Summary(HandMadeTrialRecords()));
  // Only A#001 predicted stable. (A lower threshold than the one the fixture's branches ran with
  // would make lines the program never writes: an adapted trial predicted stable.)
  ExpectIdentities(Summary(HandMadeTrialRecords(), 0.85));
  // Without method rows and without ceilings.
  std::vector<PairedTrialRecord> bare = HandMadeTrialRecords();
  for (PairedTrialRecord& t : bare) {
    t.methods.clear();
    t.ceiling.reset();
  }
  const json summary = Summary(bare);
  ExpectIdentities(summary);
  const json& total = summary["decomposition"]["total"];
  EXPECT_EQ(summary["decomposition"]["ceiling_depth"], 0);
  EXPECT_EQ(total["rescued"], json({{"with", 2}}));  // the other rows are absent
  EXPECT_EQ(total["broken"], json({{"with", 1}}));
  EXPECT_EQ(total["missing"], json::object());
  EXPECT_FALSE(total["rates"].contains("random"));
  EXPECT_FALSE(total["rates"].contains("ceiling"));
  EXPECT_EQ(total["rescued"]["with"], 2);
  // And with nothing counted.
  const json empty = Summary({});
  ExpectIdentities(empty);
  EXPECT_TRUE(empty["decomposition"]["total"]["gate"]["recall"].is_null());
}

TEST(Decomposition, AFailureWithoutAnatomyIsUnknown) {
  std::vector<PairedTrialRecord> trials = HandMadeTrialRecords();
  trials[1].without_anatomy.reset();  // A#001, as a line written before the anatomy
  const json summary = Summary(trials);
  const json& total = summary["decomposition"]["total"];
  EXPECT_EQ(total["categories"]["unknown"], 1);
  EXPECT_EQ(total["categories"]["slid_out"], 0);
  ExpectIdentities(summary);
}

TEST(Decomposition, RejectsCeilingsOfTwoConfigs) {
  std::vector<PairedTrialRecord> trials = HandMadeTrialRecords();
  trials[1].ceiling->depth = 1;  // A#001; its tries are of length 2, but the reader is not here
  GRASP_EXPECT_THROW_MESSAGE(Summary(trials), InputError,
                             "trial 'B#000'.ceiling.depth: 2, but trial 'A#001' has 1");
  trials = HandMadeTrialRecords();
  trials[5].ceiling.reset();  // C#001 missed, and no ceiling
  GRASP_EXPECT_THROW_MESSAGE(Summary(trials), InputError,
                             "trial 'C#001': its branch without failed but it has no ceiling");
}

TEST(Decomposition, SummarizePrintsTheChainAndTheCategories) {
  const std::string text = FormatDecomposition(Summary(HandMadeTrialRecords()));
  EXPECT_NE(text.find("depth 2"), std::string::npos) << text;
  EXPECT_NE(text.find("rescuable@2"), std::string::npos) << text;
  // class, trials, failures, flagged, rescuable@1, @2, rescued and broken (with/random/naive/
  // oracle).
  EXPECT_NE(text.find("rescued/broken: with/random/naive/oracle;"), std::string::npos) << text;
  EXPECT_NE(text.find("box                    4        3       2           1           2"
                      "                 2/1/1/2                 0/0/0/0"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("total                  7        5       4           1           2"
                      "                 2/1/1/2                 1/0/0/0"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("recall 4/5 (80%), false alarms 1, precision 4/5 (80%)"), std::string::npos)
      << text;
  EXPECT_NE(text.find("turned_out"), std::string::npos) << text;
  EXPECT_NE(text.find("70/80 mm"), std::string::npos) << text;
  EXPECT_EQ(FormatDecomposition(json::object()), "");
}

}  // namespace decomposition_test
}  // namespace grasp::cli
