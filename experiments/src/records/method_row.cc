#include "records/method_row.h"

#include <set>

#include "grasp/common/error.h"

namespace grasp::cli {

MethodRow PaperRow() {
  return {.name = "with",
          .policy = RowPolicy::kEq5,
          .predictor = RowPredictor::kMethod,
          .replan_on_lost_contact = false,
          .vision = false,
          .regrasp = RegraspRule::kWrench};
}

const std::vector<MethodRow>& MethodRows() {
  static const std::vector<MethodRow> rows = {
      {.name = "random",
       .policy = RowPolicy::kRandom,
       .predictor = RowPredictor::kMethod,
       .replan_on_lost_contact = false,
       .vision = false,
       .regrasp = RegraspRule::kWrench},
      {.name = "naive",
       .policy = RowPolicy::kEq5,
       .predictor = RowPredictor::kNaive,
       .replan_on_lost_contact = false,
       .vision = false,
       .regrasp = RegraspRule::kWrench},
      {.name = "oracle",
       .policy = RowPolicy::kOracle,
       .predictor = RowPredictor::kMethod,
       .replan_on_lost_contact = false,
       .vision = false,
       .regrasp = RegraspRule::kWrench},
      {.name = "replan",
       .policy = RowPolicy::kNone,
       .predictor = RowPredictor::kMethod,
       .replan_on_lost_contact = true,
       .vision = false,
       .regrasp = RegraspRule::kWrench},
      {.name = "paper+replan",
       .policy = RowPolicy::kEq5,
       .predictor = RowPredictor::kMethod,
       .replan_on_lost_contact = true,
       .vision = false,
       .regrasp = RegraspRule::kWrench},
      {.name = "vision",
       .policy = RowPolicy::kEq5,
       .predictor = RowPredictor::kMethod,
       .replan_on_lost_contact = false,
       .vision = true,
       .regrasp = RegraspRule::kWrench},
      {.name = "vision+replan",
       .policy = RowPolicy::kEq5,
       .predictor = RowPredictor::kMethod,
       .replan_on_lost_contact = true,
       .vision = true,
       .regrasp = RegraspRule::kWrench},
      {.name = "vision_random",
       .policy = RowPolicy::kRandom,
       .predictor = RowPredictor::kMethod,
       .replan_on_lost_contact = false,
       .vision = true,
       .regrasp = RegraspRule::kWrench},
      {.name = "vision_random+replan",
       .policy = RowPolicy::kRandom,
       .predictor = RowPredictor::kMethod,
       .replan_on_lost_contact = true,
       .vision = true,
       .regrasp = RegraspRule::kWrench},
      {.name = "test_lift",
       .policy = RowPolicy::kTestLift,
       .predictor = RowPredictor::kMethod,
       .replan_on_lost_contact = false,
       .vision = false,
       .regrasp = RegraspRule::kWrench},
      {.name = "test_lift_halfway",
       .policy = RowPolicy::kTestLift,
       .predictor = RowPredictor::kMethod,
       .replan_on_lost_contact = false,
       .vision = false,
       .regrasp = RegraspRule::kHalfway},
      {.name = "test_lift_random",
       .policy = RowPolicy::kTestLift,
       .predictor = RowPredictor::kMethod,
       .replan_on_lost_contact = false,
       .vision = false,
       .regrasp = RegraspRule::kRandom},
  };
  return rows;
}

std::string RandomRowOf(const std::string& name) {
  if (name == "random" || name.starts_with("vision_random") || name == "test_lift_random")
    return "";
  if (name.starts_with("test_lift")) return "test_lift_random";
  if (name.starts_with("vision")) return "vision_random" + name.substr(6);
  return "random";
}

std::optional<MethodRow> FindMethodRow(const std::string& name) {
  for (const MethodRow& row : MethodRows()) {
    if (row.name == name) return row;
  }
  return std::nullopt;
}

std::vector<MethodRow> MethodRowsOf(const std::vector<std::string>& names,
                                    const std::string& where) {
  std::vector<MethodRow> rows;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string field = where + "[" + std::to_string(i) + "] = '" + names[i] + "': ";
    if (names[i] == PaperRow().name) {
      throw InputError(field + "the paper's row always runs (the line's \"with\"): do not list it");
    }
    const std::optional<MethodRow> row = FindMethodRow(names[i]);
    if (!row) {
      std::string known;
      for (const MethodRow& r : MethodRows()) known += (known.empty() ? "" : ", ") + r.name;
      throw InputError(field + "unknown method row (known: " + known + ")");
    }
    if (!seen.insert(names[i]).second) throw InputError(field + "listed twice");
    rows.push_back(*row);
  }
  return rows;
}

std::vector<std::string> NamesOf(const std::vector<MethodRow>& rows) {
  std::vector<std::string> names;
  for (const MethodRow& row : rows) names.push_back(row.name);
  return names;
}

}  // namespace grasp::cli
