// Faults against the simulated stack: the e-stop, a second goal, the
// robot's mocap stream lost for a while or for good, and bad commands to the
// base controller. Each checks what reaches /cmd_vel and how the goal ends.
#include <actionlib/client/action_client.h>
#include <actionlib/client/simple_action_client.h>
#include <geometry_msgs/Twist.h>
#include <grasp_in_clutter/GraspInClutterAction.h>
#include <grasp_in_clutter/GripperVelocity.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/String.h>

#include <atomic>
#include <cmath>
#include <deque>
#include <mutex>

#include "rostest_main.h"
#include "test_support.h"

using grasp_in_clutter::GraspInClutterAction;
using grasp_in_clutter::GraspInClutterGoal;
using grasp_in_clutter::GraspInClutterResult;
using State = actionlib::SimpleClientGoalState;

namespace
{

using Rig = gic::test::StackRig;
using Twist = Rig::Twist;
using gic::test::Client;
// Each suite's fixture: the rig of an outside client of the stack (test_support.h).
class Faults : public gic::test::StackTest
{
};
Rig& rig() { return gic::test::StackTest::rig(); }

TEST_F(Faults, ComesUp)
{
  ASSERT_TRUE(rig().client.waitForServer(ros::Duration(60.0)));
}

TEST_F(Faults, EStopEndsTheGoalAndHoldsZeroUntilReleased)
{
  ASSERT_NO_FATAL_FAILURE(rig().reload());
  ASSERT_NO_FATAL_FAILURE(rig().startGoal(rig().client));
  std_msgs::Bool press;
  press.data = true;
  const ros::WallTime pressed = ros::WallTime::now();
  rig().estop_pub.publish(press);
  EXPECT_TRUE(rig().waitFor([&] { return rig().zeroSince(pressed); }, 0.5)) << "cmd_vel not zero 0.5 s after the e-stop";
  ASSERT_TRUE(rig().client.waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(rig().client.getState(), State::ABORTED);
  EXPECT_EQ(rig().client.getResult()->outcome, GraspInClutterResult::E_STOPPED);
  EXPECT_NE(rig().client.getResult()->message.find("e-stop"), std::string::npos);
  // A goal while it is pressed ends at once; commands sent by hand move nothing.
  GraspInClutterGoal goal;
  goal.target = "target";
  rig().client.sendGoal(goal);
  ASSERT_TRUE(rig().client.waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(rig().client.getResult()->outcome, GraspInClutterResult::E_STOPPED);
  for (int i = 0; i < 20; ++i)
  {
    grasp_in_clutter::GripperVelocity cmd;
    cmd.header.stamp = ros::Time::now();
    cmd.x_dot = 0.05;
    rig().command_pub.publish(cmd);
    ros::WallDuration(0.02).sleep();
  }
  EXPECT_FALSE(rig().moving());
  press.data = false;
  rig().estop_pub.publish(press);
  ros::WallDuration(0.2).sleep();
}

TEST_F(Faults, ASecondGoalPreemptsTheFirst)
{
  ASSERT_NO_FATAL_FAILURE(rig().reload());
  ASSERT_NO_FATAL_FAILURE(rig().startGoal(rig().client));
  GraspInClutterGoal goal;
  goal.target = "target";
  rig().second.sendGoal(goal);
  ASSERT_TRUE(rig().client.waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(rig().client.getState(), State::PREEMPTED);
  EXPECT_EQ(rig().client.getResult()->outcome, GraspInClutterResult::PREEMPTED);
  ASSERT_TRUE(rig().second.waitForResult(ros::Duration(120.0)));
  EXPECT_EQ(rig().second.getResult()->outcome, GraspInClutterResult::SUCCEEDED) << rig().second.getResult()->message;
}

TEST_F(Faults, RobotOccludedBrieflyPausesThenResumes)
{
  ASSERT_NO_FATAL_FAILURE(rig().reload());
  ASSERT_NO_FATAL_FAILURE(rig().startGoal(rig().client));
  const ros::WallTime occluded = ros::WallTime::now();
  rig().occlude("ridgeback");
  // The estimator marks the base stale after 0.25 s; the base controller then gives zero.
  EXPECT_TRUE(rig().waitFor([&] { return rig().zeroSince(occluded + ros::WallDuration(0.3)); }, 1.0))
      << "cmd_vel not zero after the robot's stream stopped";
  ros::WallDuration(1.0).sleep();
  EXPECT_FALSE(rig().moving());
  rig().occlude("-ridgeback");
  ASSERT_TRUE(rig().client.waitForResult(ros::Duration(120.0)));
  EXPECT_EQ(rig().client.getResult()->outcome, GraspInClutterResult::SUCCEEDED) << rig().client.getResult()->message;
}

TEST_F(Faults, RobotLostForGoodEndsNoStateNamingTheBody)
{
  ASSERT_NO_FATAL_FAILURE(rig().reload());
  ASSERT_NO_FATAL_FAILURE(rig().startGoal(rig().client));
  rig().occlude("ridgeback");
  ASSERT_TRUE(rig().client.waitForResult(ros::Duration(30.0)));
  EXPECT_EQ(rig().client.getState(), State::ABORTED);
  EXPECT_EQ(rig().client.getResult()->outcome, GraspInClutterResult::NO_STATE);
  EXPECT_NE(rig().client.getResult()->message.find("ridgeback"), std::string::npos) << rig().client.getResult()->message;
  EXPECT_FALSE(rig().moving());
  rig().occlude("");
}

TEST_F(Faults, AnOccludedObjectIsPlannedWithItsLastPoseAndReported)
{
  ASSERT_NO_FATAL_FAILURE(rig().reload());
  std::atomic<bool> reported{false};
  GraspInClutterGoal goal;
  goal.target = "target";
  rig().occlude("object_1");
  rig().client.sendGoal(goal, Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
                       [&](const grasp_in_clutter::GraspInClutterFeedbackConstPtr& f)
                       {
                         for (const auto& name : f->stale_objects)
                           if (name == "object_1") reported = true;
                       });
  ASSERT_TRUE(rig().client.waitForResult(ros::Duration(120.0)));
  rig().occlude("");
  EXPECT_TRUE(reported.load());
  EXPECT_EQ(rig().client.getResult()->outcome, GraspInClutterResult::SUCCEEDED) << rig().client.getResult()->message;
}

TEST_F(Faults, ATimeLimitThatRunsOutEndsTimedOut)
{
  ASSERT_NO_FATAL_FAILURE(rig().reload());
  GraspInClutterGoal goal;
  goal.target = "target";
  goal.time_limit = ros::Duration(1.5);
  rig().client.sendGoal(goal);
  ASSERT_TRUE(rig().client.waitForResult(ros::Duration(30.0)));
  EXPECT_EQ(rig().client.getState(), State::ABORTED);
  EXPECT_EQ(rig().client.getResult()->outcome, GraspInClutterResult::TIMED_OUT);
  EXPECT_NE(rig().client.getResult()->message.find("1.5 s"), std::string::npos) << rig().client.getResult()->message;
  EXPECT_TRUE(rig().waitFor([] { return !rig().moving(); }, 0.5));
}

// The gripper jammed open: the target reaches the pre-grasp region, closing
// moves no finger, the planner re-opens, backs off and tries once more
// (replan.grasp_attempts 2), then the goal ends NOT_HELD with the robot stopped.
TEST_F(Faults, AGraspThatHoldsNothingEndsNotHeld)
{
  ASSERT_NO_FATAL_FAILURE(rig().reload());
  std_msgs::Bool jam;
  jam.data = true;
  rig().jam_pub.publish(jam);
  std::atomic<int> graspings{0};
  std::string last_phase;
  GraspInClutterGoal goal;
  goal.target = "target";
  rig().client.sendGoal(goal, Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
                       [&](const grasp_in_clutter::GraspInClutterFeedbackConstPtr& f)
                       {
                         if (f->phase == "GRASPING" && last_phase != "GRASPING") ++graspings;
                         last_phase = f->phase;
                       });
  ASSERT_TRUE(rig().client.waitForResult(ros::Duration(150.0)));
  jam.data = false;
  rig().jam_pub.publish(jam);
  EXPECT_EQ(rig().client.getState(), State::ABORTED);
  EXPECT_EQ(rig().client.getResult()->outcome, GraspInClutterResult::NOT_HELD) << rig().client.getResult()->message;
  EXPECT_FALSE(rig().client.getResult()->grasped);
  EXPECT_NE(rig().client.getResult()->message.find("does not hold"), std::string::npos)
      << rig().client.getResult()->message;
  EXPECT_EQ(graspings.load(), 2);
  EXPECT_TRUE(rig().waitFor([] { return !rig().moving(); }, 0.5));
}

// No goal is active; commands go straight to the base controller.
TEST_F(Faults, BaseControllerLimitsAnyInput)
{
  ASSERT_NO_FATAL_FAILURE(rig().reload());
  auto send = [&](double vx, double vy)
  {
    grasp_in_clutter::GripperVelocity cmd;
    cmd.header.stamp = ros::Time::now();
    cmd.x_dot = vx;
    cmd.y_dot = vy;
    rig().command_pub.publish(cmd);
  };
  // NaN: ignored, the base stays at zero.
  for (int i = 0; i < 10; ++i, ros::WallDuration(0.02).sleep()) send(std::nan(""), 0.0);
  EXPECT_FALSE(rig().moving());
  // Far too large, then flipping sign at every message: speed <= 1.1 m/s,
  // change between outputs <= 2.5 m/s^2 over their interval.
  const ros::WallTime start = ros::WallTime::now();
  for (int i = 0; i < 60; ++i, ros::WallDuration(0.02).sleep()) send(i < 30 ? 10.0 : (i % 2 ? 5.0 : -5.0), 0.0);
  send(0.0, 0.0);
  std::vector<Twist> seen;
  {
    std::lock_guard<std::mutex> lock(rig().mutex);
    for (const Twist& t : rig().twists)
      if (t.at > start) seen.push_back(t);
  }
  ASSERT_GT(seen.size(), 40u);
  double fastest = 0.0;
  for (size_t i = 0; i < seen.size(); ++i)
  {
    fastest = std::max(fastest, std::hypot(seen[i].vx, seen[i].vy));
    EXPECT_LE(std::hypot(seen[i].vx, seen[i].vy), 1.1 + 1e-9);
    if (i > 0 && !(seen[i].vx == 0.0 && seen[i].vy == 0.0))  // stopping is not rate limited
    {
      const double dt = (seen[i].at - seen[i - 1].at).toSec();
      // The controller's own period is 20 ms; allow for delivery jitter.
      EXPECT_LE(std::abs(seen[i].vx - seen[i - 1].vx), 2.5 * 0.02 + 1e-9) << "dt " << dt;
    }
  }
  EXPECT_GT(fastest, 0.3);  // it did speed up under the large command
  // No command for cmd_timeout: zero.
  const ros::WallTime quiet = ros::WallTime::now();
  EXPECT_TRUE(rig().waitFor([&] { return rig().zeroSince(quiet + ros::WallDuration(0.25)); }, 0.6));
}

// Goals at 10 Hz for 10 s: each preempts the one before; every one ends
// with a definite state, and the server still serves a goal afterwards.
TEST_F(Faults, AGoalStormLeavesEveryGoalWithAnOutcome)
{
  ASSERT_NO_FATAL_FAILURE(rig().reload());
  actionlib::ActionClient<GraspInClutterAction> storm("grasp_in_clutter");
  ASSERT_TRUE(storm.waitForActionServerToStart(ros::Duration(10.0)));
  std::vector<actionlib::ClientGoalHandle<GraspInClutterAction>> handles;
  GraspInClutterGoal goal;
  goal.target = "target";
  ros::WallRate rate(10.0);
  for (int i = 0; i < 100; ++i, rate.sleep()) handles.push_back(storm.sendGoal(goal));
  handles.back().cancel();
  auto done = [&]
  {
    for (auto& h : handles)
      if (h.getCommState() != actionlib::CommState::DONE) return false;
    return true;
  };
  EXPECT_TRUE(rig().waitFor(done, 20.0)) << "some goals never ended";
  int preempted = 0;
  for (auto& h : handles)
  {
    const auto state = h.getTerminalState();
    EXPECT_TRUE(state == actionlib::TerminalState::PREEMPTED || state == actionlib::TerminalState::RECALLED ||
                state == actionlib::TerminalState::SUCCEEDED)
        << state.toString();
    preempted += state == actionlib::TerminalState::PREEMPTED || state == actionlib::TerminalState::RECALLED;
  }
  EXPECT_GE(preempted, 99);
  EXPECT_TRUE(rig().waitFor([] { return !rig().moving(); }, 1.0));
  // Still responsive: an invalid goal gets its answer at once.
  GraspInClutterGoal bad;
  bad.target = "nothing";
  rig().client.sendGoal(bad);
  ASSERT_TRUE(rig().client.waitForResult(ros::Duration(5.0)));
  EXPECT_EQ(rig().client.getResult()->outcome, GraspInClutterResult::INVALID_GOAL);
}

TEST_F(Faults, ThePlannerGoingAwayMidGoalLeavesTheBaseAtZero)
{
  ASSERT_NO_FATAL_FAILURE(rig().reload());
  ASSERT_NO_FATAL_FAILURE(rig().startGoal(rig().client));
  // Shut the planner's loader down while it executes: the manager unloads
  // the nodelet. (rosservice cannot call unload_nodelet here: Debian ships no
  // Python type for nodelet/NodeletUnload.)
  ASSERT_EQ(std::system("rosnode kill /planner > /dev/null 2>&1"), 0);
  const ros::WallTime gone = ros::WallTime::now();
  EXPECT_TRUE(rig().waitFor([&] { return rig().zeroSince(gone) && !rig().moving(); }, 1.5))
      << "cmd_vel not zero after the planner went away";
  ros::WallDuration(0.5).sleep();
  EXPECT_FALSE(rig().moving());
}

}  // namespace

int main(int argc, char** argv) { return gic::test::runRostests(argc, argv, "test_faults"); }
