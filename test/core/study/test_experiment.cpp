#include <gtest/gtest.h>

#include <cmath>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <thread>
#include <vector>

#include <mujoco/mujoco.h>

#include "grasp_in_clutter/core/scene/scene_file.h"
#include "grasp_in_clutter/core/study/experiment.h"
#include "test_helpers.h"

namespace gic
{
namespace
{

TEST(ExperimentCsv, RowsReadBackAsWritten)
{
  RunRecord r;
  r.spec = {17, Uncertainty::medium(), Strategy::kNaiveReplanning};
  r.success = true;
  r.result.outcome = Outcome::kSucceeded;
  r.result.grasped = true;
  r.result.replans = 3;
  r.result.execution_cost = 123.456;
  r.result.elapsed_s = 17.25;
  r.result.initial_plan_s = 1.5;
  r.result.dropped = {"object_3", "object_9"};
  r.replan_s_sum = 0.3;
  r.replan_s_sumsq = 0.05;
  r.result.rollout_actions = 420;
  r.result.late_replans = 2;
  r.result.fallback_replans = 1;
  r.result.initial_plan_charged_s = 2.25;
  r.result.planning_waited_s = 4.5;
  r.result.planning_overlapped_s = 0.75;
  r.result.elapsed_papers_s = 96.5;
  const std::string path = ::testing::TempDir() + "/rows.csv";
  std::ofstream(path) << csvHeader() << "\n"
                      << csvRow(r) << "\n"
                      << csvHeader() << "\n"  // a second shard's header, appended to the same file
                      << "17,medium,OR,1,succ";  // a cut-off last row
  const auto rows = readCsv(path);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].spec.key(), "17,medium,NR");
  EXPECT_EQ(csvRow(rows[0]), csvRow(r));
  EXPECT_EQ(rows[0].result.late_replans, 2);
  EXPECT_EQ(rows[0].result.fallback_replans, 1);
  EXPECT_EQ(rows[0].result.planning_overlapped_s, 0.75);
  EXPECT_EQ(rows[0].result.elapsed_papers_s, 96.5);

  // Older studies read with their missing columns as 0: one from before
  // the accountings' four columns, before late_replans (and
  // fallback_replans), before fallback_replans; one from 9d9770b, with the
  // closing_turns of a removed lever, reads as if it had none.
  const std::string header = csvHeader(), row = csvRow(r);
  const auto cut = [](std::string line, int columns)
  {
    for (int c = 0; c < columns; ++c) line = line.substr(0, line.rfind(','));
    return line;
  };
  std::ofstream(path) << cut(header, 4) << "\n" << cut(row, 4) << "\n";
  const auto before_accountings = readCsv(path);
  ASSERT_EQ(before_accountings.size(), 1u);
  EXPECT_EQ(before_accountings[0].result.fallback_replans, 1);
  EXPECT_TRUE(std::isnan(before_accountings[0].result.elapsed_papers_s));  // not known, not 0
  std::ofstream(path) << cut(header, 6) << "\n" << cut(row, 6) << "\n";
  const auto old_rows = readCsv(path);
  ASSERT_EQ(old_rows.size(), 1u);
  EXPECT_EQ(old_rows[0].result.rollout_actions, 420);
  EXPECT_EQ(old_rows[0].result.late_replans, 0);
  EXPECT_EQ(old_rows[0].result.fallback_replans, 0);
  std::ofstream(path) << cut(header, 5) << "\n" << cut(row, 5) << "\n";
  const auto overlap_rows = readCsv(path);
  ASSERT_EQ(overlap_rows.size(), 1u);
  EXPECT_EQ(overlap_rows[0].result.late_replans, 2);
  EXPECT_EQ(overlap_rows[0].result.fallback_replans, 0);
  std::ofstream(path) << cut(header, 4) << ",closing_turns\n" << cut(row, 4) << ",0\n";
  const auto lever_rows = readCsv(path);
  ASSERT_EQ(lever_rows.size(), 1u);
  EXPECT_EQ(csvRow(lever_rows[0]), csvRow(before_accountings[0]));
  std::remove(path.c_str());
}

// The experiment tool end to end: two scenes, both planners, no uncertainty;
// then the same command again adds nothing (resume), and a bad argument is a
// usage error.
TEST(ExperimentTool, RunsResumesAndSummarises)
{
  const std::string out = ::testing::TempDir() + "/study.csv";
  std::remove(out.c_str());
  const std::string command = std::string(GIC_EXPERIMENT_BIN) +
                              " --scenes 2 --seed 3 --levels none --planners OR,NR --time-limit 60"
                              " --out " +
                              out;
  ASSERT_EQ(std::system((command + " > " + out + ".summary 2>/dev/null").c_str()), 0);
  auto rows = readCsv(out);
  ASSERT_EQ(rows.size(), 4u);
  for (const RunRecord& r : rows)
  {
    EXPECT_TRUE(r.spec.scene_seed == 3 || r.spec.scene_seed == 4);
    EXPECT_NE(r.result.outcome, Outcome::kError) << r.spec.key();
  }
  std::ifstream summary(out + ".summary");
  const std::string table(std::istreambuf_iterator<char>(summary), {});
  EXPECT_NE(table.find("| none | OR | 2 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| none | NR | 2 |"), std::string::npos) << table;

  ASSERT_EQ(std::system((command + " > /dev/null 2>&1").c_str()), 0);
  EXPECT_EQ(readCsv(out).size(), 4u);  // nothing run twice

  const std::string bad = std::string(GIC_EXPERIMENT_BIN) + " --scenes two --out " + out + " >/dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(bad.c_str())), 2);
  const std::string bad_level = std::string(GIC_EXPERIMENT_BIN) + " --levels extreme --out " + out + " >/dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(bad_level.c_str())), 2);
  std::remove(out.c_str());
  std::remove((out + ".summary").c_str());
}

// --execution-world-config: the execution world gets its own physics and the
// planner keeps the planning world's; --objects sizes both scenes.
// A run depends only on its scene, level, seed and settings: bit for bit the
// same on 1, 2 and 3 threads and beside a load, on a dense table too. On this
// dense scene some planning rollouts blow up and MuJoCo resets their data,
// so a worker's world must not carry anything from one rollout to the next
// (frozen_objects.h); before that was so, 2 threads gave 6 different results
// in 8 runs of it, and this test failed 5 times in 5.
TEST(ExperimentRuns, ADenseRunIsTheSameOnAnyThreadCountAndBesideALoad)
{
  StudySetup setup(test::worldOptions());
  setup.other_objects = 24;
  RunSpec spec;
  spec.scene_seed = 54003;
  spec.level = Uncertainty::high();
  spec.strategy = Strategy::kOnlineReplanning;
  const auto run = [&](int threads)
  {
    PlannerOptions o = test::shippedOptions(threads);
    return runExperiment(spec, setup, o, {}, "").result;
  };
  const RunResult one = run(1);
  const auto expectSame = [&](const RunResult& r, const char* what)
  {
    EXPECT_EQ(r.outcome, one.outcome) << what;
    EXPECT_EQ(r.replans, one.replans) << what;
    EXPECT_EQ(r.executed_actions, one.executed_actions) << what;
    EXPECT_EQ(r.rollout_actions, one.rollout_actions) << what;
    EXPECT_EQ(r.unstable_rollouts, one.unstable_rollouts) << what;
    EXPECT_EQ(r.execution_cost, one.execution_cost) << what;
  };
  expectSame(run(2), "2 threads");
  expectSame(run(2), "2 threads again");
  expectSame(run(3), "3 threads");
  std::atomic<bool> loaded{true};
  std::vector<std::thread> load;
  for (int i = 0; i < 2; ++i)
    load.emplace_back(
        [&]
        {
          volatile double x = 0.0;
          while (loaded) x = x + 1.0;
        });
  const RunResult busy = run(2);
  loaded = false;
  for (std::thread& t : load) t.join();
  expectSame(busy, "2 threads beside a 2-thread load");
}

TEST(ExperimentSetup, TheExecutionWorldsPhysicsReachesOnlyTheExecutionWorld)
{
  StudySetup setup(test::worldOptions());
  setup.execution_world.physics.timestep = 0.005;
  setup.execution_world.physics.contact_timeconst = 0.02;
  setup.execution_world.physics.table_friction = 0.2;
  setup.other_objects = 20;
  const StudyWorlds w = buildStudyWorlds({4, Uncertainty::low(), Strategy::kOnlineReplanning}, setup);
  EXPECT_DOUBLE_EQ(w.execution_model->model()->opt.timestep, 0.005);
  EXPECT_DOUBLE_EQ(w.planning_model->model()->opt.timestep, test::worldOptions().physics.timestep);
  EXPECT_EQ(w.truth.objects.size(), 21u);
  EXPECT_EQ(w.planning.objects.size(), 21u);
  const int table = mj_name2id(w.execution_model->model(), mjOBJ_GEOM, "table");
  EXPECT_DOUBLE_EQ(w.execution_model->model()->geom_friction[3 * table], 0.2);
  EXPECT_DOUBLE_EQ(w.planning_model->model()->geom_friction[3 * table], test::worldOptions().physics.table_friction);
}

// experiment --scene: every run on the scene file; the seed draws only the
// level's planning errors around it (and the noise).
TEST(ExperimentSetup, ASceneFileIsEveryRunsTruth)
{
  StudySetup setup(test::worldOptions());
  setup.scene = loadSceneFile(std::string(GIC_SOURCE_DIR) + "/test/data/clutter_before_target.yaml");
  const StudyWorlds a = buildStudyWorlds({4, Uncertainty::high(), Strategy::kOnlineReplanning}, setup);
  const StudyWorlds b = buildStudyWorlds({5, Uncertainty::high(), Strategy::kOnlineReplanning}, setup);
  for (const StudyWorlds* w : {&a, &b})
  {
    ASSERT_EQ(w->truth.objects.size(), setup.scene->objects.size());
    for (size_t i = 0; i < w->truth.objects.size(); ++i)
    {
      EXPECT_EQ(w->truth.objects[i].name, setup.scene->objects[i].name);
      EXPECT_EQ(w->truth.objects[i].pose.x, setup.scene->objects[i].pose.x);
      EXPECT_EQ(w->truth.objects[i].pose.y, setup.scene->objects[i].pose.y);
    }
  }
  EXPECT_NE(a.planning.objects[0].mass, b.planning.objects[0].mass) << "the seed draws the planning errors";
}

// The tool reads the file (a bad one is an error naming it) and passes it on.
TEST(ExperimentTool, ReadsTheExecutionWorldConfigAndTheObjects)
{
  const std::string out = ::testing::TempDir() + "/exec_world.csv";
  std::remove(out.c_str());
  const std::string bad_file = ::testing::TempDir() + "/no_such_world.yaml";
  const std::string bad = std::string(GIC_EXPERIMENT_BIN) + " --scenes 1 --levels none --planners OR --out " + out +
                          " --execution-world-config " + bad_file + " > /dev/null 2> " + out + ".err";
  EXPECT_EQ(WEXITSTATUS(std::system(bad.c_str())), 1);
  std::ifstream err(out + ".err");
  const std::string message(std::istreambuf_iterator<char>(err), {});
  EXPECT_NE(message.find("no_such_world.yaml"), std::string::npos) << message;
  const std::string too_many = std::string(GIC_EXPERIMENT_BIN) +
                               " --scenes 1 --levels none --planners OR --objects 500 --out " + out + " > /dev/null 2> " +
                               out + ".err";
  EXPECT_EQ(WEXITSTATUS(std::system(too_many.c_str())), 1);
  std::ifstream err2(out + ".err");
  const std::string message2(std::istreambuf_iterator<char>(err2), {});
  EXPECT_NE(message2.find("500 other objects do not fit"), std::string::npos) << message2;
  std::remove(out.c_str());
  std::remove((out + ".err").c_str());
}

// --robot-config: the base's limits reach the study's execution world (the
// ramp itself: test_base_limited_commands.cpp); a study's setup has them by
// default, and a bad file is an error naming it and the field.
TEST(ExperimentTool, ReadsTheRobotConfig)
{
  EXPECT_TRUE(StudySetup(test::worldOptions()).base.has_value());
  const std::string out = ::testing::TempDir() + "/robot_config.csv";
  const std::string bad_file = ::testing::TempDir() + "/robot_no_limits.yaml";
  std::ofstream(bad_file) << "gripper_in_base: {x: 0.8, y: 0.0, yaw: 0.0}\n";
  const std::string bad = std::string(GIC_EXPERIMENT_BIN) + " --scenes 1 --levels none --planners OR --out " + out +
                          " --robot-config " + bad_file + " > /dev/null 2> " + out + ".err";
  EXPECT_EQ(WEXITSTATUS(std::system(bad.c_str())), 1);
  std::ifstream err(out + ".err");
  const std::string message(std::istreambuf_iterator<char>(err), {});
  EXPECT_NE(message.find("robot_no_limits.yaml: limits"), std::string::npos) << message;
  std::remove(out.c_str());
  std::remove((out + ".err").c_str());
}

TEST(ExperimentSummary, CountsSuccessesPerLevelAndPlanner)
{
  std::vector<RunRecord> rows(4);
  for (int i = 0; i < 4; ++i)
  {
    rows[i].spec = {static_cast<std::uint64_t>(i), Uncertainty::high(), Strategy::kOnlineReplanning};
    rows[i].success = i < 3;
    rows[i].result.outcome = i < 3 ? Outcome::kSucceeded : Outcome::kObjectDropped;
    rows[i].result.elapsed_s = 10.0 * (i + 1);
    rows[i].result.elapsed_papers_s = 100.0 * (i + 1);
  }
  const std::string table = summaryTable(rows);
  EXPECT_NE(table.find("| high | OR | 4 | 75% |"), std::string::npos) << table;
  EXPECT_NE(table.find("20.0 ± 11.3 | 200.0 ± 113.2 |"), std::string::npos) << table;  // 10, 20, 30: mean 20, 1.96 * 10 / sqrt(3)
  rows[0].result.elapsed_papers_s = std::nan("");  // a study from before the accountings
  EXPECT_NE(summaryTable(rows).find("20.0 ± 11.3 | 250.0 ± 98.0 |"), std::string::npos) << summaryTable(rows);
}

}  // namespace
}  // namespace gic
