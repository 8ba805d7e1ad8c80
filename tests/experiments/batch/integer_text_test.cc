#include "batch/integer_text.h"

#include <gtest/gtest.h>

#include <cstdint>

#include "batch/batch_runner.h"
#include "grasp/common/error.h"
#include "test_utilities/test_utilities.h"

namespace grasp::cli {
namespace {

TEST(IntegerText, ParsesEveryValueOfTheRange) {
  EXPECT_EQ(ParseIntegerText<std::uint64_t>("--seed", "0"), 0u);
  EXPECT_EQ(ParseIntegerText<std::uint64_t>("--seed", "18446744073709551615"),
            18446744073709551615u);
  EXPECT_EQ(ParseIntegerText<std::uint64_t>("--seed", "007"), 7u);
  EXPECT_EQ(ParseIntegerText<int>("--jobs", "2147483647"), 2147483647);
  EXPECT_EQ(ParseIntegerText<int>("--n", "-2147483648"), -2147483647 - 1);
  EXPECT_EQ(ParseIntegerText<int>("--jobs", "0", 0), 0);
}

TEST(IntegerText, RejectsSignsJunkAndEmptyTextNamingTheOptionAndTheText) {
  for (const char* bad : {"-1", "-0", "", " 1", "1 ", "+1", "12abc", "1e3", "0x10", "1.0", "abc"}) {
    GRASP_EXPECT_THROW_MESSAGE(
        ParseIntegerText<std::uint64_t>("grasp trial: --seed", bad), InputError,
        "grasp trial: --seed: '" + std::string(bad) + "' is not a non-negative integer");
  }
  // A signed option with a non-negative range says the same.
  GRASP_EXPECT_THROW_MESSAGE(ParseIntegerText<int>("grasp explore: --jobs", "-1", 0), InputError,
                             "grasp explore: --jobs: '-1' is not a non-negative integer");
  GRASP_EXPECT_THROW_MESSAGE(ParseIntegerText<int>("--n", "--1"), InputError,
                             "--n: '--1' is not an integer");
  GRASP_EXPECT_THROW_MESSAGE(ParseIntegerText<int>("--n", "-"), InputError,
                             "--n: '-' is not an integer");
}

TEST(IntegerText, RejectsValuesOutsideTheTypeOrTheRange) {
  GRASP_EXPECT_THROW_MESSAGE(
      ParseIntegerText<std::uint64_t>("grasp trial: --seed", "99999999999999999999"), InputError,
      "grasp trial: --seed: '99999999999999999999' is out of range (at most "
      "18446744073709551615)");
  GRASP_EXPECT_THROW_MESSAGE(
      ParseIntegerText<std::uint64_t>("--seed", "18446744073709551616"), InputError,
      "'18446744073709551616' is out of range (at most 18446744073709551615)");
  GRASP_EXPECT_THROW_MESSAGE(ParseIntegerText<int>("--jobs", "2147483648", 0), InputError,
                             "'2147483648' is out of range (at most 2147483647)");
  GRASP_EXPECT_THROW_MESSAGE(ParseIntegerText<int>("--n", "-2147483649"), InputError,
                             "'-2147483649' is out of range (at least -2147483648)");
  GRASP_EXPECT_THROW_MESSAGE(ParseIntegerText<int>("--snapshots", "0", 1), InputError,
                             "--snapshots: '0' is out of range (at least 1)");
  GRASP_EXPECT_THROW_MESSAGE(ParseIntegerText<int>("--n", "11", -5, 10), InputError,
                             "'11' is out of range (at most 10)");
  GRASP_EXPECT_THROW_MESSAGE(ParseIntegerText<int>("--n", "-6", -5, 10), InputError,
                             "'-6' is out of range (at least -5)");
}

TEST(IntegerText, ShardsAreParsedByIt) {
  GRASP_EXPECT_THROW_MESSAGE(ParseShard("1/99999999999"), InputError,
                             "--shard '1/99999999999': N: '99999999999' is out of range");
  GRASP_EXPECT_THROW_MESSAGE(ParseShard("-1/2"), InputError,
                             "--shard '-1/2': i: '-1' is not a non-negative integer");
  GRASP_EXPECT_THROW_MESSAGE(ParseShard("2/2"), InputError,
                             "--shard '2/2': i: '2' is out of range (at most 1)");
  EXPECT_EQ(ParseShard("0/1").count, 1);
}

}  // namespace
}  // namespace grasp::cli
