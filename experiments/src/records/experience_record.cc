#include "records/experience_record.h"

#include <limits>
#include <set>

#include "grasp/common/error.h"
#include "grasp/perception/object_shape.h"

namespace grasp::cli {
namespace {

TactileReading ReadReading(const JsonField& f, const nlohmann::json& value) {
  try {
    return value.get<TactileReading>();
  } catch (const std::exception& e) {
    f.Fail(std::string("not a tactile reading (") + e.what() + ")");
  }
}

nlohmann::json ContextJson(const Eigen::VectorXd& s) {
  return std::vector<double>(s.data(), s.data() + s.size());
}

// A shape context: ShapeContext::kDim finite numbers.
Eigen::VectorXd ReadContext(const JsonField& f) {
  const std::vector<JsonField> items = f.Items();
  if (items.size() != static_cast<std::size_t>(ShapeContext::kDim)) {
    f.Fail("expected " + std::to_string(ShapeContext::kDim) + " numbers (" +
           std::to_string(items.size()) + " given)");
  }
  Eigen::VectorXd s(ShapeContext::kDim);
  for (std::size_t i = 0; i < items.size(); ++i)
    s[static_cast<Eigen::Index>(i)] = items[i].Number();
  return s;
}

}  // namespace

void to_json(nlohmann::json& j, const ExperienceRecord& r) {
  j = nlohmann::json::object();
  WriteLineHeader(r.header, j);
  AddPlanStatus(r.plan_status, j);
  if (r.plan) {
    j["prototype"] = r.plan->prototype;
    j["X_WH"] = PoseRecordJson(r.plan->X_WA);
    j["opening_m"] = r.plan->opening_m;
    j["grasp_type"] = ToString(r.plan->grasp_type);
    j["wrist_travel_m"] = r.plan->wrist_travel_m;
  }
  if (r.initial) {
    j["x0"] = r.initial->x;
    j["label0"] = sim::ToString(r.initial->label);
    j["closed0"] = r.closed0;
    if (r.initial->context) j["context0"] = ContextJson(*r.initial->context);
  }
  if (r.action) j["action"] = *r.action;
  if (r.after) {
    j["x1"] = r.after->x;
    j["label1"] = sim::ToString(r.after->label);
    if (r.after->context) j["context1"] = ContextJson(*r.after->context);
  }
  if (r.test_lift) j["test_lift"] = TurnSampleJson(*r.test_lift);
}

ExperienceRecord ReadExperienceRecord(const nlohmann::json& line, const std::string& where) {
  ExperienceRecord r;
  r.header = ReadLineHeader(JsonField(line, where));
  const JsonField f(line, where + ": trial '" + r.header.key + "'");
  std::set<std::string> known(std::begin(kLineHeaderKeys), std::end(kLineHeaderKeys));
  known.insert({"plan_status", "plan_diagnostics", "prototype", "X_WH", "opening_m", "grasp_type",
                "wrist_travel_m", "x0", "label0", "closed0", "context0", "action", "x1", "label1",
                "context1", "test_lift"});
  f.OnlyKeys(known);
  r.plan_status = ReadPlanStatus(f);
  if (r.header.status != "ok") return r;
  ExperiencePlanRecord plan;
  plan.prototype = static_cast<int>(f.At("prototype").Integer(-1, std::numeric_limits<int>::max()));
  plan.X_WA = ReadPose(f.At("X_WH"));
  plan.opening_m = f.At("opening_m").Number();
  plan.grasp_type = ReadGraspType(f.At("grasp_type"));
  plan.wrist_travel_m = f.At("wrist_travel_m").Number();
  r.plan = plan;
  r.initial = LabelledReading{ReadReading(f.At("x0"), line.at("x0")),
                              ReadGraspStatus(f.At("label0")), std::nullopt};
  r.closed0 = f.At("closed0").Bool();
  if (f.Has("context0")) r.initial->context = ReadContext(f.At("context0"));
  if (f.Has("action")) r.action = f.At("action").String();
  if (f.Has("x1")) {
    r.after = LabelledReading{ReadReading(f.At("x1"), line.at("x1")),
                              ReadGraspStatus(f.At("label1")), std::nullopt};
    if (f.Has("context1")) r.after->context = ReadContext(f.At("context1"));
  }
  if (f.Has("test_lift")) r.test_lift = ReadTurnSample(f.At("test_lift"));
  return r;
}

}  // namespace grasp::cli
