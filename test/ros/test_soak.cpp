// Soak (test/ros/soak.test): 20 goals in a row on one simulated stack, a new
// random paper scene loaded before each (simulator, estimator and planner),
// no restart. Every goal must end with a task outcome (not a fault one), the
// base must be at zero after each, no object may fall off the table after a
// goal has stopped the robot (the stop path dropped nothing), and the nodelet manager's
// resident memory must not grow over the second half of the run (the first
// goals warm up allocators and MuJoCo's buffers). Prints one line per goal;
// docs/benchmarks.md quotes the figures.
#include <actionlib/client/simple_action_client.h>
#include <geometry_msgs/Twist.h>
#include <grasp_in_clutter/GraspInClutterAction.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <cstdio>
#include <mutex>
#include <vector>

#include "rostest_main.h"
#include "test_support.h"

using grasp_in_clutter::GraspInClutterAction;
using grasp_in_clutter::GraspInClutterGoal;
using grasp_in_clutter::GraspInClutterResult;
using Client = actionlib::SimpleActionClient<GraspInClutterAction>;

namespace
{

constexpr int kFirstSeed = 100;
constexpr double kTimeLimit = 30.0;   // s per goal: 20 goals stay within ~10 min
constexpr double kMaxGrowthMb = 6.0;  // over the second half of the goals

const char* outcomeName(uint8_t o)
{
  static const char* names[] = {"SUCCEEDED", "TIMED_OUT",     "OBJECT_DROPPED", "INVALID_GOAL", "NO_STATE",
                                "PREEMPTED", "PLANNER_ERROR", "E_STOPPED",      "NOT_HELD"};
  return o < 9 ? names[o] : "?";
}

int offTable(const grasp_in_clutter::WorldState& s)
{
  int n = 0;
  for (const auto& o : s.objects) n += o.off_table;
  return n;
}

TEST(Soak, GoalsInARowOnOneStack)
{
  ros::NodeHandle nh;
  gic::test::SceneSync scene(nh);
  std::mutex mutex;
  geometry_msgs::Twist last_twist;
  ros::WallTime last_twist_at;
  ros::Subscriber twist_sub = nh.subscribe<geometry_msgs::Twist>("cmd_vel", 10,
                                                                 [&](const auto& m)
                                                                 {
                                                                   std::lock_guard<std::mutex> lock(mutex);
                                                                   last_twist = *m;
                                                                   last_twist_at = ros::WallTime::now();
                                                                 });
  auto stoppedSince = [&](ros::WallTime t)
  {
    std::lock_guard<std::mutex> lock(mutex);
    return last_twist_at > t && last_twist.linear.x == 0 && last_twist.linear.y == 0 && last_twist.angular.z == 0;
  };
  Client client("grasp_in_clutter", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(60.0)));

  // The bound must hold however the manager is started: the planner keeps
  // its planner across goals and the nodelets fix glibc's mmap threshold in
  // code (memory_policy.h), not through the launch file's environment.
  ASSERT_GE(gic::test::nodePid("/grasp_in_clutter_manager"), 0);
  EXPECT_FALSE(gic::test::environmentHas("/grasp_in_clutter_manager", "MALLOC_MMAP_THRESHOLD_"));
  const int goals = ros::NodeHandle("~").param("goals", 20);  // rostest ... soak.test goals:=N
  ASSERT_GE(goals, 4);
  std::vector<double> rss;
  int succeeded = 0;
  for (int i = 0; i < goals; ++i)
  {
    const int seed = kFirstSeed + i;
    ASSERT_EQ(scene.load(seed, "low"), "") << "goal " << i;
    GraspInClutterGoal goal;
    goal.target = "target";
    goal.time_limit = ros::Duration(kTimeLimit);
    client.sendGoal(goal);
    ASSERT_TRUE(client.waitForResult(ros::Duration(kTimeLimit + 30.0))) << "goal " << i << " has no outcome";
    const ros::WallTime ended = ros::WallTime::now();
    const GraspInClutterResult r = *client.getResult();
    EXPECT_TRUE(r.outcome == GraspInClutterResult::SUCCEEDED || r.outcome == GraspInClutterResult::TIMED_OUT ||
                r.outcome == GraspInClutterResult::OBJECT_DROPPED || r.outcome == GraspInClutterResult::NOT_HELD)
        << "goal " << i << " ended " << outcomeName(r.outcome) << ": " << r.message;
    succeeded += r.outcome == GraspInClutterResult::SUCCEEDED;
    // Stopped, and nothing falls off once stopped (a fall takes < 0.5 s).
    EXPECT_TRUE(gic::test::waitFor([&] { return stoppedSince(ended); }, 0.5)) << "goal " << i << ": base not at zero";
    const int off_at_end = offTable(scene.groundTruth());
    ros::WallDuration(1.0).sleep();  // an observation window, not a synchronisation
    // After a drop, an object pushed along with the one that fell may still
    // be on its way down: only the other endings say something of the stop.
    if (r.outcome != GraspInClutterResult::OBJECT_DROPPED)
      EXPECT_EQ(offTable(scene.groundTruth()), off_at_end) << "goal " << i << ": an object fell after the stop";
    rss.push_back(gic::test::residentMegabytes("/grasp_in_clutter_manager"));
    ASSERT_TRUE(std::isfinite(rss.back())) << "cannot read the manager's memory";
    std::printf("soak goal %2d scene %d: %-14s manager RSS %.1f MB  %s\n", i, seed, outcomeName(r.outcome), rss.back(),
                r.message.substr(0, 60).c_str());
    std::fflush(stdout);
  }
  const double half = rss[goals / 2 - 1], last = rss.back();
  std::printf("soak: %d/%d SUCCEEDED; manager RSS after goal 1 %.1f MB, after goal %d %.1f MB, after goal %d %.1f MB\n",
              succeeded, goals, rss.front(), goals / 2, half, goals, last);
  EXPECT_LT(last - half, kMaxGrowthMb) << "the manager's memory grows over the second half of the soak";
}

}  // namespace

int main(int argc, char** argv) { return gic::test::runRostests(argc, argv, "test_soak"); }
