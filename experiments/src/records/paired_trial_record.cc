#include "records/paired_trial_record.h"

#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "grasp/common/error.h"
#include "records/json_field.h"
#include "records/method_row.h"
#include "records/stage_line.h"

namespace grasp::cli {
namespace {

using nlohmann::json;

constexpr BranchOutcome kAllOutcomes[] = {BranchOutcome::kStable,    BranchOutcome::kSlipped,
                                          BranchOutcome::kDropped,   BranchOutcome::kNoContact,
                                          BranchOutcome::kSimFault,  BranchOutcome::kNoGraspPlanned,
                                          BranchOutcome::kNoneStable};

// A branch's outcome; kNoneStable is the oracle's alone, so it is accepted only when `oracle`
// is set (and then only it and kStable are).
BranchOutcome ReadOutcome(const JsonField& f, bool oracle = false) {
  const std::string name = f.String();
  for (const BranchOutcome o : kAllOutcomes) {
    if (ToString(o) != name) continue;
    const bool oracle_word = o == BranchOutcome::kStable || o == BranchOutcome::kNoneStable;
    if (oracle ? !oracle_word : o == BranchOutcome::kNoneStable) break;
    return o;
  }
  f.Fail("unknown outcome '" + name + "'");
}

json StepJson(const StepRecord& s) {
  return {{"a", s.a},
          {"b1", std::isnan(s.b1) ? json(nullptr) : json(s.b1)},
          {"b2", s.b2},
          {"action", s.action},
          {"predicted_p", s.predicted_p}};
}

// A step; `predicts`: whether the chooser predicts b1 (every one but the random row's, whose b1
// is null).
StepRecord ReadStep(const JsonField& f, bool predicts = true) {
  f.OnlyKeys({"a", "b1", "b2", "action", "predicted_p"});
  StepRecord s;
  s.a = f.At("a").Probability();
  if (predicts) {
    s.b1 = f.At("b1").Probability();
  } else if (!f.At("b1").IsNull()) {
    f.At("b1").Fail("must be null: this row's chooser predicts nothing");
  } else {
    s.b1 = std::numeric_limits<double>::quiet_NaN();
  }
  s.b2 = f.At("b2").Probability();
  s.action = f.At("action").String();
  for (const JsonField& p : f.At("predicted_p").Items()) s.predicted_p.push_back(p.Probability());
  return s;
}

json CheckJson(const PredictionCheckRecord& c) {
  return {{"rmse_taxels", c.rmse_taxels},
          {"log_likelihood_per_feature", c.log_likelihood_per_feature},
          {"p_predicted", c.p_predicted},
          {"p_at_mean", c.p_at_mean},
          {"p_truth", c.p_truth}};
}

PredictionCheckRecord ReadCheck(const JsonField& f) {
  f.OnlyKeys({"rmse_taxels", "log_likelihood_per_feature", "p_predicted", "p_at_mean", "p_truth"});
  return {f.At("rmse_taxels").NumberOrNaN(), f.At("log_likelihood_per_feature").NumberOrNaN(),
          f.At("p_predicted").NumberOrNaN(), f.At("p_at_mean").NumberOrNaN(),
          f.At("p_truth").NumberOrNaN()};
}

constexpr double kDegPerRad = 180.0 / M_PI;

json VectorJson(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

Eigen::Vector3d ReadVector(const JsonField& f) {
  const std::vector<JsonField> items = f.Items();
  if (items.size() != 3) f.Fail("must hold 3 numbers");
  return {items[0].Number(), items[1].Number(), items[2].Number()};
}

sim::FailureCategory ReadCategory(const JsonField& f) {
  const std::string name = f.String();
  const std::optional<sim::FailureCategory> category = sim::FailureCategoryFromString(name);
  if (!category) f.Fail("unknown failure category '" + name + "'");
  return *category;
}

json AnatomyJson(const AnatomyRecord& a) {
  return {{"category", sim::ToString(a.category)},
          {"failed_in", a.failed_in},
          {"rotation_deg", a.rotation_deg},
          {"rotation_axis_H", VectorJson(a.rotation_axis_H)},
          {"com_translation_H_m", VectorJson(a.com_translation_H_m)},
          {"turn_share", a.turn_share},
          {"com_from_grasp_H_m", VectorJson(a.com_from_grasp_H_m)},
          {"lever_arm_m", a.lever_arm_m},
          {"pushed_m", a.pushed_m},
          {"pushed_deg", a.pushed_deg},
          {"touching_links", a.touching_links},
          {"pad_sums", a.pad_sums}};
}

AnatomyRecord ReadAnatomy(const JsonField& f) {
  f.OnlyKeys({"category", "failed_in", "rotation_deg", "rotation_axis_H", "com_translation_H_m",
              "turn_share", "com_from_grasp_H_m", "lever_arm_m", "pushed_m", "pushed_deg",
              "touching_links", "pad_sums"});
  AnatomyRecord a;
  a.category = ReadCategory(f.At("category"));
  a.failed_in = f.At("failed_in").String();
  if (a.failed_in != "closing" && a.failed_in != "lift" && a.failed_in != "hold" &&
      a.failed_in != "shake") {
    f.At("failed_in").Fail("must be closing, lift, hold or shake, got '" + a.failed_in + "'");
  }
  a.rotation_deg = f.At("rotation_deg").Number();
  a.rotation_axis_H = ReadVector(f.At("rotation_axis_H"));
  a.com_translation_H_m = ReadVector(f.At("com_translation_H_m"));
  a.turn_share = f.At("turn_share").Number();
  a.com_from_grasp_H_m = ReadVector(f.At("com_from_grasp_H_m"));
  a.lever_arm_m = f.At("lever_arm_m").Number();
  a.pushed_m = f.At("pushed_m").Number();
  a.pushed_deg = f.At("pushed_deg").Number();
  for (const JsonField& link : f.At("touching_links").Items())
    a.touching_links.push_back(link.String());
  for (const JsonField& sum : f.At("pad_sums").Items()) a.pad_sums.push_back(sum.Number());
  return a;
}

// Adds "anatomy" to `j` when there is one.
void AddAnatomy(const std::optional<AnatomyRecord>& a, json& j) {
  if (a) j["anatomy"] = AnatomyJson(*a);
}
// The anatomy of a lift that ended in `outcome`: the program writes one only when the lift did not
// hold, so never on a stable outcome nor with the category "held".
std::optional<AnatomyRecord> ReadAnatomyIfAny(const JsonField& f, BranchOutcome outcome) {
  if (!f.Has("anatomy")) return std::nullopt;
  const JsonField anatomy = f.At("anatomy");
  if (outcome == BranchOutcome::kStable) anatomy.Fail("only a lift that did not hold has one");
  AnatomyRecord a = ReadAnatomy(anatomy);
  if (a.category == sim::FailureCategory::kHeld) {
    const std::string name = ToString(outcome);
    anatomy.At("category").Fail("'held' names no failure, but the outcome is " + name);
  }
  return a;
}

json CeilingJson(const CeilingRecord& c) {
  json tries = json::array();
  for (const CeilingTryRecord& t : c.tries) {
    tries.push_back({{"actions", t.actions},
                     {"outcome", ToString(t.outcome)},
                     {"category", sim::ToString(t.category)}});
  }
  return {{"outcome", ToString(c.outcome)},
          {"depth", c.depth},
          {"rescued_at", c.rescued_at ? json(*c.rescued_at) : json(nullptr)},
          {"tries", std::move(tries)}};
}

CeilingRecord ReadCeiling(const JsonField& f) {
  f.OnlyKeys({"outcome", "depth", "rescued_at", "tries"});
  CeilingRecord c;
  c.outcome = ReadOutcome(f.At("outcome"), /*oracle=*/true);
  c.depth = static_cast<int>(f.At("depth").Integer(1, 8));
  if (!f.At("rescued_at").IsNull())
    c.rescued_at = static_cast<int>(f.At("rescued_at").Integer(1, c.depth));
  for (const JsonField& t : f.At("tries").Items()) {
    t.OnlyKeys({"actions", "outcome", "category"});
    CeilingTryRecord r;
    for (const JsonField& a : t.At("actions").Items()) r.actions.push_back(a.String());
    if (r.actions.empty() || static_cast<int>(r.actions.size()) > c.depth)
      t.At("actions").Fail("must name 1 to depth actions");
    r.outcome = ReadOutcome(t.At("outcome"));
    r.category = ReadCategory(t.At("category"));
    c.tries.push_back(std::move(r));
  }
  if ((c.outcome == BranchOutcome::kStable) != c.rescued_at.has_value())
    f.At("rescued_at").Fail("must be set exactly when the outcome is stable");
  // rescued_at is the length of the shortest try that lifted stable.
  std::optional<int> shortest;
  for (const CeilingTryRecord& t : c.tries) {
    const int length = static_cast<int>(t.actions.size());
    if (t.outcome == BranchOutcome::kStable && (!shortest || length < *shortest)) shortest = length;
  }
  if (shortest != c.rescued_at) {
    const std::string length = shortest ? std::to_string(*shortest) : std::string("none");
    f.At("rescued_at").Fail("must be the length of the shortest stable try (" + length + ")");
  }
  return c;
}

json BranchJson(const AdaptedBranchRecord& b) {
  json steps = json::array();
  for (const StepRecord& s : b.iterations) steps.push_back(StepJson(s));
  json j = {{"outcome", ToString(b.outcome)},
            {"iterations", std::move(steps)},
            {"final_p", b.final_p},
            {"stop", b.stop ? ToString(*b.stop) : ToString(BranchOutcome::kNoGraspPlanned)}};
  if (b.replay_identical) j["replay_identical"] = *b.replay_identical;
  if (b.prediction_checks) {
    json checks = json::array();
    for (const auto& by_name : *b.prediction_checks) {
      json check = json::object();
      for (const auto& [name, c] : by_name) check[name] = CheckJson(c);
      checks.push_back(std::move(check));
    }
    j["prediction_checks"] = std::move(checks);
  }
  AddAnatomy(b.anatomy, j);
  return j;
}

AdaptedBranchRecord ReadBranch(const JsonField& f) {
  f.OnlyKeys({"outcome", "iterations", "final_p", "stop", "replay_identical", "prediction_checks",
              "anatomy"});
  AdaptedBranchRecord b;
  b.outcome = ReadOutcome(f.At("outcome"));
  for (const JsonField& step : f.At("iterations").Items()) b.iterations.push_back(ReadStep(step));
  b.final_p = f.At("final_p").Probability();
  const JsonField stop = f.At("stop");
  const std::string stop_name = stop.String();
  if (stop_name != ToString(BranchOutcome::kNoGraspPlanned)) {
    try {
      b.stop = AdaptionStopFromString(stop_name);
    } catch (const InputError&) {
      stop.Fail("unknown stop reason '" + stop_name + "'");
    }
  }
  if (f.Has("replay_identical")) b.replay_identical = f.At("replay_identical").Bool();
  if (f.Has("prediction_checks")) {
    b.prediction_checks.emplace();
    for (const JsonField& check : f.At("prediction_checks").Items()) {
      std::map<std::string, PredictionCheckRecord> by_name;
      for (const auto& [name, c] : check.Members()) by_name[name] = ReadCheck(c);
      b.prediction_checks->push_back(std::move(by_name));
    }
  }
  b.anatomy = ReadAnatomyIfAny(f, b.outcome);
  return b;
}

json StepsJson(const std::vector<StepRecord>& steps) {
  json out = json::array();
  for (const StepRecord& s : steps) out.push_back(StepJson(s));
  return out;
}

std::vector<StepRecord> ReadSteps(const JsonField& f, bool predicts) {
  std::vector<StepRecord> steps;
  for (const JsonField& step : f.Items()) steps.push_back(ReadStep(step, predicts));
  return steps;
}

std::optional<AdaptionStop> ReadStop(const JsonField& f) {
  const std::string name = f.String();
  try {
    return AdaptionStopFromString(name);
  } catch (const InputError&) {
    f.Fail("unknown stop reason '" + name + "'");
  }
}

sim::ClosingStatus ReadClosingStatus(const JsonField& f) {
  const std::string name = f.String();
  for (const sim::ClosingStatus c : {sim::ClosingStatus::kTouching, sim::ClosingStatus::kNoContact,
                                     sim::ClosingStatus::kSimFault}) {
    if (sim::ToString(c) == name) return c;
  }
  f.Fail("unknown closing status '" + name + "'");
}

json ReplanJson(const ReplanRecord& r) {
  json j = json::object();
  AddPlanStatus(r.plan, j);
  j["prototype"] = r.prototype;
  if (r.closing) {
    j["closing"] = sim::ToString(*r.closing);
    j["pad_sums"] = r.pad_sums;
  }
  j["pad_contact"] = r.pad_contact;
  if (r.p) j["p"] = *r.p;
  if (r.stop) {
    j["iterations"] = StepsJson(r.iterations);
    j["stop"] = ToString(*r.stop);
  }
  return j;
}

ReplanRecord ReadReplan(const JsonField& f, const MethodRow& row) {
  f.OnlyKeys({"plan_status", "plan_diagnostics", "prototype", "closing", "pad_contact", "pad_sums",
              "p", "iterations", "stop"});
  ReplanRecord r;
  r.plan = ReadPlanStatus(f);
  r.prototype = static_cast<int>(f.At("prototype").Integer(-1, 1LL << 31));
  r.pad_contact = f.At("pad_contact").Bool();
  const bool planned = r.plan.status == GraspPlanStatus::kOk;
  if (planned) {
    r.closing = ReadClosingStatus(f.At("closing"));
    for (const JsonField& sum : f.At("pad_sums").Items()) r.pad_sums.push_back(sum.Number());
  } else if (f.Has("closing") || f.Has("pad_sums") || r.pad_contact || r.prototype != -1) {
    f.Fail("a re-plan without a plan grasps nothing (prototype -1, no closing, no pad_sums)");
  }
  // A closing that faulted ends the row: no estimate, no loop.
  const bool grasped = planned && r.closing != sim::ClosingStatus::kSimFault;
  const bool looped = grasped && row.has_loop();
  if (grasped && row.reads_estimate()) r.p = f.At("p").Probability();
  if (looped) {
    r.iterations = ReadSteps(f.At("iterations"), row.policy != RowPolicy::kRandom);
    r.stop = ReadStop(f.At("stop"));
  }
  if ((!r.p && f.Has("p")) || (!looped && (f.Has("iterations") || f.Has("stop")))) {
    f.Fail("has fields the row '" + row.name + "' does not write here");
  }
  return r;
}

json MethodRowJson(const MethodRowRecord& m) {
  json j = {{"outcome", ToString(m.outcome)}};
  if (m.initial_p) j["initial_p"] = *m.initial_p;
  if (m.stop) {
    j["iterations"] = StepsJson(m.iterations);
    j["final_p"] = m.final_p.value_or(0.0);
    j["stop"] = ToString(*m.stop);
  }
  if (m.tried) {
    json tried = json::object();
    for (const auto& [name, outcome] : *m.tried) tried[name] = ToString(outcome);
    j["tried"] = std::move(tried);
  }
  if (m.replans) {
    json replans = json::array();
    for (const ReplanRecord& r : *m.replans) replans.push_back(ReplanJson(r));
    j["replans"] = std::move(replans);
  }
  if (m.test_lifts) {
    json lifts = json::array();
    for (const TestLiftRecord& t : *m.test_lifts) lifts.push_back(TestLiftJson(t));
    j["test_lifts"] = std::move(lifts);
  }
  AddAnatomy(m.anatomy, j);
  return j;
}

// Which fields a row of `row`'s policy writes (MethodRowRecord): on a trial without a plan only
// its outcome (no_grasp_planned); a re-planning row whose re-plan found no grasp ends with that
// outcome too, and writes its fields.
MethodRowRecord ReadMethodRow(const JsonField& f, const MethodRow& row) {
  f.OnlyKeys({"outcome", "initial_p", "iterations", "final_p", "stop", "tried", "replans",
              "test_lifts", "anatomy"});
  MethodRowRecord m;
  const bool tried = f.Has("tried");
  if (tried && row.policy != RowPolicy::kOracle) f.At("tried").Fail("only the oracle tries");
  m.outcome = ReadOutcome(f.At("outcome"), /*oracle=*/tried);
  m.anatomy = ReadAnatomyIfAny(f, m.outcome);
  if (tried && m.anatomy) f.At("anatomy").Fail("the oracle's tries have no one anatomy");
  const bool no_plan = m.outcome == BranchOutcome::kNoGraspPlanned &&
                       !(row.replan_on_lost_contact && f.Has("replans"));
  const std::set<std::string> written =
      no_plan          ? std::set<std::string>{"outcome"}
      : row.has_loop() ? std::set<std::string>{"outcome", "initial_p", "iterations", "final_p",
                                               "stop",    "replans",   "anatomy"}
      : row.policy == RowPolicy::kOracle
          ? std::set<std::string>{"outcome", "initial_p", "tried", "anatomy"}
      : row.policy == RowPolicy::kTestLift
          ? std::set<std::string>{"outcome", "test_lifts", "anatomy"}
          : std::set<std::string>{"outcome", "replans", "anatomy"};
  f.OnlyKeys(written);
  if (no_plan) return m;
  if (row.reads_estimate()) m.initial_p = f.At("initial_p").Probability();
  if (row.has_loop()) {
    m.iterations = ReadSteps(f.At("iterations"), row.policy != RowPolicy::kRandom);
    m.final_p = f.At("final_p").Probability();
    m.stop = ReadStop(f.At("stop"));
  }
  if (tried) {
    m.tried.emplace();
    for (const auto& [name, outcome] : f.At("tried").Members()) {
      (*m.tried)[name] = ReadOutcome(outcome);
    }
  }
  if (row.replan_on_lost_contact) {
    m.replans.emplace();
    for (const JsonField& r : f.At("replans").Items()) m.replans->push_back(ReadReplan(r, row));
  } else if (f.Has("replans")) {
    f.At("replans").Fail("the row '" + row.name + "' does not re-plan");
  }
  if (row.policy == RowPolicy::kTestLift) {
    m.test_lifts.emplace();
    for (const JsonField& t : f.At("test_lifts").Items()) m.test_lifts->push_back(ReadTestLift(t));
  }
  return m;
}

std::map<std::string, MethodRowRecord> ReadMethodRows(const JsonField& f) {
  std::map<std::string, MethodRowRecord> rows;
  for (const auto& [name, value] : f.Members()) {
    const std::optional<MethodRow> row = FindMethodRow(name);
    if (!row) f.Fail("unknown method row '" + name + "'");
    rows[name] = ReadMethodRow(value, *row);
  }
  if (rows.empty()) f.Fail("a line without method rows has no \"methods\"");
  return rows;
}

void ReadPlanned(const JsonField& line, PairedTrialRecord& r) {
  const JsonField plan = line.At("plan");
  plan.OnlyKeys({"score", "X_WH", "opening_m", "grasp_type", "wrist_travel_m"});
  r.plan = PlanRecord{plan.At("score").Number(), ReadPose(plan.At("X_WH")),
                      plan.At("opening_m").Number(), ReadGraspType(plan.At("grasp_type")),
                      plan.At("wrist_travel_m").Number()};
  const JsonField initial = line.At("initial");
  initial.OnlyKeys({"p", "closed", "pad_sums", "touching_links"});
  r.initial.pad_sums.emplace();
  for (const JsonField& sum : initial.At("pad_sums").Items())
    r.initial.pad_sums->push_back(sum.Number());
  for (const JsonField& link : initial.At("touching_links").Items())
    r.initial.touching_links.push_back(link.String());
}

void ReadUnplanned(const JsonField& line, PairedTrialRecord& r) {
  r.plan_status = ReadPlanStatus(line);
  if (r.plan_status->status == GraspPlanStatus::kOk) {
    line.At("plan_status").Fail("a line without a plan must say why, got 'ok'");
  }
  line.At("initial").OnlyKeys({"p", "closed"});
}

}  // namespace

std::string ToString(BranchOutcome outcome) {
  switch (outcome) {
    case BranchOutcome::kStable: return sim::ToString(sim::GraspStatus::kStable);
    case BranchOutcome::kSlipped: return sim::ToString(sim::GraspStatus::kSlipped);
    case BranchOutcome::kDropped: return sim::ToString(sim::GraspStatus::kDropped);
    case BranchOutcome::kNoContact: return sim::ToString(sim::GraspStatus::kNoContact);
    case BranchOutcome::kSimFault: return sim::ToString(sim::GraspStatus::kSimFault);
    case BranchOutcome::kNoGraspPlanned: return "no_grasp_planned";
    case BranchOutcome::kNoneStable: return "unstable";
  }
  GRASP_DEMAND(false, "unknown BranchOutcome");
}

BranchOutcome BranchOutcomeFromString(const std::string& name) {
  for (const BranchOutcome o : kAllOutcomes) {
    if (ToString(o) == name) return o;
  }
  throw InputError("unknown branch outcome '" + name + "'");
}

BranchOutcome ToBranchOutcome(sim::GraspStatus status) {
  switch (status) {
    case sim::GraspStatus::kStable: return BranchOutcome::kStable;
    case sim::GraspStatus::kSlipped: return BranchOutcome::kSlipped;
    case sim::GraspStatus::kDropped: return BranchOutcome::kDropped;
    case sim::GraspStatus::kNoContact: return BranchOutcome::kNoContact;
    case sim::GraspStatus::kSimFault: return BranchOutcome::kSimFault;
  }
  GRASP_DEMAND(false, "unknown sim::GraspStatus");
}

AnatomyRecord AnatomyRecord::Of(const sim::FailureAnatomy& a, const sim::HandDescription& hand) {
  AnatomyRecord r;
  r.category = a.category;
  r.failed_in = a.failed_in;
  r.rotation_deg = a.rotation_rad * kDegPerRad;
  r.rotation_axis_H = a.rotation_axis_H;
  r.com_translation_H_m = a.com_translation_H_m;
  r.turn_share = a.turn_share;
  r.com_from_grasp_H_m = a.com_from_grasp_H_m;
  r.lever_arm_m = a.lever_arm_m;
  r.pushed_m = a.pushed_m;
  r.pushed_deg = a.pushed_rad * kDegPerRad;
  for (int link : a.pressing_links) r.touching_links.push_back(hand.links.at(link).name);
  r.pad_sums = a.pad_sums;
  return r;
}

PlanStatusRecord PlanStatusRecord::Of(const GraspPlan& plan) {
  return {plan.status, plan.num_candidates, plan.num_object_points, plan.score};
}

PlanStatusRecord ReadPlanStatus(const JsonField& line) {
  const std::string status = line.At("plan_status").String();
  PlanStatusRecord plan;
  bool known = false;
  for (const GraspPlanStatus s :
       {GraspPlanStatus::kOk, GraspPlanStatus::kEmptyCloud, GraspPlanStatus::kNoCandidate}) {
    if (ToString(s) == status) {
      plan.status = s;
      known = true;
    }
  }
  if (!known) line.At("plan_status").Fail("unknown plan status '" + status + "'");
  const JsonField d = line.At("plan_diagnostics");
  d.OnlyKeys({"candidates", "object_points", "score"});
  plan.candidates = static_cast<int>(d.At("candidates").Integer(0, 1LL << 31));
  plan.object_points = static_cast<int>(d.At("object_points").Integer(0, 1LL << 31));
  plan.score = d.At("score").Number();
  return plan;
}

void AddPlanStatus(const PlanStatusRecord& plan, nlohmann::json& line) {
  line["plan_status"] = std::string(ToString(plan.status));
  line["plan_diagnostics"] = {{"candidates", plan.candidates},
                              {"object_points", plan.object_points},
                              {"score", plan.score}};
}

void to_json(nlohmann::json& j, const PairedTrialRecord& r) {
  j = nlohmann::json::object();
  WriteLineHeader({r.key, r.object, r.seed_index, r.seed, r.status, r.config_hash}, j);
  j["prototype"] = r.prototype;
  if (r.plan) {
    j["plan"] = {{"score", r.plan->score},
                 {"X_WH", PoseRecordJson(r.plan->X_WA)},
                 {"opening_m", r.plan->opening_m},
                 {"grasp_type", ToString(r.plan->grasp_type)},
                 {"wrist_travel_m", r.plan->wrist_travel_m}};
  }
  if (r.plan_status) AddPlanStatus(*r.plan_status, j);
  j["initial"] = {{"p", r.initial.p}, {"closed", r.initial.closed}};
  if (r.initial.pad_sums) {
    j["initial"]["pad_sums"] = *r.initial.pad_sums;
    j["initial"]["touching_links"] = r.initial.touching_links;
  }
  j["without"] = {{"outcome", ToString(r.without)}};
  AddAnatomy(r.without_anatomy, j["without"]);
  j["with"] = BranchJson(r.with);
  if (!r.methods.empty()) {
    json methods = json::object();
    for (const auto& [name, row] : r.methods) methods[name] = MethodRowJson(row);
    j["methods"] = std::move(methods);
  }
  if (r.ceiling) j["ceiling"] = CeilingJson(*r.ceiling);
}

void from_json(const nlohmann::json& j, PairedTrialRecord& r) {
  if (!j.is_object() || !j.contains("key") || !j.at("key").is_string()) {
    throw InputError("a trial line has no string \"key\": " + j.dump().substr(0, 80));
  }
  r.key = j.at("key").get<std::string>();
  const JsonField line(j, "trial '" + r.key + "'");
  r.status = line.At("status").String();
  if (line.Has("object")) r.object = line.At("object").String();
  if (r.status != "ok") return;  // an excluded line: nothing else is read
  if (line.Has("baselines")) {
    line.At("baselines")
        .Fail(
            "a line of the format before the method rows (issue 28: \"methods\" replaced "
            "\"baselines\"); rerun its test stage, or summarize it with a grasp built before");
  }
  line.OnlyKeys({"key", "object", "seed_index", "seed", "status", "config_hash", "timing",
                 "prototype", "plan", "plan_status", "plan_diagnostics", "initial", "without",
                 "with", "methods", "ceiling"});
  r.object = line.At("object").String();
  r.seed_index = static_cast<int>(line.At("seed_index").Integer(0, 1LL << 31));
  r.seed = line.At("seed").Unsigned();
  if (line.Has("config_hash")) r.config_hash = line.At("config_hash").String();
  r.prototype = static_cast<int>(line.At("prototype").Integer(-1, 1LL << 31));
  if (line.Has("plan")) {
    ReadPlanned(line, r);
  } else {
    ReadUnplanned(line, r);
  }
  const JsonField initial = line.At("initial");
  r.initial.p = initial.At("p").Probability();
  r.initial.closed = initial.At("closed").Bool();
  const JsonField without = line.At("without");
  without.OnlyKeys({"outcome", "anatomy"});
  r.without = ReadOutcome(without.At("outcome"));
  r.without_anatomy = ReadAnatomyIfAny(without, r.without);
  r.with = ReadBranch(line.At("with"));
  if (line.Has("methods")) r.methods = ReadMethodRows(line.At("methods"));
  if (line.Has("ceiling")) {
    if (r.without == BranchOutcome::kStable)
      line.At("ceiling").Fail("only a trial whose branch without failed has one");
    r.ceiling = ReadCeiling(line.At("ceiling"));
  }
}

std::vector<PairedTrialRecord> ParsePairedTrialRecords(const std::vector<nlohmann::json>& lines) {
  std::vector<PairedTrialRecord> records;
  records.reserve(lines.size());
  for (const nlohmann::json& line : lines) records.push_back(line.get<PairedTrialRecord>());
  return records;
}

}  // namespace grasp::cli
