// rostest client against the simulated stack (test/ros/stack.test): goals
// through the action, the cancel path, and the base controller's transform
// checked against the simulator's ground truth.
#include <actionlib/client/simple_action_client.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/Twist.h>
#include <grasp_in_clutter/GraspInClutterAction.h>
#include <grasp_in_clutter/GripperVelocity.h>
#include <grasp_in_clutter/WorldState.h>
#include <dirent.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "grasp_in_clutter/core/scene/random_scene.h"
#include "rostest_main.h"
#include "test_support.h"

using grasp_in_clutter::GraspInClutterAction;
using grasp_in_clutter::GraspInClutterGoal;
using grasp_in_clutter::GraspInClutterResult;

namespace
{

using Rig = gic::test::StackRig;
// Each suite's fixture: the rig of an outside client of the stack (test_support.h).
class Stack : public gic::test::StackTest
{
};
class StackBackOff : public gic::test::StackTest
{
};
class StackBusy : public gic::test::StackTest
{
};
class StackCoast : public gic::test::StackTest
{
};
class StackLate : public gic::test::StackTest
{
};
Rig& rig() { return gic::test::StackTest::rig(); }

// One OR goal; `recorded` gets the planner's command stream during it.
GraspInClutterResult runRecorded(std::vector<Rig::Command>& recorded, double time_limit = 120.0)
{
  rig().record(true);
  const GraspInClutterResult r = rig().run(GraspInClutterGoal::ONLINE_REPLANNING, time_limit);
  recorded = rig().takeCommands();
  return r;
}

int offTable(const grasp_in_clutter::WorldState& s)
{
  int n = 0;
  for (const auto& o : s.objects) n += o.off_table;
  return n;
}

TEST_F(Stack, ComesUp)
{
  ASSERT_TRUE(rig().client.waitForServer(ros::Duration(60.0)));
  ASSERT_TRUE(rig().waitFor([] { return rig().scene.inStep(); }, 30.0)) << "the estimator never reported the scene";
}

// The planner, the base controller and the estimator each report on
// /diagnostics (their task names; in one manager they share its node name).
TEST_F(Stack, EveryNodeletReportsOnDiagnostics)
{
  std::mutex m;
  std::set<std::string> seen;
  ros::Subscriber sub = rig().nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 10,
      [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& msg)
      {
        std::lock_guard<std::mutex> lock(m);
        for (const auto& status : msg->status) seen.insert(status.name.substr(status.name.rfind(": ") + 2));
      });
  const auto all = [&]
  {
    std::lock_guard<std::mutex> lock(m);
    return seen.count("planner") && seen.count("base controller") && seen.count("mocap bodies");
  };
  EXPECT_TRUE(rig().waitFor(all, 10.0)) << "not every nodelet reported on /diagnostics";
}

TEST_F(Stack, UnknownTargetIsInvalid)
{
  GraspInClutterGoal goal;
  goal.target = "teapot";
  rig().client.sendGoal(goal);
  ASSERT_TRUE(rig().client.waitForResult(ros::Duration(30.0)));
  const auto r = rig().client.getResult();
  EXPECT_EQ(r->outcome, GraspInClutterResult::INVALID_GOAL);
  EXPECT_NE(r->message.find("teapot"), std::string::npos) << r->message;
  EXPECT_EQ(rig().client.getState(), actionlib::SimpleClientGoalState::ABORTED);
}

// A difficult scene (the LoadScene service's `difficult`) reaches the
// simulator, the estimator and the planner alike: the simulator's target
// stands where the core's difficult scene puts it, behind the wall, and
// the estimator tracks every object.
TEST_F(Stack, LoadsADifficultSceneIntoEveryNode)
{
  ASSERT_EQ(rig().scene.load(80003, "high", true), "");
  gic::RandomSceneOptions difficult;
  difficult.difficult = true;
  const gic::Scene expected = gic::makeRandomScene(80003, difficult);
  const auto truth = rig().groundTruth();
  ASSERT_EQ(truth.objects.size(), expected.objects.size());
  EXPECT_NEAR(truth.objects[0].pose.position.x, expected.objects[0].pose.x, 0.01);
  EXPECT_NEAR(truth.objects[0].pose.position.y, expected.objects[0].pose.y, 0.01);
  EXPECT_GT(truth.objects[0].pose.position.y, 0.1) << "the target is at the back of the table";
  ASSERT_NO_FATAL_FAILURE(rig().reload());
}

// A gripper velocity sent to the base controller moves the simulated gripper
// at that velocity within 5% (the transform and its inverse agree).
TEST_F(Stack, BaseControllerMovesTheGripperAtTheCommandedVelocity)
{
  ASSERT_NO_FATAL_FAILURE(rig().reload());
  const auto before = rig().groundTruth();
  const double vx = 0.03, vy = -0.02, duration = 2.0;
  ros::Rate rate(50);
  const ros::WallTime start = ros::WallTime::now();
  while ((ros::WallTime::now() - start).toSec() < duration)
  {
    grasp_in_clutter::GripperVelocity cmd;
    cmd.header.stamp = ros::Time::now();
    cmd.x_dot = vx;
    cmd.y_dot = vy;
    rig().command_pub.publish(cmd);
    rate.sleep();
  }
  const double elapsed = (ros::WallTime::now() - start).toSec();
  const auto after = rig().groundTruth();
  // The velocity over the interval, discounting the ramp-up of the 2.5 m/s^2 limit (< 20 ms).
  EXPECT_NEAR((after.robot_x - before.robot_x) / elapsed, vx, 0.05 * std::abs(vx));
  EXPECT_NEAR((after.robot_y - before.robot_y) / elapsed, vy, 0.05 * std::abs(vy));
  EXPECT_NEAR(after.robot_rotation, before.robot_rotation, 0.01);
}

TEST_F(Stack, CancelStopsTheBaseWithinHalfASecond)
{
  ASSERT_NO_FATAL_FAILURE(rig().reload());
  ASSERT_TRUE(rig().sendGoalUntil(rig().client, "EXECUTING", 1));
  ASSERT_TRUE(rig().waitFor(
      [&]
      {
        const Rig::Twist t = rig().last();
        return std::hypot(t.vx, t.vy) > 1e-4;
      },
      5.0))
      << "the base never moved";
  rig().client.cancelGoal();
  const ros::WallTime cancelled = ros::WallTime::now();
  const bool zero = rig().waitFor([&] { return rig().zeroSince(cancelled); }, 0.5);
  EXPECT_TRUE(zero) << "cmd_vel not zero 0.5 s after the cancel";
  ASSERT_TRUE(rig().client.waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(rig().client.getState(), actionlib::SimpleClientGoalState::PREEMPTED);
  EXPECT_EQ(rig().client.getResult()->outcome, GraspInClutterResult::PREEMPTED);
}

bool isZero(const grasp_in_clutter::GripperVelocity& v)
{
  return v.x_dot == 0.0 && v.y_dot == 0.0 && v.rotation_dot == 0.0 && v.opening_dot == 0.0;
}

// The planner's command stream from the first move to the last closing of
// the fingers, outside the closings: its largest gap and its zero commands.
// A closing runs from a command that closes the fingers to the next command
// that moves the robot without closing (the re-open of a grasp that held
// nothing); the stop that ends a closing is part of it.
struct StreamStats
{
  double largest_gap = 0.0;
  int zeros = 0, commands = 0;
  int closings = 0;
  bool closed = false;     // the fingers closed in it
  std::string where;       // the largest gap: when, and the commands either side
  std::string first_zero;  // when the first zero command came, and the command before it
};

std::string describe(const grasp_in_clutter::GripperVelocity& v)
{
  std::ostringstream s;
  s << "(" << v.x_dot << ", " << v.y_dot << ", " << v.rotation_dot << ", " << v.opening_dot << ")";
  return s.str();
}

// The index of the first command that moves the robot; size() if none does.
size_t firstMove(const std::vector<Rig::Command>& commands)
{
  size_t first = 0;
  while (first < commands.size() && isZero(commands[first].velocity)) ++first;
  return first;
}

bool closes(const grasp_in_clutter::GripperVelocity& v) { return v.opening_dot < 0.0; }

StreamStats streamOutsideClosings(const std::vector<Rig::Command>& commands)
{
  StreamStats s;
  const size_t first = firstMove(commands);
  size_t last_closing = commands.size();
  for (size_t t = first; t < commands.size(); ++t)
    if (closes(commands[t].velocity)) last_closing = t;
  if (first == commands.size() || last_closing == commands.size()) return s;
  s.closed = true;
  s.commands = static_cast<int>(last_closing - first);
  const auto since_first = [&](size_t t) { return (commands[t].arrived - commands[first].arrived).toSec(); };
  bool closing = false;
  for (size_t t = first + 1; t <= last_closing; ++t)
  {
    const auto& v = commands[t].velocity;
    if (closes(v))
    {
      s.closings += !closing;
      closing = true;
      continue;
    }
    if (closing && isZero(v)) continue;  // the stop that ends the closing
    const bool after_closing = closing;
    closing = false;
    if (after_closing) continue;  // no gap is measured across a closing
    const double gap = (commands[t].arrived - commands[t - 1].arrived).toSec();
    if (gap > s.largest_gap)
    {
      s.largest_gap = gap;
      std::ostringstream w;
      w << since_first(t - 1) << " s after the first move, between " << describe(commands[t - 1].velocity) << " and "
        << describe(v);
      s.where = w.str();
    }
    if (isZero(v) && s.zeros++ == 0)
    {
      std::ostringstream w;
      w << since_first(t) << " s after the first move, after " << describe(commands[t - 1].velocity);
      s.first_zero = w.str();
    }
  }
  return s;
}

constexpr int kLaunchedScene = -1;

// One OR goal on paper scene `seed` (kLaunchedScene: the scene the stack was
// launched with, untouched), recording the command stream; checks that it
// succeeded and that from the first move to the closing the stream never paused.
void graspWithoutPausing(GraspInClutterResult& r, int seed = 3, StreamStats* stats = nullptr,
                         double time_limit = 120.0)
{
  if (seed != kLaunchedScene) ASSERT_NO_FATAL_FAILURE(rig().reload(seed));
  std::vector<Rig::Command> commands;
  const ros::WallTime sent = ros::WallTime::now();
  r = runRecorded(commands, time_limit);
  const double wall = (ros::WallTime::now() - sent).toSec();
  EXPECT_EQ(r.outcome, GraspInClutterResult::SUCCEEDED) << r.message;
  EXPECT_EQ(rig().client.getState(), actionlib::SimpleClientGoalState::SUCCEEDED);
  EXPECT_EQ(offTable(rig().groundTruth()), 0);
  EXPECT_GE(r.replans, 1u) << "no re-plan: the stream test shows nothing";
  const StreamStats s = streamOutsideClosings(commands);
  EXPECT_GT(s.commands, 0) << "the planner never moved the robot";
  EXPECT_TRUE(s.closed) << "the fingers never closed";
  EXPECT_LT(s.largest_gap, 0.1) << "at " << s.where << ", over " << s.commands << " commands and " << r.replans
                                << " re-plans (" << r.late_replans << " late)";
  EXPECT_EQ(s.zeros, 0) << "the first at " << s.first_zero;
  // The base controller's /cmd_vel over the same span (its 50 Hz timer, at
  // normal priority); the Ridgeback's own controller zeroes a twist older
  // than 0.25 s (sim_world's cmd_timeout).
  const size_t first = firstMove(commands);
  const double twist_gap =
      first < commands.size() ? rig().largestTwistGap(commands[first].arrived, commands.back().arrived) : 0.0;
  EXPECT_LT(twist_gap, 0.25) << "/cmd_vel paused for longer than the base driver's timeout";
  std::cout << "command stream: largest gap " << s.largest_gap << " s (at " << s.where << ") over " << s.commands << " commands (" << s.zeros
            << " zero), /cmd_vel largest gap " << twist_gap << " s, " << r.replans << " re-plans (" << r.late_replans << " late, " << r.fresh_plans
            << " fresh), goal to result " << wall << " s wall" << std::endl;
  if (stats) *stats = s;
}

// Overlapped re-planning (the planner's ~overlap, on by default): from the
// first move to the first closing of the fingers, the command stream never
// pauses for a re-plan: no gap over 0.1 s, no zero command.
TEST_F(Stack, GraspsWithOnlineReplanningWithoutPausingTheCommandStream)
{
  GraspInClutterResult r;
  graspWithoutPausing(r);
}

// Run by backoff.test and busy.test only, on a scene in which every approach
// meets clutter before the target, with the gripper jammed for the first
// closing, so that OR plans afresh at least once whatever the timing: after
// the grasp that held nothing it re-opens, backs off and plans afresh. Each
// fresh plan is made while its back-off runs (replan.overlap), so that the
// stream never pauses for it, even beside a competing load.
// The goal may back off many times on this scene before it holds the
// target (16-69 s here, over 120 s once in CI): what is tested is the stream.
constexpr double kBackOffTimeLimit = 300.0;

void backOffWithoutPausing()
{
  std_msgs::Bool jam;
  jam.data = true;
  rig().jam_pub.publish(jam);
  // Freed once the first closing is over: at the first command after it
  // that does not close the fingers (the re-open).
  std::thread free_gripper(
      []
      {
        const bool reopened = rig().waitFor(
            []
            {
              std::lock_guard<std::mutex> lock(rig().mutex);
              bool closed = false;
              for (const auto& c : rig().commands)
              {
                if (closes(c.velocity)) closed = true;
                else if (closed && !isZero(c.velocity)) return true;
              }
              return false;
            },
            kBackOffTimeLimit + 30.0);
        std_msgs::Bool free;
        free.data = false;
        rig().jam_pub.publish(free);
        EXPECT_TRUE(reopened) << "the jammed closing was never followed by a re-open";
      });
  GraspInClutterResult r;
  StreamStats s;
  graspWithoutPausing(r, kLaunchedScene, &s, kBackOffTimeLimit);
  free_gripper.join();
  EXPECT_GE(s.closings, 2) << "the jammed closing and the one that held";
  EXPECT_GE(r.fresh_plans, 1u) << "the goal never planned afresh: the test shows nothing";
}

TEST_F(StackBackOff, PlansAfreshWhileBackingOffWithoutPausingTheCommandStream) { backOffWithoutPausing(); }

// The CPU seconds used so far by every process called `name` (/proc/*/stat).
double cpuSecondsOf(const std::string& name)
{
  double total = 0.0;
  DIR* proc = opendir("/proc");
  while (dirent* entry = proc ? readdir(proc) : nullptr)
  {
    if (!std::isdigit(static_cast<unsigned char>(entry->d_name[0]))) continue;
    std::ifstream stat(std::string("/proc/") + entry->d_name + "/stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const size_t open = line.find('('), close = line.rfind(')');
    if (open == std::string::npos || close == std::string::npos || line.substr(open + 1, close - open - 1) != name)
      continue;
    std::istringstream rest(line.substr(close + 2));
    std::string field;
    long long utime = 0, stime = 0;
    for (int i = 3; i <= 15 && rest >> field; ++i)
    {
      if (i == 14) utime = std::stoll(field);
      if (i == 15) stime = std::stoll(field);
    }
    total += static_cast<double>(utime + stime) / sysconf(_SC_CLK_TCK);
  }
  if (proc) closedir(proc);
  return total;
}

// Run by busy.test only: the same, beside busy.test's competing load (a
// 2-thread study), which must be alive and busy throughout, or the test
// shows nothing.
TEST_F(StackBusy, PlansAfreshWhileBackingOffBesideALiveLoad)
{
  const double load_before = cpuSecondsOf("experiment");
  const ros::WallTime start = ros::WallTime::now();
  backOffWithoutPausing();
  const double cores = (cpuSecondsOf("experiment") - load_before) / (ros::WallTime::now() - start).toSec();
  std::cout << "competing load: " << cores << " cores on average during the goal" << std::endl;
  EXPECT_GE(cores, 0.5) << "the competing load was not running (competing_load.sh)";
}

// Run by late.test only, whose planner observes 1 ms before each action's
// end, too late for any re-plan: every overlapped re-plan is late, the old
// plan's next control (or, none left, a straight step) follows at each
// boundary, and the stream still never pauses or stops.
TEST_F(StackLate, LateReplansLetThePlanInForceRunOnWithoutPausing)
{
  GraspInClutterResult r;
  ASSERT_NO_FATAL_FAILURE(graspWithoutPausing(r));
  EXPECT_GE(r.late_replans, 1u);
}

// Run by coast.test only: every re-plan is late and outlasts the 10 ms coast
// limit, as a hung planner would. The command stream then zeroes at once
// (within two command periods of the last command, never silent first), and
// when the planner comes back the goal goes on to an end.
TEST_F(StackCoast, AReplanOutlastingTheCoastLimitZeroesTheStreamAtOnce)
{
  ASSERT_NO_FATAL_FAILURE(rig().reload());
  std::vector<Rig::Command> commands;
  const ros::WallTime sent = ros::WallTime::now();
  const auto r = runRecorded(commands);
  EXPECT_NE(r.outcome, GraspInClutterResult::NO_STATE) << r.message;
  EXPECT_GE(r.late_replans, 1u) << r.message;
  int zeros = 0;
  for (size_t t = firstMove(commands) + 1; t < commands.size() && commands[t].velocity.opening_dot >= 0.0; ++t)
  {
    if (!isZero(commands[t].velocity) || isZero(commands[t - 1].velocity)) continue;
    ++zeros;
    EXPECT_LT((commands[t].arrived - commands[t - 1].arrived).toSec(), 0.1)
        << "the stream fell silent before it zeroed, " << (commands[t].arrived - sent).toSec() << " s in";
  }
  EXPECT_GE(zeros, 1) << "no zero command while re-plans outlasted the coast limit (" << r.replans << " re-plans, "
                      << r.late_replans << " late)";
  std::cout << "coast limit: " << zeros << " zeroed pauses, " << r.replans << " re-plans (" << r.late_replans
            << " late), outcome " << int(r.outcome) << std::endl;
}

// A cancel while an overlapped re-plan is in flight (the feedback says
// REPLANNING after the first action) still zeroes /cmd_vel within 0.5 s.
TEST_F(Stack, CancelDuringAReplanStopsTheBaseWithinHalfASecond)
{
  ASSERT_NO_FATAL_FAILURE(rig().reload());
  ASSERT_TRUE(rig().sendGoalUntil(rig().client, "REPLANNING", 1)) << "no re-plan after the first move";
  rig().client.cancelGoal();
  const ros::WallTime cancelled = ros::WallTime::now();
  const bool zero = rig().waitFor([&] { return rig().zeroSince(cancelled); }, 0.5);
  EXPECT_TRUE(zero) << "cmd_vel not zero 0.5 s after the cancel";
  ASSERT_TRUE(rig().client.waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(rig().client.getState(), actionlib::SimpleClientGoalState::PREEMPTED);
}

TEST_F(Stack, GraspsWithNaiveReplanning)
{
  ASSERT_NO_FATAL_FAILURE(rig().reload());
  const auto r = rig().run(GraspInClutterGoal::NAIVE_REPLANNING);
  EXPECT_EQ(r.outcome, GraspInClutterResult::SUCCEEDED) << r.message;
  EXPECT_EQ(offTable(rig().groundTruth()), 0);
}

// The e-stop while an overlapped re-plan is in flight: /cmd_vel and the
// planner's own command stream are zero within 0.5 s, and the goal ends
// E_STOPPED.
TEST_F(Stack, EStopDuringAReplanZeroesTheCommandStreamWithinHalfASecond)
{
  ASSERT_NO_FATAL_FAILURE(rig().reload());
  ASSERT_TRUE(rig().sendGoalUntil(rig().client, "REPLANNING", 1)) << "no re-plan after the first move";
  rig().record(true);
  std_msgs::Bool press;
  press.data = true;
  const ros::WallTime pressed = ros::WallTime::now();
  rig().estop_pub.publish(press);
  const bool zero = rig().waitFor(
      [&]
      {
        if (!rig().zeroSince(pressed)) return false;
        std::lock_guard<std::mutex> l(rig().mutex);
        return !rig().commands.empty() && isZero(rig().commands.back().velocity);
      },
      0.5);
  EXPECT_TRUE(zero) << "cmd_vel or the planner's gripper_velocity not zero 0.5 s after the e-stop";
  ASSERT_TRUE(rig().client.waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(rig().client.getResult()->outcome, GraspInClutterResult::E_STOPPED);
  rig().record(false);
  press.data = false;  // the last test: nothing after it needs the release to have arrived
  rig().estop_pub.publish(press);
}

}  // namespace

int main(int argc, char** argv) { return gic::test::runRostests(argc, argv, "test_stack"); }
