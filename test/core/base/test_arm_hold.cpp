#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "grasp_in_clutter/core/base/arm_hold.h"

namespace gic
{
namespace
{

ArmHoldOptions twoJoints()
{
  ArmHoldOptions o;
  o.joints = {"shoulder_lift_joint", "elbow_joint"};
  o.positions = {-1.2, 1.5};
  o.tolerance = 0.02;
  o.timeout = 0.5;
  return o;
}

// The arm at its hold pose with the program running holds; each way it can
// stop holding is a fault that names its cause.
TEST(ArmHold, HoldsAtThePoseAndNamesEachFault)
{
  ArmHold arm(twoJoints());
  EXPECT_NE(arm.fault(0.0), std::nullopt) << "nothing heard yet";
  arm.onJointStates({"elbow_joint", "wrist_1_joint", "shoulder_lift_joint"}, {1.51, 0.3, -1.2}, 0.0);
  arm.onProgramRunning(true, 0.0);
  EXPECT_EQ(arm.fault(0.1), std::nullopt);

  arm.onJointStates({"elbow_joint"}, {1.55}, 0.2);  // nudged 0.05 rad
  auto f = arm.fault(0.2);
  ASSERT_TRUE(f);
  EXPECT_NE(f->find("elbow_joint"), std::string::npos) << *f;
  EXPECT_NE(f->find("0.050"), std::string::npos) << *f;

  arm.onJointStates({"elbow_joint"}, {1.5}, 0.3);
  EXPECT_EQ(arm.fault(0.3), std::nullopt) << "back at the pose";
  arm.onProgramRunning(false, 0.3);
  f = arm.fault(0.3);
  ASSERT_TRUE(f);
  EXPECT_NE(f->find("program"), std::string::npos) << *f;

  arm.onProgramRunning(true, 0.4);
  EXPECT_EQ(arm.fault(0.4), std::nullopt);
  f = arm.fault(1.0);  // the joint states went quiet 0.7 s ago (the program's state is latched: no timeout)
  ASSERT_TRUE(f);
  EXPECT_NE(f->find("joint states"), std::string::npos) << *f;

  arm.onJointStates({"elbow_joint"}, {std::numeric_limits<double>::quiet_NaN()}, 1.0);
  arm.onProgramRunning(true, 1.0);
  f = arm.fault(1.0);
  ASSERT_TRUE(f);
  EXPECT_NE(f->find("not finite"), std::string::npos) << *f;
}

// While the drivers start, silence is no fault; what was heard still is.
TEST(ArmHold, SilenceCountsOnlyWhenAsked)
{
  ArmHold arm(twoJoints());
  EXPECT_TRUE(arm.fault(0.0));
  EXPECT_FALSE(arm.fault(0.0, false));
  arm.onJointStates({"shoulder_lift_joint", "elbow_joint"}, {-1.2, 1.6}, 0.0);
  EXPECT_TRUE(arm.fault(0.1, false)) << "a moved joint heard, the program not yet";
  arm.onJointStates({"shoulder_lift_joint", "elbow_joint"}, {-1.2, 1.5}, 0.2);
  EXPECT_FALSE(arm.fault(0.3, false));
  arm.onProgramRunning(false, 0.3);
  EXPECT_TRUE(arm.fault(0.3, false));
  arm.onProgramRunning(true, 0.3);
  EXPECT_FALSE(arm.fault(0.6, false));
  const auto died = arm.fault(0.8, false);  // heard, then silent for the timeout: the driver died
  ASSERT_TRUE(died);
  EXPECT_NE(died->find("no joint states"), std::string::npos) << *died;
}

// On the robot the Ridgeback's wheel joints come on /joint_states too, from
// another publisher: they do not keep a dead arm driver alive.
TEST(ArmHold, OnlyMessagesWithTheArmsJointsRefreshItsTimeout)
{
  ArmHold arm(twoJoints());
  arm.onProgramRunning(true, 0.0);
  arm.onJointStates({"shoulder_lift_joint", "elbow_joint"}, {-1.2, 1.5}, 0.0);
  for (double t = 0.02; t < 1.0; t += 0.02)
    arm.onJointStates({"front_left_wheel", "front_right_wheel", "rear_left_wheel", "rear_right_wheel"},
                      {0.0, 0.0, 0.0, 0.0}, t);
  const auto f = arm.fault(1.0);
  ASSERT_TRUE(f) << "the wheels kept the arm's timeout from running out";
  EXPECT_NE(f->find("no joint states from the arm"), std::string::npos) << *f;
}

// ur_robot_driver's safety_mode and robot_mode: a protective stop, an
// e-stop, a fault or an arm not running is a fault naming the mode, even
// while robot_program_running stays true.
TEST(ArmHold, TheSafetyAndRobotModesNameAStop)
{
  ArmHold arm(twoJoints());
  arm.onProgramRunning(true, 0.0);
  arm.onJointStates({"shoulder_lift_joint", "elbow_joint"}, {-1.2, 1.5}, 0.0);
  arm.onSafetyMode(1);
  arm.onRobotMode(7);
  EXPECT_EQ(arm.fault(0.1), std::nullopt);
  arm.onSafetyMode(2);  // reduced: still moving, still holding
  EXPECT_EQ(arm.fault(0.1), std::nullopt);
  for (const auto& [mode, name] : std::vector<std::pair<int, std::string>>{
           {3, "PROTECTIVE_STOP"}, {6, "SYSTEM_EMERGENCY_STOP"}, {7, "ROBOT_EMERGENCY_STOP"}, {9, "FAULT"}})
  {
    arm.onSafetyMode(mode);
    const auto f = arm.fault(0.1);
    ASSERT_TRUE(f) << name;
    EXPECT_NE(f->find(name), std::string::npos) << *f;
  }
  arm.onSafetyMode(1);
  arm.onRobotMode(3);
  const auto f = arm.fault(0.1);
  ASSERT_TRUE(f);
  EXPECT_NE(f->find("POWER_OFF"), std::string::npos) << *f;
}

// Paused, the program still runs (robot_program_running true) but the speed
// scaling is 0; any slowdown above 0 still holds.
TEST(ArmHold, APausedProgramIsAFaultNamingIt)
{
  ArmHold arm(twoJoints());
  arm.onProgramRunning(true, 0.0);
  arm.onJointStates({"shoulder_lift_joint", "elbow_joint"}, {-1.2, 1.5}, 0.0);
  EXPECT_EQ(arm.fault(0.1), std::nullopt) << "never heard is no fault";
  arm.onSpeedScaling(0.3);
  EXPECT_EQ(arm.fault(0.1), std::nullopt);
  for (const double paused : {0.0, std::numeric_limits<double>::quiet_NaN()})
  {
    arm.onSpeedScaling(paused);
    const auto f = arm.fault(0.1);
    ASSERT_TRUE(f) << paused;
    EXPECT_NE(f->find("paused"), std::string::npos) << *f;
  }
  arm.onSpeedScaling(1.0);
  EXPECT_EQ(arm.fault(0.1), std::nullopt);
}

TEST(ArmHold, AJointNeverReportedIsAFault)
{
  ArmHold arm(twoJoints());
  arm.onJointStates({"elbow_joint"}, {1.5}, 0.0);
  arm.onProgramRunning(true, 0.0);
  const auto f = arm.fault(0.0);
  ASSERT_TRUE(f);
  EXPECT_NE(f->find("shoulder_lift_joint"), std::string::npos) << *f;
}

TEST(ArmHold, BadOptionsAreRefused)
{
  ArmHoldOptions o = twoJoints();
  o.positions.pop_back();
  EXPECT_THROW(ArmHold{o}, std::invalid_argument);
  o = twoJoints();
  o.tolerance = 0.0;
  EXPECT_THROW(ArmHold{o}, std::invalid_argument);
  o = twoJoints();
  o.joints.clear();
  o.positions.clear();
  EXPECT_THROW(ArmHold{o}, std::invalid_argument);
}

}  // namespace
}  // namespace gic
