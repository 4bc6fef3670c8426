// The parameter sets of a sweep (core/config/parameter_sets.hpp): lists, ranges, the product, cases
// files and shares.
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "core/config/parameter_sets.hpp"
#include "tests/core/test_support.hpp"

namespace bitsim::core {
namespace {

using Values = std::vector<std::string>;

TEST(ParameterSets, ListsKeepTheirValuesAsWritten) {
  const ParameterAxis axis = parse_grid_axis("motion.rop = 10, 20 m/h ,\"30 ft/h\"");
  EXPECT_EQ(axis.key, "motion.rop");
  EXPECT_EQ(axis.values, (Values{"10", "20 m/h", "\"30 ft/h\""}));
}

TEST(ParameterSets, RangesIncludeBothEndsAndLandOnDecimals) {
  EXPECT_EQ(parse_grid_axis("motion.rpm=60:180:5").values, (Values{"60", "90", "120", "150", "180"}));
  EXPECT_EQ(parse_grid_axis("voxel.size=0.1:0.3:3").values, (Values{"0.1", "0.2", "0.3"}));
  EXPECT_EQ(parse_grid_axis("voxel.size=0.2mm:0.5mm:4").values, (Values{"0.2mm", "0.3mm", "0.4mm", "0.5mm"}));
  EXPECT_EQ(parse_grid_axis("motion.whirl_rate=-30:30:3").values, (Values{"-30", "0", "30"}));
  EXPECT_EQ(parse_grid_axis("motion.rpm=100:100:1").values, (Values{"100"}));
}

void expect_axis_error(const std::string& argument, const std::string& part) {
  try {
    parse_grid_axis(argument);
    ADD_FAILURE() << "no error for " << argument;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(ParameterSets, MalformedAxesAreRefusedWithTheArgumentNamed) {
  expect_axis_error("motion.rpm", "--grid motion.rpm: expected KEY=LIST");
  expect_axis_error("=1,2", "the key is empty");
  expect_axis_error("motion.rpm=", "no values");
  expect_axis_error("motion.rpm=60,,120", "an empty value");
  expect_axis_error("motion.rpm=60:120", "expected three fields");
  expect_axis_error("motion.rpm=a:120:3", "start is not a number");
  expect_axis_error("motion.rpm=60:120:2.5", "count is not a whole number");
  expect_axis_error("motion.rpm=60:120:0", "count must be at least 1");
  expect_axis_error("motion.rpm=60:120:1", "a count of 1 needs start = stop");
  expect_axis_error("motion.rop=10m/h:20ft/h:3", "different units");
}

TEST(ParameterSets, TheGridIsEveryCombinationWithTheLastAxisFastest) {
  const std::vector<ParameterSet> sets =
      grid_sets({parse_grid_axis("motion.rpm=60,120"), parse_grid_axis("motion.rop=10:30:3")});
  ASSERT_EQ(sets.size(), 6u);
  EXPECT_EQ(sets[0].number, 1u);
  EXPECT_EQ(sets[0].overrides(), (Values{"motion.rpm=60", "motion.rop=10"}));
  EXPECT_EQ(sets[1].overrides(), (Values{"motion.rpm=60", "motion.rop=20"}));
  EXPECT_EQ(sets[5].number, 6u);
  EXPECT_EQ(sets[5].description(), "motion.rpm=120, motion.rop=30");
  std::set<Values> distinct;
  for (const ParameterSet& set : sets) distinct.insert(set.overrides());
  EXPECT_EQ(distinct.size(), 6u);
  EXPECT_THROW(grid_sets({parse_grid_axis("motion.rpm=1,2"), parse_grid_axis("motion.rpm=3")}), InputError);
  EXPECT_THROW(grid_sets({}), InputError);
}

TEST(ParameterSets, CasesFileRowsAreSetsAndEmptyCellsKeepTheBase) {
  test::TempDir dir;
  const std::string path = (dir.path() / "cases.csv").string();
  std::ofstream(path) << "motion.rpm,motion.rop\n120,20\n90,\n";
  const std::vector<ParameterSet> sets = case_sets(path);
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].overrides(), (Values{"motion.rpm=120", "motion.rop=20"}));
  EXPECT_EQ(sets[1].overrides(), (Values{"motion.rpm=90"}));
  EXPECT_EQ(sets[1].number, 2u);
  std::ofstream(path) << "motion.rpm\n";
  EXPECT_THROW(case_sets(path), InputError);
  EXPECT_THROW(case_sets((dir.path() / "none.csv").string()), InputError);
}

TEST(ParameterSets, SharesSplitTheSetsWithoutOverlapOrGap) {
  const std::vector<ParameterSet> sets = grid_sets({parse_grid_axis("motion.rpm=1:10:10")});
  std::vector<int> owners(sets.size(), 0);
  for (std::size_t i = 1; i <= 3; ++i) {
    const Shard shard = parse_shard(std::to_string(i) + "/3");
    for (std::size_t s = 0; s < sets.size(); ++s) owners[s] += shard.holds(sets[s]);
  }
  for (const int owner_count : owners) EXPECT_EQ(owner_count, 1);
  EXPECT_TRUE(parse_shard("1/3").holds(sets[3]));  // set 4
  EXPECT_EQ(parse_shard("2/3").text(), "2/3");
  for (const char* bad : {"0/3", "4/3", "3", "a/3", "1/0", "-1/3", "1/3x"}) EXPECT_THROW(parse_shard(bad), InputError);
}

// A Slurm array's tasks, however numbered, are shares 1 to N, each once.
TEST(ParameterSets, ASlurmArrayTaskIsItsShare) {
  struct Array {
    int min, step, count;
  };
  for (const Array a : {Array{1, 1, 10}, Array{0, 1, 4}, Array{1, 2, 5}, Array{7, 3, 3}}) {
    std::set<std::size_t> seen;
    for (int k = 0; k < a.count; ++k) {
      const std::map<std::string, std::string> env{{"SLURM_ARRAY_TASK_ID", std::to_string(a.min + k * a.step)},
                                                   {"SLURM_ARRAY_TASK_COUNT", std::to_string(a.count)},
                                                   {"SLURM_ARRAY_TASK_MIN", std::to_string(a.min)},
                                                   {"SLURM_ARRAY_TASK_STEP", std::to_string(a.step)}};
      const Shard shard = slurm_array_shard([&env](const char* name) {
        const auto it = env.find(name);
        return it == env.end() ? nullptr : it->second.c_str();
      });
      EXPECT_EQ(shard.count, static_cast<std::size_t>(a.count));
      EXPECT_EQ(shard.index, static_cast<std::size_t>(k + 1));
      seen.insert(shard.index);
    }
    EXPECT_EQ(seen.size(), static_cast<std::size_t>(a.count));
  }
  // Without MIN and STEP (older Slurm): from 1 in steps of 1.
  const auto only = [](std::map<std::string, std::string> env) {
    return [env = std::move(env)](const char* name) {
      const auto it = env.find(name);
      return it == env.end() ? nullptr : it->second.c_str();
    };
  };
  EXPECT_EQ(slurm_array_shard(only({{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4"}})).text(), "3/4");
  EXPECT_THROW(slurm_array_shard(only({})), InputError);                                         // not an array
  EXPECT_THROW(slurm_array_shard(only({{"SLURM_ARRAY_TASK_ID", "3"}})), InputError);             // no count
  EXPECT_THROW(slurm_array_shard(only({{"SLURM_ARRAY_TASK_ID", "x"}, {"SLURM_ARRAY_TASK_COUNT", "4"}})), InputError);
  EXPECT_THROW(slurm_array_shard(only({{"SLURM_ARRAY_TASK_ID", "9"}, {"SLURM_ARRAY_TASK_COUNT", "3"},
                                       {"SLURM_ARRAY_TASK_MIN", "1"}})), InputError);             // --array=1,4,9
  try {
    slurm_array_shard(only({}));
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--shard auto: SLURM_ARRAY_TASK_ID is not set (not a task of a Slurm job array); give --shard I/N");
  }
}

}  // namespace
}  // namespace bitsim::core
