#include "records/test_lift_record.h"

namespace grasp::cli {

using nlohmann::json;

namespace {

TurnClass ReadTurnClass(const JsonField& f) {
  const std::string s = f.String();
  for (TurnClass c : {TurnClass::kNoSlip, TurnClass::kRotation, TurnClass::kTranslation}) {
    if (ToString(c) == s) return c;
  }
  f.Fail("'" + s + "' is not a turn class (no_slip, rotation, translation)");
}

}  // namespace

json TestLiftTruthJson(const TestLiftTruthRecord& t) {
  return {{"rotation_deg", t.rotation_deg},
          {"translation_m", t.translation_m},
          {"held", t.held},
          {"com_side", t.com_side},
          {"label", ToString(t.label)}};
}

TestLiftTruthRecord ReadTestLiftTruth(const JsonField& f) {
  f.OnlyKeys({"rotation_deg", "translation_m", "held", "com_side", "label"});
  TestLiftTruthRecord t;
  t.rotation_deg = f.At("rotation_deg").Number();
  t.translation_m = f.At("translation_m").Number();
  t.held = f.At("held").Bool();
  t.com_side = static_cast<int>(f.At("com_side").Integer(-1, 1));
  t.label = ReadTurnClass(f.At("label"));
  return t;
}

json TestLiftJson(const TestLiftRecord& r) {
  json j = {{"turn", ToString(r.estimate.turn)},
            {"p_rotation", r.estimate.p_rotation},
            {"p_translation", r.estimate.p_translation},
            {"p_plus", r.estimate.p_plus},
            {"sense", r.estimate.sense},
            {"truth", TestLiftTruthJson(r.truth)}};
  if (r.move_m) j["move_m"] = *r.move_m;
  return j;
}

TestLiftRecord ReadTestLift(const JsonField& f) {
  f.OnlyKeys({"turn", "p_rotation", "p_translation", "p_plus", "sense", "truth", "move_m"});
  TestLiftRecord r;
  r.estimate.turn = ReadTurnClass(f.At("turn"));
  r.estimate.p_rotation = f.At("p_rotation").Probability();
  r.estimate.p_translation = f.At("p_translation").Probability();
  r.estimate.p_plus = f.At("p_plus").Probability();
  r.estimate.sense = static_cast<int>(f.At("sense").Integer(-1, 1));
  r.truth = ReadTestLiftTruth(f.At("truth"));
  if (f.Has("move_m")) r.move_m = f.At("move_m").Number();
  return r;
}

json TurnSampleJson(const TurnSampleRecord& r) {
  return {{"z", r.z}, {"truth", TestLiftTruthJson(r.truth)}};
}

TurnSampleRecord ReadTurnSample(const JsonField& f) {
  f.OnlyKeys({"z", "truth"});
  TurnSampleRecord r;
  for (const JsonField& v : f.At("z").Items()) r.z.push_back(v.Number());
  r.truth = ReadTestLiftTruth(f.At("truth"));
  return r;
}

}  // namespace grasp::cli
