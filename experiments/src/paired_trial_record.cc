#include "paired_trial_record.h"

#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "grasp/common/error.h"

namespace grasp::cli {
namespace {

using nlohmann::json;

constexpr BranchOutcome kAllOutcomes[] = {BranchOutcome::kStable,    BranchOutcome::kSlipped,
                                          BranchOutcome::kDropped,   BranchOutcome::kNoContact,
                                          BranchOutcome::kSimFault,  BranchOutcome::kNoGraspPlanned,
                                          BranchOutcome::kNoneStable};

// A JSON value at a path of one trial's line, read with errors "trial '<key>'<path>: ...".
class Field {
 public:
  Field(const json& value, std::string where) : value_(value), where_(std::move(where)) {}

  [[noreturn]] void Fail(const std::string& problem) const {
    throw InputError(where_ + ": " + problem);
  }
  bool Has(const std::string& name) const { return value_.is_object() && value_.contains(name); }
  // The member `name` of an object.
  Field At(const std::string& name) const {
    if (!value_.is_object()) Fail("must be an object, got " + value_.dump());
    if (!value_.contains(name)) Fail("missing field '" + name + "'");
    return Field(value_.at(name), where_ + "." + name);
  }
  // The elements of an array.
  std::vector<Field> Items() const {
    if (!value_.is_array()) Fail("must be an array, got " + value_.dump());
    std::vector<Field> items;
    for (std::size_t i = 0; i < value_.size(); ++i) {
      items.emplace_back(value_[i], where_ + "[" + std::to_string(i) + "]");
    }
    return items;
  }
  // Every member of an object, by name.
  std::vector<std::pair<std::string, Field>> Members() const {
    if (!value_.is_object()) Fail("must be an object, got " + value_.dump());
    std::vector<std::pair<std::string, Field>> members;
    for (const auto& [name, value] : value_.items()) {
      members.emplace_back(name, Field(value, where_ + "." + name));
    }
    return members;
  }
  // Only the keys in `known` (and "timing" where `timing` is true) may stand in the object.
  void OnlyKeys(const std::set<std::string>& known) const {
    for (const auto& [name, value] : value_.items()) {
      if (known.count(name) == 0) Fail("unknown field '" + name + "'");
    }
  }
  std::string String() const {
    if (!value_.is_string()) Fail("must be a string, got " + value_.dump());
    return value_.get<std::string>();
  }
  bool Bool() const {
    if (!value_.is_boolean()) Fail("must be true or false, got " + value_.dump());
    return value_.get<bool>();
  }
  long long Integer(long long lo, long long hi) const {
    if (!value_.is_number_integer() || value_.get<long long>() < lo ||
        value_.get<long long>() > hi) {
      Fail("must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
           value_.dump());
    }
    return value_.get<long long>();
  }
  std::uint64_t Unsigned() const {
    if (!value_.is_number_unsigned()) Fail("must be an unsigned integer, got " + value_.dump());
    return value_.get<std::uint64_t>();
  }
  double Number() const {
    if (!value_.is_number()) Fail("must be a number, got " + value_.dump());
    return value_.get<double>();
  }
  // A number, or null for a value that was not finite when it was written.
  double NumberOrNaN() const {
    return value_.is_null() ? std::numeric_limits<double>::quiet_NaN() : Number();
  }
  double Probability() const {
    if (!value_.is_number() || !(value_.get<double>() >= 0.0 && value_.get<double>() <= 1.0)) {
      Fail("must be a probability in [0, 1], got " + value_.dump());
    }
    return value_.get<double>();
  }
  // A branch's outcome; kNoneStable is the oracle's alone, so it is accepted only when
  // `oracle` is set (and then only it and kStable are).
  BranchOutcome Outcome(bool oracle = false) const {
    const std::string name = String();
    for (const BranchOutcome o : kAllOutcomes) {
      if (ToString(o) != name) continue;
      const bool oracle_word = o == BranchOutcome::kStable || o == BranchOutcome::kNoneStable;
      if (oracle ? !oracle_word : o == BranchOutcome::kNoneStable) break;
      return o;
    }
    Fail("unknown outcome '" + name + "'");
  }

 private:
  const json& value_;
  std::string where_;
};

json PoseRecordJson(const PoseRecord& pose) {
  return {{"p", {pose.p.x(), pose.p.y(), pose.p.z()}},
          {"q", {pose.q.w(), pose.q.x(), pose.q.y(), pose.q.z()}}};
}

PoseRecord ReadPose(const Field& f) {
  f.OnlyKeys({"p", "q"});
  std::vector<double> p, q;
  for (const Field& v : f.At("p").Items()) p.push_back(v.Number());
  for (const Field& v : f.At("q").Items()) q.push_back(v.Number());
  if (p.size() != 3 || q.size() != 4) f.Fail("must be {\"p\": [x, y, z], \"q\": [w, x, y, z]}");
  PoseRecord pose;
  pose.p = Eigen::Vector3d(p[0], p[1], p[2]);
  pose.q = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  return pose;
}

json StepJson(const StepRecord& s) {
  return {
      {"a", s.a}, {"b1", s.b1}, {"b2", s.b2}, {"action", s.action}, {"predicted_p", s.predicted_p}};
}

StepRecord ReadStep(const Field& f) {
  f.OnlyKeys({"a", "b1", "b2", "action", "predicted_p"});
  StepRecord s;
  s.a = f.At("a").Probability();
  s.b1 = f.At("b1").Probability();
  s.b2 = f.At("b2").Probability();
  s.action = f.At("action").String();
  for (const Field& p : f.At("predicted_p").Items()) s.predicted_p.push_back(p.Probability());
  return s;
}

json CheckJson(const PredictionCheckRecord& c) {
  return {{"rmse_taxels", c.rmse_taxels},
          {"log_likelihood_per_feature", c.log_likelihood_per_feature},
          {"p_predicted", c.p_predicted},
          {"p_at_mean", c.p_at_mean},
          {"p_truth", c.p_truth}};
}

PredictionCheckRecord ReadCheck(const Field& f) {
  f.OnlyKeys({"rmse_taxels", "log_likelihood_per_feature", "p_predicted", "p_at_mean", "p_truth"});
  return {f.At("rmse_taxels").NumberOrNaN(), f.At("log_likelihood_per_feature").NumberOrNaN(),
          f.At("p_predicted").NumberOrNaN(), f.At("p_at_mean").NumberOrNaN(),
          f.At("p_truth").NumberOrNaN()};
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
  return j;
}

AdaptedBranchRecord ReadBranch(const Field& f) {
  f.OnlyKeys({"outcome", "iterations", "final_p", "stop", "replay_identical", "prediction_checks"});
  AdaptedBranchRecord b;
  b.outcome = f.At("outcome").Outcome();
  for (const Field& step : f.At("iterations").Items()) b.iterations.push_back(ReadStep(step));
  b.final_p = f.At("final_p").Probability();
  const Field stop = f.At("stop");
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
    for (const Field& check : f.At("prediction_checks").Items()) {
      std::map<std::string, PredictionCheckRecord> by_name;
      for (const auto& [name, c] : check.Members()) by_name[name] = ReadCheck(c);
      b.prediction_checks->push_back(std::move(by_name));
    }
  }
  return b;
}

json BaselinesJson(const BaselinesRecord& b) {
  json tried = json::object();
  for (const auto& [name, outcome] : b.oracle.tried) tried[name] = ToString(outcome);
  return {{"random",
           {{"outcome", ToString(b.random.outcome)},
            {"num_iterations", b.random.num_iterations},
            {"final_p", b.random.final_p}}},
          {"naive", BranchJson(b.naive)},
          {"oracle", {{"outcome", ToString(b.oracle.outcome)}, {"tried", std::move(tried)}}}};
}

BaselinesRecord ReadBaselines(const Field& f) {
  f.OnlyKeys({"random", "naive", "oracle"});
  BaselinesRecord b;
  const Field random = f.At("random");
  random.OnlyKeys({"outcome", "num_iterations", "final_p"});
  b.random.outcome = random.At("outcome").Outcome();
  b.random.num_iterations =
      static_cast<int>(random.At("num_iterations").Integer(0, std::numeric_limits<int>::max()));
  b.random.final_p = random.At("final_p").Probability();
  b.naive = ReadBranch(f.At("naive"));
  const Field oracle = f.At("oracle");
  oracle.OnlyKeys({"outcome", "tried"});
  b.oracle.outcome = oracle.At("outcome").Outcome(/*oracle=*/true);
  for (const auto& [name, outcome] : oracle.At("tried").Members()) {
    b.oracle.tried[name] = outcome.Outcome();
  }
  return b;
}

void ReadPlanned(const Field& line, PairedTrialRecord& r) {
  const Field plan = line.At("plan");
  plan.OnlyKeys({"score", "X_WH", "opening_m", "grasp_type", "wrist_travel_m"});
  r.plan = PlanRecord{
      plan.At("score").Number(), ReadPose(plan.At("X_WH")), plan.At("opening_m").Number(),
      GraspTypeFromString(plan.At("grasp_type").String()), plan.At("wrist_travel_m").Number()};
  const Field initial = line.At("initial");
  initial.OnlyKeys({"p", "closed", "pad_sums", "touching_links"});
  r.initial.pad_sums.emplace();
  for (const Field& sum : initial.At("pad_sums").Items())
    r.initial.pad_sums->push_back(sum.Number());
  for (const Field& link : initial.At("touching_links").Items())
    r.initial.touching_links.push_back(link.String());
}

void ReadUnplanned(const Field& line, PairedTrialRecord& r) {
  const std::string status = line.At("plan_status").String();
  PlanStatusRecord no_plan;
  bool known = false;
  for (const GraspPlanStatus s : {GraspPlanStatus::kEmptyCloud, GraspPlanStatus::kNoCandidate}) {
    if (ToString(s) == status) {
      no_plan.status = s;
      known = true;
    }
  }
  if (!known) line.At("plan_status").Fail("unknown plan status '" + status + "'");
  const Field d = line.At("plan_diagnostics");
  d.OnlyKeys({"candidates", "object_points", "score"});
  no_plan.candidates = static_cast<int>(d.At("candidates").Integer(0, 1LL << 31));
  no_plan.object_points = static_cast<int>(d.At("object_points").Integer(0, 1LL << 31));
  no_plan.score = d.At("score").Number();
  r.plan_status = no_plan;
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

PoseRecord PoseRecord::Of(const Eigen::Isometry3d& X) {
  return {X.translation(), Eigen::Quaterniond(X.rotation())};
}

PlanStatusRecord PlanStatusRecord::Of(const GraspPlan& plan) {
  return {plan.status, plan.num_candidates, plan.num_object_points, plan.score};
}

nlohmann::json TrialLineHeader(const std::string& key, const std::string& object, int seed_index,
                               std::uint64_t seed) {
  return {{"key", key},
          {"object", object},
          {"seed_index", seed_index},
          {"seed", seed},
          {"status", "ok"}};
}

void AddPlanStatus(const PlanStatusRecord& plan, nlohmann::json& line) {
  line["plan_status"] = std::string(ToString(plan.status));
  line["plan_diagnostics"] = {{"candidates", plan.candidates},
                              {"object_points", plan.object_points},
                              {"score", plan.score}};
}

void to_json(nlohmann::json& j, const PairedTrialRecord& r) {
  j = TrialLineHeader(r.key, r.object, r.seed_index, r.seed);
  j["status"] = r.status;
  if (r.config_hash) j["config_hash"] = *r.config_hash;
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
  j["with"] = BranchJson(r.with);
  if (r.baselines) j["baselines"] = BaselinesJson(*r.baselines);
}

void from_json(const nlohmann::json& j, PairedTrialRecord& r) {
  if (!j.is_object() || !j.contains("key") || !j.at("key").is_string()) {
    throw InputError("a trial line has no string \"key\": " + j.dump().substr(0, 80));
  }
  r.key = j.at("key").get<std::string>();
  const Field line(j, "trial '" + r.key + "'");
  r.status = line.At("status").String();
  if (line.Has("object")) r.object = line.At("object").String();
  if (r.status != "ok") return;  // an excluded line: nothing else is read
  line.OnlyKeys({"key", "object", "seed_index", "seed", "status", "config_hash", "timing",
                 "prototype", "plan", "plan_status", "plan_diagnostics", "initial", "without",
                 "with", "baselines"});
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
  const Field initial = line.At("initial");
  r.initial.p = initial.At("p").Probability();
  r.initial.closed = initial.At("closed").Bool();
  const Field without = line.At("without");
  without.OnlyKeys({"outcome"});
  r.without = without.At("outcome").Outcome();
  r.with = ReadBranch(line.At("with"));
  if (line.Has("baselines")) r.baselines = ReadBaselines(line.At("baselines"));
}

std::vector<PairedTrialRecord> ParsePairedTrialRecords(const std::vector<nlohmann::json>& lines,
                                                       double stable_threshold) {
  std::vector<PairedTrialRecord> records;
  records.reserve(lines.size());
  for (const nlohmann::json& line : lines) {
    PairedTrialRecord record = line.get<PairedTrialRecord>();
    record.stable_threshold = stable_threshold;
    records.push_back(std::move(record));
  }
  return records;
}

}  // namespace grasp::cli
