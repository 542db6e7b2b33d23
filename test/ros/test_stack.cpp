// rostest client against the simulated stack (test/ros/stack.test): goals
// through the action, the cancel path, and the base controller's transform
// checked against the simulator's ground truth.
#include <actionlib/client/simple_action_client.h>
#include <geometry_msgs/Twist.h>
#include <grasp_in_clutter/GraspInClutterAction.h>
#include <grasp_in_clutter/GripperVelocity.h>
#include <grasp_in_clutter/WorldState.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <atomic>
#include <cmath>
#include <mutex>

#include "test_support.h"

using grasp_in_clutter::GraspInClutterAction;
using grasp_in_clutter::GraspInClutterGoal;
using grasp_in_clutter::GraspInClutterResult;
using Client = actionlib::SimpleActionClient<GraspInClutterAction>;

namespace {

struct Stack {
  Stack() : client("grasp_in_clutter", true) {
    twist_sub = nh.subscribe<geometry_msgs::Twist>("cmd_vel", 10, [this](const auto& m) {
      std::lock_guard<std::mutex> lock(mutex);
      last_twist = *m;
      last_twist_time = ros::WallTime::now();
    });
    command_pub = nh.advertise<grasp_in_clutter::GripperVelocity>("gripper_velocity", 1);
  }
  grasp_in_clutter::WorldState groundTruth() { return scene.groundTruth(); }
  bool waitFor(const std::function<bool()>& condition, double seconds) { return gic::test::waitFor(condition, seconds); }
  // Scene 3 afresh, once the estimator reports it.
  void reloadScene() { ASSERT_EQ(scene.load(3, "none"), ""); }
  GraspInClutterResult run(uint8_t strategy) {
    GraspInClutterGoal goal;
    goal.target = "target";
    goal.strategy = strategy;
    goal.time_limit = ros::Duration(120.0);
    client.sendGoal(goal);
    EXPECT_TRUE(client.waitForResult(ros::Duration(150.0)));
    return *client.getResult();
  }

  ros::NodeHandle nh;
  gic::test::SceneSync scene{nh};
  Client client;
  ros::Subscriber twist_sub;
  ros::Publisher command_pub;
  std::mutex mutex;
  geometry_msgs::Twist last_twist;
  ros::WallTime last_twist_time;
};

Stack* stack = nullptr;

int offTable(const grasp_in_clutter::WorldState& s) {
  int n = 0;
  for (const auto& o : s.objects) n += o.off_table;
  return n;
}

TEST(Stack, ComesUp) {
  ASSERT_TRUE(stack->client.waitForServer(ros::Duration(60.0)));
  ASSERT_TRUE(stack->waitFor([] { return stack->scene.inStep(); }, 30.0)) << "the estimator never reported the scene";
}

TEST(Stack, UnknownTargetIsInvalid) {
  GraspInClutterGoal goal;
  goal.target = "teapot";
  stack->client.sendGoal(goal);
  ASSERT_TRUE(stack->client.waitForResult(ros::Duration(30.0)));
  const auto r = stack->client.getResult();
  EXPECT_EQ(r->outcome, GraspInClutterResult::INVALID_GOAL);
  EXPECT_NE(r->message.find("teapot"), std::string::npos) << r->message;
  EXPECT_EQ(stack->client.getState(), actionlib::SimpleClientGoalState::ABORTED);
}

// A gripper velocity sent to the base controller moves the simulated gripper
// at that velocity within 5% (the transform and its inverse agree).
TEST(Stack, BaseControllerMovesTheGripperAtTheCommandedVelocity) {
  stack->reloadScene();
  const auto before = stack->groundTruth();
  const double vx = 0.03, vy = -0.02, duration = 2.0;
  ros::Rate rate(50);
  const ros::WallTime start = ros::WallTime::now();
  while ((ros::WallTime::now() - start).toSec() < duration) {
    grasp_in_clutter::GripperVelocity cmd;
    cmd.header.stamp = ros::Time::now();
    cmd.x_dot = vx;
    cmd.y_dot = vy;
    stack->command_pub.publish(cmd);
    rate.sleep();
  }
  const double elapsed = (ros::WallTime::now() - start).toSec();
  const auto after = stack->groundTruth();
  // The velocity over the interval, discounting the ramp-up of the 2.5 m/s^2 limit (< 20 ms).
  EXPECT_NEAR((after.robot_x - before.robot_x) / elapsed, vx, 0.05 * std::abs(vx));
  EXPECT_NEAR((after.robot_y - before.robot_y) / elapsed, vy, 0.05 * std::abs(vy));
  EXPECT_NEAR(after.robot_rotation, before.robot_rotation, 0.01);
}

TEST(Stack, CancelStopsTheBaseWithinHalfASecond) {
  stack->reloadScene();
  std::atomic<bool> executing{false};
  GraspInClutterGoal goal;
  goal.target = "target";
  stack->client.sendGoal(goal, Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
                         [&](const grasp_in_clutter::GraspInClutterFeedbackConstPtr& f) {
                           if (f->phase == "EXECUTING" && f->executed_actions >= 1) executing = true;
                         });
  ASSERT_TRUE(stack->waitFor([&] { return executing.load(); }, 60.0));
  ASSERT_TRUE(stack->waitFor([&] {
    std::lock_guard<std::mutex> l(stack->mutex);
    return std::hypot(stack->last_twist.linear.x, stack->last_twist.linear.y) > 1e-4;
  }, 5.0)) << "the base never moved";
  stack->client.cancelGoal();
  const ros::WallTime cancelled = ros::WallTime::now();
  const bool zero = stack->waitFor([&] {
    std::lock_guard<std::mutex> l(stack->mutex);
    return stack->last_twist_time > cancelled && stack->last_twist.linear.x == 0.0 &&
           stack->last_twist.linear.y == 0.0 && stack->last_twist.angular.z == 0.0;
  }, 0.5);
  EXPECT_TRUE(zero) << "cmd_vel not zero 0.5 s after the cancel";
  ASSERT_TRUE(stack->client.waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(stack->client.getState(), actionlib::SimpleClientGoalState::PREEMPTED);
  EXPECT_EQ(stack->client.getResult()->outcome, GraspInClutterResult::PREEMPTED);
}

TEST(Stack, GraspsWithOnlineReplanning) {
  stack->reloadScene();
  const auto r = stack->run(GraspInClutterGoal::ONLINE_REPLANNING);
  EXPECT_EQ(r.outcome, GraspInClutterResult::SUCCEEDED) << r.message;
  EXPECT_EQ(stack->client.getState(), actionlib::SimpleClientGoalState::SUCCEEDED);
  EXPECT_EQ(offTable(stack->groundTruth()), 0);
}

TEST(Stack, GraspsWithNaiveReplanning) {
  stack->reloadScene();
  const auto r = stack->run(GraspInClutterGoal::NAIVE_REPLANNING);
  EXPECT_EQ(r.outcome, GraspInClutterResult::SUCCEEDED) << r.message;
  EXPECT_EQ(offTable(stack->groundTruth()), 0);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_stack");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  Stack s;
  stack = &s;
  const int result = RUN_ALL_TESTS();
  stack = nullptr;
  return result;
}
