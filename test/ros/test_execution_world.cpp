// The planner's execution world on ROS (RosExecutionWorld) alone, driven as
// overlapped re-planning drives it: the wiring of its command thread. The
// stream's timing, tick by tick, is CommandStream's (test_command_stream.cpp,
// on a stepped clock); here, with deadlines a loaded machine meets: what it
// publishes past an action's end while the caller has not yet said what
// follows, after it has (both slowing down), once the coast limit is over,
// and that its thread alone is real-time.
#include <grasp_in_clutter/GripperVelocity.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <dirent.h>
#include <sched.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "grasp_in_clutter/core/scene/random_scene.h"
#include "grasp_in_clutter/ros/conversions.h"
#include "grasp_in_clutter/ros/ros_execution_world.h"
#include "rostest_main.h"
#include "test_support.h"

namespace gic::ros_bridge
{
namespace
{

constexpr double kCommandRate = 20.0;  // Hz
constexpr double kCoastLimit = 0.4;    // s
constexpr int kPriority = 10;

// How many of this process's threads run SCHED_FIFO.
int realtimeThreads()
{
  int count = 0;
  DIR* tasks = opendir("/proc/self/task");
  while (dirent* entry = tasks ? readdir(tasks) : nullptr)
    if (entry->d_name[0] != '.' && sched_getscheduler(std::atoi(entry->d_name)) == SCHED_FIFO) ++count;
  if (tasks) closedir(tasks);
  return count;
}

bool realtimeAllowed()
{
  sched_param p{};
  p.sched_priority = 1;
  if (sched_setscheduler(0, SCHED_FIFO, &p) != 0) return false;
  p.sched_priority = 0;
  sched_setscheduler(0, SCHED_OTHER, &p);
  return true;
}

struct Command
{
  ros::Time arrived;
  Control u;
};

// Every gripper_velocity command, with its arrival time.
class Recorder
{
public:
  explicit Recorder(ros::NodeHandle& nh)
    : sub_(nh.subscribe<grasp_in_clutter::GripperVelocity>(
          "gripper_velocity", 100,
          [this](const auto& m)
          {
            std::lock_guard<std::mutex> lock(mutex_);
            commands_.push_back({ros::Time::now(), Control(m->x_dot, m->y_dot, m->rotation_dot, m->opening_dot)});
          }))
  {
  }
  bool connected() const { return sub_.getNumPublishers() > 0; }
  std::vector<Command> from(const ros::Time& t)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Command> out;
    for (const Command& c : commands_)
      if (c.arrived >= t) out.push_back(c);
    return out;
  }

private:
  std::mutex mutex_;
  std::vector<Command> commands_;
  ros::Subscriber sub_;
};

// Past the action's end, a command is `v` scaled by at most 1 and at least
// what is left of the coast limit when it arrived (it was sent before): the
// robot slows down rather than stop.
bool slowedDown(const Command& c, const Control& v, const ros::Time& end)
{
  const double t = (c.arrived - end).toSec(), scale = c.u.norm() / v.norm();
  return c.u.isApprox(scale * v, 1e-6) && scale >= 1.0 - t / kCoastLimit - 1e-3 && scale <= 1.0 + 1e-9;
}

struct Rig
{
  ros::NodeHandle nh;
  std::shared_ptr<const WorldModel> model =
      WorldModel::build(makeRandomScene(0), loadWorldOptions(defaultConfigDir() + "/world.yaml"));
  // The robot tracked throughout: a fresh world state at 100 Hz.
  ros::Publisher state_pub = nh.advertise<grasp_in_clutter::WorldState>("world_state", 1);
  grasp_in_clutter::WorldState state = toMessage(model->initialState(), *model, "table");
  ros::WallTimer states = nh.createWallTimer(ros::WallDuration(0.01), [this](const auto&) { state_pub.publish(state); });
  Recorder recorder{nh};
};

TEST(RosExecutionWorld, PastAnActionsEndItsControlSlowsDownUntilTheFollowUpThenZeroesAtTheCoastLimit)
{
  Rig rig;
  Recorder& recorder = rig.recorder;
  RosExecutionWorld world(rig.nh, rig.model, kCommandRate, 0.5, 1.0, "robot", kCoastLimit, kPriority);
  ASSERT_TRUE(world.waitForState(5.0));
  ASSERT_TRUE(test::waitFor([&] { return recorder.connected(); }, 5.0));

  const Control u(0.01, 0.02, 0.0, 0.0), next(-0.03, 0.0, 0.1, 0.0);
  const double duration = 0.3;
  std::string problem;
  const ros::Time start = ros::Time::now();
  ASSERT_TRUE(world.startAction(u, duration, 0.2, problem)) << problem;  // the part up to the lead point
  const ros::Time end = start + ros::Duration(duration);
  // The caller is still predicting: three command periods past the end, and
  // no follow-up yet.
  ASSERT_TRUE(test::waitFor([&] { return recorder.from(end).size() >= 3; }, 5.0)) << "the stream stopped";
  for (const Command& c : recorder.from(end))
    EXPECT_TRUE(slowedDown(c, u, end)) << (c.arrived - end).toSec() << " s past the end: " << c.u.transpose()
                                       << " is not the action's own control, slowed down";
  world.setFollowUp(next);
  const ros::Time said = ros::Time::now();  // after: a tick before it may still carry u
  ASSERT_TRUE(test::waitFor([&] { return recorder.from(said).size() >= 2; }, 5.0)) << "the stream stopped";
  // The late re-plan never comes: zero, not before the coast limit.
  ASSERT_TRUE(test::waitFor(
      [&]
      {
        const auto c = recorder.from(said);
        return !c.empty() && c.back().u.isZero();
      },
      5.0))
      << "never zeroed";
  const std::vector<Command> tail = recorder.from(said);
  const Command& zero = tail.back();
  EXPECT_GE((zero.arrived - end).toSec(), kCoastLimit - 1e-3);
  // After the zero, nothing: the stream waits for the caller.
  ros::WallDuration(3.0 / kCommandRate).sleep();
  EXPECT_EQ(recorder.from(said).size(), tail.size());
  // The commands after setFollowUp: the follow-up slowing, but for at most
  // the first two, which the stream may have sent before it read it.
  for (size_t i = 2; i + 1 < tail.size(); ++i) EXPECT_TRUE(slowedDown(tail[i], next, end)) << i;
  for (size_t i = 0; i + 2 < tail.size(); ++i) EXPECT_GE(tail[i].u.norm(), tail[i + 1].u.norm()) << i;
  EXPECT_TRUE(world.continueAction(duration, problem)) << problem;  // late: nothing left to run
}

// stop() returns once its zero is sent, and nothing follows it.
TEST(RosExecutionWorld, AStopIsAZeroSentBeforeItReturnsAndTheLastCommand)
{
  Rig rig;
  RosExecutionWorld world(rig.nh, rig.model, kCommandRate, 0.5, 1.0, "robot", kCoastLimit, kPriority);
  ASSERT_TRUE(world.waitForState(5.0));
  ASSERT_TRUE(test::waitFor([&] { return rig.recorder.connected(); }, 5.0));
  std::string problem;
  const ros::Time start = ros::Time::now();
  ASSERT_TRUE(world.startAction(Control(0.02, 0.0, 0.0, 0.0), 10.0, 0.1, problem)) << problem;
  world.stop();
  // Sent before stop() returned: it arrives, and it is the last (commands
  // sent before it may arrive after stop() returned, never after it).
  ASSERT_TRUE(test::waitFor(
      [&]
      {
        const auto c = rig.recorder.from(start);
        return !c.empty() && c.back().u.isZero();
      },
      5.0));
  const size_t count = rig.recorder.from(start).size();
  ros::WallDuration(3.0 / kCommandRate).sleep();
  EXPECT_EQ(rig.recorder.from(start).size(), count) << "a command after the stop";
}

// The command thread is the process's one real-time thread (when granted);
// the rest, this test's own threads and roscpp's among them, stay normal.
TEST(RosExecutionWorld, OnlyItsCommandThreadRunsRealTime)
{
  if (!realtimeAllowed()) GTEST_SKIP() << "no permission for SCHED_FIFO here (needs root or ulimit -r)";
  Rig rig;
  const int before = realtimeThreads();
  {
    RosExecutionWorld world(rig.nh, rig.model, kCommandRate, 0.5, 1.0, "robot", kCoastLimit, kPriority);
    EXPECT_EQ(realtimeThreads(), before + 1);
  }
  EXPECT_EQ(realtimeThreads(), before);
  EXPECT_EQ(before, 0);
}

}  // namespace
}  // namespace gic::ros_bridge

int main(int argc, char** argv) { return gic::test::runRostests(argc, argv, "test_execution_world"); }
