#include "grasp/tactile/tactile_features.h"

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "grasp/common/error.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

// Two 4 x 6 pads, pitch 1 cm (round numbers), two proprioception values.
TactileLayout Layout() {
  TactileLayout l;
  l.num_pads = 2;
  l.rows = 4;
  l.cols = 6;
  l.pitch_m = 0.01;
  l.num_proprioception = 2;
  return l;
}

TactileFeatureMap Summary() { return {TactileFeatureSet::kPadSummary, Layout(), 0.02}; }

// Pad-frame position of taxel (r, c) (tactile_reading.h).
double TaxelX(int c) { return (c - 2.5) * 0.01; }
double TaxelY(int r) { return (r - 1.5) * 0.01; }

// The summary features of pad k of `reading`.
Eigen::VectorXd PadFeatures(const TactileReading& reading, int k) {
  return Summary()(reading.ToFeatureVector())
      .segment(k * TactileFeatureMap::kPerPad, TactileFeatureMap::kPerPad);
}

enum { kTotal, kArea, kPeak, kCx, kCy, kMajor, kMinor, kAxisCos, kAxisSin, kEdge, kContact };

TEST(TactileFeatures, OneInteriorTaxel) {
  TactileReading r = TactileReading::Zero(Layout());
  r.pads[1](2, 3) = 0.6;
  const Eigen::VectorXd f = PadFeatures(r, 1);
  EXPECT_DOUBLE_EQ(f[kTotal], 0.6);
  EXPECT_DOUBLE_EQ(f[kArea], 1.0 / 24.0);
  EXPECT_DOUBLE_EQ(f[kPeak], 0.6);
  EXPECT_NEAR(f[kCx], TaxelX(3), 1e-15);
  EXPECT_NEAR(f[kCy], TaxelY(2), 1e-15);
  EXPECT_NEAR(f[kMajor], 0.0, 1e-9);
  EXPECT_NEAR(f[kMinor], 0.0, 1e-9);
  EXPECT_EQ(f[kEdge], 0.0);
  EXPECT_EQ(f[kContact], 1.0);
  EXPECT_EQ(PadFeatures(r, 0), Eigen::VectorXd::Zero(TactileFeatureMap::kPerPad));
}

TEST(TactileFeatures, LinesGiveTheirPrincipalAxis) {
  TactileReading along_x = TactileReading::Zero(Layout());
  along_x.pads[0].row(1).setConstant(0.5);  // a line along x_P, the finger
  Eigen::VectorXd f = PadFeatures(along_x, 0);
  EXPECT_NEAR(f[kCx], 0.0, 1e-15);
  EXPECT_NEAR(f[kMinor], 0.0, 1e-9);
  EXPECT_GT(f[kMajor], 0.015);
  EXPECT_NEAR(f[kAxisCos], 1.0, 1e-9);
  EXPECT_NEAR(f[kAxisSin], 0.0, 1e-9);
  // The line runs into columns 0 and 5, the border: 2 of its 6 taxels.
  EXPECT_NEAR(f[kEdge], 2.0 / 6.0, 1e-12);

  TactileReading along_y = TactileReading::Zero(Layout());
  along_y.pads[0].col(2).setConstant(0.5);  // a line across the finger
  f = PadFeatures(along_y, 0);
  EXPECT_NEAR(f[kAxisCos], -1.0, 1e-9);
  EXPECT_NEAR(f[kAxisSin], 0.0, 1e-9);

  TactileReading diagonal = TactileReading::Zero(Layout());
  for (int i = 0; i < 4; ++i) diagonal.pads[0](i, i + 1) = 0.5;  // 45 degrees
  f = PadFeatures(diagonal, 0);
  EXPECT_NEAR(f[kAxisCos], 0.0, 1e-9);
  EXPECT_NEAR(f[kAxisSin], 1.0, 1e-9);
}

TEST(TactileFeatures, ThresholdDecidesContactAndArea) {
  TactileReading r = TactileReading::Zero(Layout());
  r.pads[0](1, 1) = 0.01;  // below the 0.02 threshold: pressure but no contact
  const Eigen::VectorXd f = PadFeatures(r, 0);
  EXPECT_DOUBLE_EQ(f[kTotal], 0.01);
  EXPECT_EQ(f[kArea], 0.0);
  EXPECT_EQ(f[kContact], 0.0);
}

TEST(TactileFeatures, MovingAPatchChangesOnlyWhereItSits) {
  // The point of the summary: the same contact elsewhere on the pad is the same contact.
  TactileReading a = TactileReading::Zero(Layout()), b = a;
  a.pads[0].block(1, 1, 2, 2).setConstant(0.4);
  b.pads[0].block(1, 3, 2, 2).setConstant(0.4);
  const Eigen::VectorXd fa = PadFeatures(a, 0), fb = PadFeatures(b, 0);
  for (int i : {kTotal, kArea, kPeak, kMajor, kMinor, kAxisCos, kAxisSin, kEdge, kContact})
    EXPECT_NEAR(fa[i], fb[i], 1e-12) << i;
  EXPECT_NEAR(fb[kCx] - fa[kCx], 0.02, 1e-12);
}

TEST(TactileFeatures, ProprioceptionPassesThroughAndRawIsIdentity) {
  TactileReading r = TactileReading::Zero(Layout());
  r.pads[0](0, 0) = 0.3;
  r.proprioception << 0.7, -0.2;
  const Eigen::VectorXd x = r.ToFeatureVector();
  const Eigen::VectorXd phi = Summary()(x);
  ASSERT_EQ(phi.size(), 2 * TactileFeatureMap::kPerPad + 2);
  EXPECT_EQ(Summary().output_dim(), phi.size());
  EXPECT_EQ(static_cast<int>(Summary().Names().size()), phi.size());
  EXPECT_EQ(Summary().Names()[0], "pad0.total");
  EXPECT_EQ(phi.tail(2), r.proprioception);
  EXPECT_EQ(phi[kEdge], 1.0);  // a corner taxel
  const TactileFeatureMap raw(TactileFeatureSet::kRawTaxels, Layout());
  EXPECT_EQ(raw(x), x);
  EXPECT_EQ(raw.output_dim(), Layout().feature_dim());
  EXPECT_EQ(TactileFeatureMap()(Eigen::VectorXd::Ones(3)), Eigen::VectorXd::Ones(3));
}

TEST(TactileFeatures, BadInputIsAClearError) {
  GRASP_EXPECT_THROW_MESSAGE(Summary()(Eigen::VectorXd::Zero(5)), std::invalid_argument,
                             "feature vector has size 5, expected 50");
  GRASP_EXPECT_THROW_MESSAGE(TactileFeatureMap(TactileFeatureSet::kPadSummary, Layout(), 1.5),
                             std::invalid_argument, "contact_threshold");
  GRASP_EXPECT_THROW_MESSAGE(TactileFeatureSetFromString("taxels"), InputError,
                             "unknown tactile feature set \"taxels\"");
  nlohmann::json j = Summary().ToJson();
  j.erase("layout");
  GRASP_EXPECT_THROW_MESSAGE(TactileFeatureMap::FromJson(j, "m.json"), InputError,
                             "m.json: field 'layout': missing");
  j = Summary().ToJson();
  j["layout"]["rows"] = -1;
  GRASP_EXPECT_THROW_MESSAGE(TactileFeatureMap::FromJson(j, "m.json"), InputError, "m.json");
  j = Summary().ToJson();
  j["set"] = 3;
  GRASP_EXPECT_THROW_MESSAGE(TactileFeatureMap::FromJson(j, "m.json"), InputError, "m.json");
}

TEST(TactileFeatures, JsonRoundTrip) {
  const TactileFeatureMap back = TactileFeatureMap::FromJson(Summary().ToJson(), "m");
  EXPECT_EQ(back.ToJson(), Summary().ToJson());
  TactileReading r = TactileReading::Zero(Layout());
  r.pads[1].setConstant(0.25);
  EXPECT_EQ(back(r.ToFeatureVector()), Summary()(r.ToFeatureVector()));
  EXPECT_EQ(TactileFeatureMap::FromJson(TactileFeatureMap().ToJson(), "m").input_dim(), -1);
}

TEST(TactileFeatures, ContextFollowsTheReadingAndPassesThrough) {
  const TactileFeatureMap with(TactileFeatureSet::kPadSummary, Layout(), 0.02, {"a", "b"});
  EXPECT_EQ(with.input_dim(), Layout().feature_dim() + 2);
  EXPECT_EQ(with.output_dim(), Summary().output_dim() + 2);
  TactileReading r = TactileReading::Zero(Layout());
  r.pads[0](1, 1) = 0.5;
  r.proprioception << 0.7, -0.2;
  const Eigen::VectorXd s = (Eigen::VectorXd(2) << 3.0, -4.0).finished();
  const Eigen::VectorXd x = r.ToFeatureVector();
  Eigen::VectorXd xs(x.size() + 2);
  xs << x, s;
  const Eigen::VectorXd phi = with(xs);
  EXPECT_EQ(phi.head(Summary().output_dim()), Summary()(x));  // the reading's part unchanged
  EXPECT_EQ(phi.tail(2), s);
  EXPECT_EQ(with.Names().back(), "b");
  const TactileFeatureMap raw(TactileFeatureSet::kRawTaxels, Layout(), 0.02, {"a", "b"});
  EXPECT_EQ(raw(xs), xs);
  const TactileFeatureMap back = TactileFeatureMap::FromJson(with.ToJson(), "m");
  EXPECT_EQ(back.context(), with.context());
  EXPECT_EQ(back(xs), phi);
  EXPECT_FALSE(Summary().ToJson().contains("context"));  // files without a context: as before
  GRASP_EXPECT_THROW_MESSAGE(with(x), std::invalid_argument, "expected 52");
}

}  // namespace
}  // namespace grasp
