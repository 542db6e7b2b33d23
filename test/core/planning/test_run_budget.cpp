// The run's budget (run_budget.h): each charging mode charges what it says,
// and every run also gives its elapsed time in the paper's accounting.
#include "replanning_fixtures.h"

#include "grasp_in_clutter/core/planning/run_budget.h"

namespace gic
{
namespace
{

PbstoResult call(int iteration_limit, int rollout_actions)
{
  PbstoResult r;
  r.iteration_limit = iteration_limit;
  r.rollout_actions = rollout_actions;
  return r;
}

TEST(RunBudget, EachModeChargesWhatItSays)
{
  ReplanOptions o;
  o.few_iterations = 1;
  o.charge_per_rollout_action = 0.0015;
  EXPECT_DOUBLE_EQ(RunBudget(100, o).charge(9.0, call(50, 1000)), 1.5);  // the work done
  o.charge_per_rollout_action = 0.0;
  EXPECT_DOUBLE_EQ(RunBudget(100, o).charge(9.0, call(50, 1000)), 9.0);  // the wall time
  o.charge_papers_times = true;
  EXPECT_DOUBLE_EQ(RunBudget(100, o).charge(9.0, call(50, 1000)), 28.0);  // a plan of ManyIter
  EXPECT_DOUBLE_EQ(RunBudget(100, o).charge(9.0, call(1, 1000)), 0.4);   // an update of FewIter
  EXPECT_DOUBLE_EQ(RunBudget(100, o).charge(9.0, call(20, 10)), 28.0);   // a fresh plan: a plan
}

// The paper's elapsed time counts what was waited for after the initial
// plan, at the paper's times, and the robot time; never what overlapped.
TEST(RunBudget, ThePapersAccountingCountsTheWaitedCallsAfterTheFirst)
{
  ReplanOptions o;
  o.few_iterations = 1;
  RunBudget b(100, o);
  b.addPlanning(b.charge(5.0, call(50, 2000)), call(50, 2000));  // the initial plan: 3 s charged
  b.addRobotTime(6.0);
  b.addPlanning(b.charge(0.1, call(1, 40)), call(1, 40));  // an update
  b.addPlanning(b.charge(2.0, call(50, 800)), call(50, 800));  // a plan
  b.addOverlapped(b.charge(0.1, call(1, 40)));
  b.addRobotTime(2.0);
  EXPECT_DOUBLE_EQ(b.planning(), 3.0 + 0.06 + 1.2);
  EXPECT_DOUBLE_EQ(b.overlapped(), 0.06);
  EXPECT_DOUBLE_EQ(b.elapsed(), 3.0 + 0.06 + 1.2 + 8.0);
  EXPECT_DOUBLE_EQ(b.papersElapsedAfterInitialPlan(), 0.4 + 28.0 + 8.0);
}

// A whole NR run: every re-plan is a plan of ManyIter, waited for. Its
// columns add up in both accountings, and charging the paper's times makes
// the two the same.
TEST(RunBudget, ANaiveRunInBothAccountings)
{
  PlannerOptions o = plannerOptions();
  o.replan.many_iterations = 2;
  o.replan.initial_actions = 2;
  o.approach.angles.clear();
  Scene scene = twoObjects();
  scene.objects[1].pose = {0.2, 0.2, 0.0};
  for (bool papers : {false, true})
  {
    o.replan.charge_papers_times = papers;
    Rig s(scene, o);
    const RunResult r = runNaiveReplanning(s.planner, s.world, 1);
    ASSERT_EQ(r.outcome, Outcome::kSucceeded) << r.message;
    ASSERT_GE(r.replans, 1);
    const double robot = r.elapsed_s - r.planning_waited_s;
    EXPECT_NEAR(robot, r.executed_actions * o.pbsto.control_duration, 1e-9);
    EXPECT_NEAR(r.elapsed_papers_s, robot + 28.0 * r.replans, 1e-9);
    EXPECT_NEAR(r.planning_charged_s, r.initial_plan_charged_s + r.planning_waited_s, 1e-9);
    EXPECT_EQ(r.planning_overlapped_s, 0.0);
    if (papers)
    {
      EXPECT_DOUBLE_EQ(r.initial_plan_charged_s, 28.0);
      EXPECT_NEAR(r.elapsed_s, r.elapsed_papers_s, 1e-9);
    }
  }
}

}  // namespace
}  // namespace gic
