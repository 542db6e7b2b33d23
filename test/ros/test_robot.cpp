// robot.launch, unchanged, against the emulated drivers
// (launch/emulated_drivers.launch): a goal grasps and holds the target with
// either mocap naming, and each fault the drivers' interfaces can show ends
// the goal with a message that names its cause, with /cmd_vel zero within
// 0.5 s. Like an outside client, it uses only the action, /cmd_vel,
// /sim_world/ground_truth and the emulator's fault topics. The .test files
// pick the tests with --gtest_filter.
#include <grasp_in_clutter/GraspInClutterAction.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Int8.h>
#include <std_msgs/Float64.h>
#include <std_msgs/String.h>
#include <std_msgs/UInt8.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>

#include "rostest_main.h"
#include "test_support.h"

using grasp_in_clutter::GraspInClutterResult;
using State = actionlib::SimpleClientGoalState;

namespace
{

using Rig = gic::test::StackRig;
// Each suite's fixture: the rig of an outside client of the stack (test_support.h).
class RobotLaunch : public gic::test::StackTest
{
};
Rig& rig() { return gic::test::StackTest::rig(); }

// In the ground truth: the target near the gripper (the grasp point lies
// ahead of the palm centre) and the fingers closed on it, not on air: the
// opening at least half the target's narrowest width.
::testing::AssertionResult targetBetweenTheFingers()
{
  const grasp_in_clutter::WorldState truth = rig().groundTruth();
  for (const auto& o : truth.objects)
  {
    if (o.name != "target") continue;
    const double distance = std::hypot(o.pose.position.x - truth.robot_x, o.pose.position.y - truth.robot_y);
    const double width = o.shape == o.CYLINDER ? 2 * o.dimensions[0] : std::min(o.dimensions[0], o.dimensions[1]);
    if (distance < 0.08 && truth.gripper_opening > 0.5 * width) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "the target is " << distance << " m from the palm centre, the opening "
                                         << truth.gripper_opening << " m for a target " << width << " m wide";
  }
  return ::testing::AssertionFailure() << "no target in the ground truth";
}

bool estopPressed()
{
  const auto m = ros::topic::waitForMessage<std_msgs::Bool>("e_stop", ros::Duration(0.2));
  return m && m->data;
}

void release()
{
  std_msgs::Bool m;
  m.data = false;
  rig().estop_pub.publish(m);
  ASSERT_TRUE(rig().waitFor([] { return !estopPressed(); }, 5.0)) << "the e-stop did not release";
}

// Starts a goal, injects a fault once the base moves, and checks the goal
// ends E_STOPPED naming `cause`, with /cmd_vel zero within 0.5 s of the press.
void faultEndsTheGoal(const std::function<void()>& inject, const std::string& cause)
{
  ASSERT_TRUE(rig().client.waitForServer(ros::Duration(60.0)));
  // The press is the e-stop reason that names this cause: each presser's
  // latched last message (an earlier fault's press, which may arrive late)
  // names another.
  ros::WallTime pressed;
  ros::Subscriber press_sub = rig().nh.subscribe<std_msgs::String>(
      "e_stop_reason", 10,
      [&](const std_msgs::String::ConstPtr& m)
      {
        if (m->data.find(cause) != std::string::npos) pressed = ros::WallTime::now();
      });
  ASSERT_NO_FATAL_FAILURE(rig().startGoal(rig().client));
  const ros::WallTime injected = ros::WallTime::now();
  inject();
  ASSERT_TRUE(rig().waitFor([&] { return !pressed.isZero(); }, 5.0)) << "nothing pressed the e-stop for " << cause;
  EXPECT_TRUE(rig().waitFor([&] { return rig().zeroSince(pressed); }, 0.5))
      << "cmd_vel not zero 0.5 s after the press, " << (pressed - injected).toSec() << " s after the injection";
  ASSERT_TRUE(rig().client.waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(rig().client.getState(), State::ABORTED);
  const auto result = rig().client.getResult();
  EXPECT_EQ(result->outcome, GraspInClutterResult::E_STOPPED) << result->message;
  EXPECT_NE(result->message.find(cause), std::string::npos) << result->message;
  ros::WallDuration(0.5).sleep();
  EXPECT_FALSE(rig().moving()) << "the base moves with the e-stop pressed";
}

// Through the drivers' frames, names and pivots, the estimator's world
// state is the simulator's: the robot within 1 mm, each object within 5 cm
// (the planning scene's sizes differ from the truth's at low uncertainty).
TEST_F(RobotLaunch, TheWorldStateIsTheGroundTruth)
{
  EXPECT_TRUE(rig().waitFor([] { return rig().scene.inStep(); }, 30.0))
      << "the estimator's world state never matched the ground truth";
}

// With the drivers broadcasting their own tf (world -> <rigid body>, as
// emulated_drivers.launch's mocap_tf does by default), no frame has two
// parents: the stack's frames hang off its table under its prefix.
TEST_F(RobotLaunch, EveryFrameHasOneParent)
{
  std::mutex mutex;
  std::map<std::string, std::set<std::string>> parents;  // child -> every parent heard
  const auto take = [&](const tf2_msgs::TFMessage::ConstPtr& m)
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& t : m->transforms) parents[t.child_frame_id].insert(t.header.frame_id);
  };
  ros::Subscriber tf = rig().nh.subscribe<tf2_msgs::TFMessage>("/tf", 100, take);
  ros::Subscriber tf_static = rig().nh.subscribe<tf2_msgs::TFMessage>("/tf_static", 10, take);
  const auto heard = [&](const std::string& frame)
  {
    std::lock_guard<std::mutex> lock(mutex);
    return parents.count(frame) > 0;
  };
  ASSERT_TRUE(rig().waitFor([&] { return heard("target") && heard("table") && heard("gic/target"); }, 30.0))
      << "the drivers' frames (target, table) or the stack's (gic/target) never came on tf";
  ros::WallDuration(1.0).sleep();  // a window of 120 mocap frames and 50 world states: every publisher heard
  std::lock_guard<std::mutex> lock(mutex);
  for (const auto& [child, of] : parents)
  {
    std::string names;
    for (const std::string& p : of) names += " '" + p + "'";
    EXPECT_EQ(of.size(), 1u) << "frame '" << child << "' has parents" << names;
  }
  EXPECT_EQ(parents["gic/target"], std::set<std::string>{"gic/table"});
  EXPECT_EQ(parents["gic/gripper"], std::set<std::string>{"gic/table"});
  EXPECT_EQ(parents["gic/table"], std::set<std::string>{"world"});
}

TEST_F(RobotLaunch, GraspsAndHoldsTheTarget)
{
  ASSERT_TRUE(rig().client.waitForServer(ros::Duration(60.0)));
  ASSERT_TRUE(rig().waitFor([] { return rig().scene.inStep(); }, 30.0)) << "the world state is not the ground truth";
  const GraspInClutterResult r = rig().run(0);
  EXPECT_EQ(r.outcome, GraspInClutterResult::SUCCEEDED) << r.message;
  EXPECT_TRUE(r.grasped);
  EXPECT_TRUE(r.object_detected) << "the Robotiq's gOBJ never reported the target between the fingers";
  EXPECT_TRUE(targetBetweenTheFingers());
  // Held: still between the fingers a second later, and the base at rest.
  ros::WallDuration(1.0).sleep();
  EXPECT_TRUE(targetBetweenTheFingers());
  EXPECT_FALSE(rig().moving());
}

TEST_F(RobotLaunch, AnArmThatDriftsEndsTheGoal)
{
  ros::Publisher drift = rig().nh.advertise<std_msgs::Float64>("emulator/arm_drift", 1, true);
  std_msgs::Float64 rate;
  rate.data = 0.05;  // rad/s: past the 0.02 rad tolerance in 0.4 s
  ASSERT_NO_FATAL_FAILURE(faultEndsTheGoal([&] { drift.publish(rate); }, "shoulder_pan_joint"));
  rate.data = 0.0;  // back at the hold pose
  drift.publish(rate);
  ros::WallDuration(0.5).sleep();
  ASSERT_NO_FATAL_FAILURE(release());
}

TEST_F(RobotLaunch, AStoppedRobotProgramEndsTheGoal)
{
  ros::Publisher program = rig().nh.advertise<std_msgs::Bool>("emulator/program_running", 1, true);
  std_msgs::Bool running;
  running.data = false;
  ASSERT_NO_FATAL_FAILURE(faultEndsTheGoal([&] { program.publish(running); }, "program"));
  running.data = true;
  program.publish(running);
  ros::WallDuration(0.5).sleep();
  ASSERT_NO_FATAL_FAILURE(release());
}

// ur_robot_driver keeps robot_program_running true through a protective
// stop; its safety_mode says it.
TEST_F(RobotLaunch, AProtectiveStopEndsTheGoalNamingIt)
{
  ros::Publisher safety = rig().nh.advertise<std_msgs::Int8>("emulator/safety_mode", 1, true);
  std_msgs::Int8 mode;
  mode.data = 3;
  ASSERT_NO_FATAL_FAILURE(faultEndsTheGoal([&] { safety.publish(mode); }, "PROTECTIVE_STOP"));
  mode.data = 1;
  safety.publish(mode);
  ros::WallDuration(0.5).sleep();
  ASSERT_NO_FATAL_FAILURE(release());
}

// Paused on the teach pendant, the program still runs for ur_robot_driver
// (robot_program_running true); its speed scaling falls to 0.
TEST_F(RobotLaunch, APausedProgramEndsTheGoalNamingIt)
{
  ros::Publisher paused = rig().nh.advertise<std_msgs::Bool>("emulator/program_paused", 1, true);
  std_msgs::Bool m;
  m.data = true;
  ASSERT_NO_FATAL_FAILURE(faultEndsTheGoal([&] { paused.publish(m); }, "paused"));
  m.data = false;
  paused.publish(m);
  ros::WallDuration(0.5).sleep();
  ASSERT_NO_FATAL_FAILURE(release());
}

// The arm's driver dies while the Ridgeback's wheel joints still come on
// /joint_states: the arm monitor's timeout still runs out.
TEST_F(RobotLaunch, ADeadArmDriverEndsTheGoalThoughTheWheelsStillReport)
{
  ros::Publisher arm = rig().nh.advertise<std_msgs::Bool>("emulator/arm_joint_states", 1, true);
  std_msgs::Bool on;
  on.data = false;
  ASSERT_NO_FATAL_FAILURE(faultEndsTheGoal([&] { arm.publish(on); }, "no joint states from the arm"));
  on.data = true;
  arm.publish(on);
  ros::WallDuration(1.0).sleep();
  ASSERT_NO_FATAL_FAILURE(release());
}

TEST_F(RobotLaunch, AGripperFaultEndsTheGoal)
{
  ros::Publisher fault = rig().nh.advertise<std_msgs::UInt8>("emulator/robotiq_fault", 1, true);
  std_msgs::UInt8 code;
  code.data = 0x0E;
  ASSERT_NO_FATAL_FAILURE(faultEndsTheGoal([&] { fault.publish(code); }, "Robotiq gripper fault 0x0E"));
  EXPECT_NE(rig().client.getResult()->message.find("overcurrent"), std::string::npos);
  code.data = 0;
  fault.publish(code);
  ros::WallDuration(1.0).sleep();  // the driver's next status says no fault
  ASSERT_NO_FATAL_FAILURE(release());
}

// Started with the target reported lying on its side: the goal is refused
// naming it, and the base never moves.
// Run by robot_never_activates.test only: a gripper whose activation never
// ends presses the e-stop at robotiq/activation_timeout, and a goal then is
// refused naming it, not left to fail NOT_HELD closing by closing.
TEST_F(RobotLaunch, AnInactiveGripperRefusesTheGoalNamingIt)
{
  ASSERT_TRUE(rig().client.waitForServer(ros::Duration(60.0)));
  ASSERT_TRUE(rig().waitFor([] { return estopPressed(); }, 30.0)) << "the adapter never gave up the activation";
  const GraspInClutterResult r = rig().run(0);
  EXPECT_EQ(r.outcome, GraspInClutterResult::E_STOPPED) << r.message;
  EXPECT_NE(r.message.find("did not activate within"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("gSTA 1"), std::string::npos) << r.message;
}

TEST_F(RobotLaunch, AnObjectLyingDownIsRefusedByName)
{
  ASSERT_TRUE(rig().client.waitForServer(ros::Duration(60.0)));
  const ros::WallTime sent = ros::WallTime::now();
  const GraspInClutterResult r = rig().run(0);
  EXPECT_EQ(r.outcome, GraspInClutterResult::STATE_FAULT) << r.message;
  EXPECT_NE(r.message.find("'target'"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("not upright"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("axis"), std::string::npos) << r.message;
  EXPECT_TRUE(rig().waitFor([&] { return rig().zeroSince(sent); }, 0.5));
  EXPECT_FALSE(rig().moving());
}

// Motive set to stream Z-up while mocap_optitrack swaps y and z anyway, with
// the table at a fixed pose in world: every object lies on its side.
TEST_F(RobotLaunch, AZUpStreamIsRefusedNamingTheAxisConvention)
{
  ASSERT_TRUE(rig().client.waitForServer(ros::Duration(60.0)));
  const GraspInClutterResult r = rig().run(0);
  EXPECT_EQ(r.outcome, GraspInClutterResult::STATE_FAULT) << r.message;
  EXPECT_NE(r.message.find("not upright"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("mocap_optitrack swaps y and z"), std::string::npos) << r.message;
  EXPECT_FALSE(rig().moving());
}

}  // namespace

int main(int argc, char** argv) { return gic::test::runRostests(argc, argv, "test_robot"); }
