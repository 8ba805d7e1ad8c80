#include "records/run_settings.h"

#include <gtest/gtest.h>

#include "experiments/batch/batch_test_utilities.h"
#include "grasp/common/error.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::cli {
namespace {

using grasp::testing::ScratchDir;

RunSettings Example() {
  RunSettings s;
  s.assets_dir = "/src/assets";
  s.config_file = "/src/assets/configs/reproduce.yaml";
  s.quick = true;
  s.ycb_dir = "/data/ycb";
  s.config_hash = "528292a51de17e0b";
  s.stable_threshold = 0.6;
  return s;
}

TEST(RunSettings, RoundTripsThroughRunJson) {
  ScratchDir dir;
  WriteRunSettings(dir.path(), Example());
  const RunSettings back = ReadRunSettings(dir.path());
  EXPECT_EQ(nlohmann::json(back).dump(), nlohmann::json(Example()).dump());
  RunSettings stand_ins = Example();
  stand_ins.ycb_dir.reset();
  EXPECT_FALSE(nlohmann::json(stand_ins).get<RunSettings>().ycb_dir.has_value());
}

TEST(RunSettings, AFolderKeepsItsRunsConfigHash) {
  ScratchDir dir;
  WriteRunSettings(dir.path(), Example());
  WriteRunSettings(dir.path(), Example());  // the same run again: resumes
  RunSettings other = Example();
  other.config_hash = "0123456789abcdef";
  GRASP_EXPECT_THROW_MESSAGE(WriteRunSettings(dir.path(), other), InputError,
                             "holds a run of config hash 528292a51de17e0b, this run has "
                             "0123456789abcdef");
}

TEST(RunSettings, BadFilesNameTheFile) {
  ScratchDir dir;
  GRASP_EXPECT_THROW_MESSAGE(ReadRunSettings(dir.path()), InputError, "run.json: missing");
  nlohmann::json j = Example();
  j["treshold"] = 0.5;
  grasp::testing::WriteTextFile(RunSettingsPath(dir.path()), j.dump());
  GRASP_EXPECT_THROW_MESSAGE(ReadRunSettings(dir.path()), InputError,
                             "run.json: run settings: unknown key 'treshold'");
}

}  // namespace
}  // namespace grasp::cli
