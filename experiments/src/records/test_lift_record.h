#pragma once
/// @file
/// The test lift on a line (docs/test_lift.md): what the turn detector decided on one test lift
/// of a test-lift row, and one test lift of the experience with its input z, both with the
/// simulator's truth of what the object did (for the labels and the accounting, never for the
/// method).

#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "grasp/regrasp/test_lift.h"
#include "records/json_field.h"

namespace grasp::cli {

/// What the object truly did in one test lift.
struct TestLiftTruthRecord {
  double rotation_deg = 0.0;   ///< its rotation in the hand from rest to the top [deg]
  double translation_m = 0.0;  ///< its centre of mass's move in the hand [m]
  bool held = false;           ///< still between the fingers at the top
  int com_side = 0;            ///< the side of y_H its centre of mass lay on at rest: +1 / -1
  TurnClass label = TurnClass::kNoSlip;  ///< the class these give (TestLiftSettings::LabelOf)
};

/// One test lift of a test-lift row: the detector's verdict and, when the row regrasped after
/// it, the move along y_H.
struct TestLiftRecord {
  TurnEstimate estimate;
  std::optional<double> move_m;  ///< the regrasp's move along y_H [m]
  TestLiftTruthRecord truth;
};

/// One test lift of the experience (stage 3): the detector's input and the truth.
struct TurnSampleRecord {
  std::vector<double> z;  ///< TurnFeatures
  TestLiftTruthRecord truth;
};

nlohmann::json TestLiftTruthJson(const TestLiftTruthRecord& t);
TestLiftTruthRecord ReadTestLiftTruth(const JsonField& f);
nlohmann::json TestLiftJson(const TestLiftRecord& r);
TestLiftRecord ReadTestLift(const JsonField& f);
nlohmann::json TurnSampleJson(const TurnSampleRecord& r);
TurnSampleRecord ReadTurnSample(const JsonField& f);

}  // namespace grasp::cli
