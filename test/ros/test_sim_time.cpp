// The simulated stack on the simulator's clock (test/ros/sim_time.test:
// use_sim_time, speedup 2): /clock comes from the simulator and runs about
// twice as fast as the wall clock, and a goal still grasps the target.
#include <actionlib/client/simple_action_client.h>
#include <grasp_in_clutter/GraspInClutterAction.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cstdio>

#include "rostest_main.h"
#include "test_support.h"

using grasp_in_clutter::GraspInClutterAction;
using grasp_in_clutter::GraspInClutterGoal;
using grasp_in_clutter::GraspInClutterResult;
using Client = actionlib::SimpleActionClient<GraspInClutterAction>;

namespace
{

TEST(SimTime, TheSimulatorIsTheClockAtTheSpeedup)
{
  ASSERT_TRUE(ros::Time::isSimTime());
  ASSERT_TRUE(gic::test::waitFor([] { return !ros::Time::now().isZero(); }, 30.0)) << "no /clock";
  const ros::Time sim0 = ros::Time::now();
  const ros::WallTime wall0 = ros::WallTime::now();
  ros::WallDuration(3.0).sleep();  // a measuring window
  const double ratio = (ros::Time::now() - sim0).toSec() / (ros::WallTime::now() - wall0).toSec();
  // 2 asked; the physics may fall behind on a loaded 2-core machine.
  EXPECT_GT(ratio, 1.2);
  EXPECT_LT(ratio, 2.3);
}

TEST(SimTime, AGoalGraspsOnSimTime)
{
  ros::NodeHandle nh;
  gic::test::SceneSync scene(nh);
  Client client("grasp_in_clutter", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(60.0)));
  ASSERT_TRUE(gic::test::waitFor([&] { return scene.inStep(); }, 30.0)) << "the estimator never reported the scene";
  GraspInClutterGoal goal;
  goal.target = "target";
  goal.time_limit = ros::Duration(120.0);
  const ros::Time start = ros::Time::now();
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(150.0)));
  EXPECT_EQ(client.getResult()->outcome, GraspInClutterResult::SUCCEEDED) << client.getResult()->message;
  std::printf("sim time: SUCCEEDED after %.1f s of sim time\n", (ros::Time::now() - start).toSec());
}

}  // namespace

int main(int argc, char** argv) { return gic::test::runRostests(argc, argv, "test_sim_time"); }
