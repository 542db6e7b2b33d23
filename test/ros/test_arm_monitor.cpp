// The arm monitor (arm_monitor.test): the test plays the UR driver. At the
// hold pose with the program running nothing happens; a nudged joint or a
// stopped program presses the e-stop within 0.5 s with a reason that names
// it, a goal then ends E_STOPPED with that reason, and a release while the
// fault lasts is pressed again.
#include <actionlib/client/simple_action_client.h>
#include <grasp_in_clutter/GraspInClutterAction.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <std_msgs/String.h>

#include <atomic>
#include <mutex>
#include <string>
#include <thread>

#include "rostest_main.h"
#include "test_support.h"

using grasp_in_clutter::GraspInClutterResult;

namespace
{

// The UR driver as the test plays it: joint states at 50 Hz.
struct Driver
{
  Driver()
  {
    joints_pub = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
    program_pub = nh.advertise<std_msgs::Bool>("robot_program_running", 1, true);
    estop_pub = nh.advertise<std_msgs::Bool>("e_stop", 1, true);
    estop_sub = nh.subscribe<std_msgs::Bool>("e_stop", 10,
                                             [this](const std_msgs::Bool::ConstPtr& m)
                                             {
                                               estopped = m->data;
                                               presses += m->data;
                                             });
    reason_sub = nh.subscribe<std_msgs::String>("e_stop_reason", 10,
                                                [this](const std_msgs::String::ConstPtr& m)
                                                {
                                                  std::lock_guard<std::mutex> lock(mutex);
                                                  reason = m->data;
                                                });
    setProgram(true);
    thread = std::thread(
        [this]
        {
          while (running && ros::ok())
          {
            sensor_msgs::JointState js;
            js.header.stamp = ros::Time::now();
            js.name = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint"};
            js.position = {0.0, -1.2, elbow.load(), 0.4};
            joints_pub.publish(js);
            ros::WallDuration(0.02).sleep();  // the driver's rate, not a synchronisation
          }
        });
  }
  ~Driver()
  {
    running = false;
    thread.join();
  }
  void setProgram(bool on)
  {
    std_msgs::Bool m;
    m.data = on;
    program_pub.publish(m);
  }
  void release()
  {
    std_msgs::Bool m;
    m.data = false;
    estop_pub.publish(m);
  }
  std::string lastReason()
  {
    std::lock_guard<std::mutex> lock(mutex);
    return reason;
  }

  ros::NodeHandle nh;
  ros::Publisher joints_pub, program_pub, estop_pub;
  std::atomic<double> elbow{1.5};
  std::atomic<bool> estopped{false}, running{true};
  std::atomic<int> presses{0};  // e-stop presses heard (true messages)
  std::mutex mutex;
  std::string reason;
  ros::Subscriber estop_sub, reason_sub;
  std::thread thread;
};

Driver* driver = nullptr;

TEST(ArmMonitor, AtTheHoldPoseNothingIsPressed)
{
  // Absence over a window: the monitor checks at 20 Hz, so 1 s is 20 checks.
  EXPECT_FALSE(gic::test::waitFor([] { return driver->estopped.load(); }, 1.0));
}

TEST(ArmMonitor, ANudgedJointPressesTheEStopNamingIt)
{
  driver->elbow = 1.55;
  ASSERT_TRUE(gic::test::waitFor([] { return driver->estopped.load(); }, 0.5)) << "no e-stop 0.5 s after the nudge";
  ASSERT_TRUE(gic::test::waitFor([] { return driver->lastReason().find("elbow_joint") != std::string::npos; }, 0.5))
      << driver->lastReason();
  // A goal now ends E_STOPPED, saying why.
  gic::test::Client client("grasp_in_clutter", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(30.0)));
  grasp_in_clutter::GraspInClutterGoal goal;
  goal.target = "target";
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(client.getResult()->outcome, GraspInClutterResult::E_STOPPED);
  EXPECT_NE(client.getResult()->message.find("elbow_joint"), std::string::npos) << client.getResult()->message;
  // Released while the arm is still off its pose: pressed again.
  const int before = driver->presses;
  driver->release();
  EXPECT_TRUE(gic::test::waitFor([before] { return driver->presses > before; }, 0.5)) << "not pressed again";
}

// Releases the e-stop until it stays released for 0.3 s (the monitor may
// check once more before it has the joint states that hold again).
bool releaseUntilItStays()
{
  for (int attempt = 0; attempt < 5; ++attempt)
  {
    const int before = driver->presses;
    driver->release();
    if (!gic::test::waitFor([before] { return driver->presses > before; }, 0.3)) return true;
  }
  return false;
}

TEST(ArmMonitor, AStoppedProgramPressesTheEStop)
{
  driver->elbow = 1.5;
  ASSERT_TRUE(releaseUntilItStays()) << "pressed again at the hold pose";
  const int before = driver->presses;
  driver->setProgram(false);
  ASSERT_TRUE(gic::test::waitFor([before] { return driver->presses > before; }, 0.5))
      << "no e-stop 0.5 s after the stop";
  EXPECT_TRUE(gic::test::waitFor([] { return driver->lastReason().find("program") != std::string::npos; }, 0.5))
      << driver->lastReason();
}

}  // namespace

int main(int argc, char** argv) { return gic::test::runRostests(argc, argv, "test_arm_monitor", driver); }
