// The planner's execution world on ROS (RosExecutionWorld) alone, driven as
// overlapped re-planning drives it: what its command stream publishes past
// an action's end while the caller has not yet said what follows, after it
// has (both slowing down), and once the coast limit is over.
#include <grasp_in_clutter/GripperVelocity.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <algorithm>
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

constexpr double kCommandRate = 20.0;  // Hz, as config/robot.yaml
constexpr double kCoastLimit = 0.4;    // s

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

// Past the action's end, a command is `v` scaled by what is left of the
// coast limit when it was sent, 1 - t / limit: the robot slows down to none
// at the limit rather than stop. It was sent at most two command periods
// before it arrived.
bool slowedDown(const Command& c, const Control& v, const ros::Time& end)
{
  const double t = (c.arrived - end).toSec(), scale = c.u.norm() / v.norm();
  const double least = 1.0 - t / kCoastLimit, most = 1.0 - (t - 2.0 / kCommandRate) / kCoastLimit;
  return c.u.isApprox(scale * v, 1e-6) && scale >= least - 1e-3 && scale <= std::min(1.0, most) + 1e-3;
}

TEST(RosExecutionWorld, PastAnActionsEndItsControlSlowsDownUntilTheFollowUpThenZeroesAtTheCoastLimit)
{
  ros::NodeHandle nh;
  const auto model = WorldModel::build(makeRandomScene(0), loadWorldOptions(defaultConfigDir() + "/world.yaml"));
  // The robot tracked throughout: a fresh world state at 100 Hz.
  ros::Publisher state_pub = nh.advertise<grasp_in_clutter::WorldState>("world_state", 1);
  const grasp_in_clutter::WorldState state = toMessage(model->initialState(), *model, "table");
  ros::WallTimer states = nh.createWallTimer(ros::WallDuration(0.01), [&](const auto&) { state_pub.publish(state); });
  Recorder recorder(nh);
  RosExecutionWorld world(nh, model, kCommandRate, 0.5, 1.0, "robot", kCoastLimit);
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
  ASSERT_TRUE(test::waitFor([&] { return recorder.from(end).size() >= 3; }, 2.0)) << "the stream stopped";
  for (const Command& c : recorder.from(end))
    EXPECT_TRUE(slowedDown(c, u, end)) << (c.arrived - end).toSec() << " s past the end: " << c.u.transpose()
                                       << " is not the action's own control, slowed down";
  world.setFollowUp(next);
  const ros::Time said = ros::Time::now();  // after: a tick before it may still carry u
  ASSERT_TRUE(test::waitFor([&] { return recorder.from(said).size() >= 2; }, 2.0)) << "the stream stopped";
  const std::vector<Command> after = recorder.from(said);
  EXPECT_TRUE(slowedDown(after.back(), next, end)) << after.back().u.transpose();
  // The late re-plan never comes: zero within two periods of the coast limit.
  ASSERT_TRUE(test::waitFor(
      [&]
      {
        const auto c = recorder.from(said);
        return !c.empty() && c.back().u.isZero();
      },
      2.0))
      << "never zeroed";
  const std::vector<Command> tail = recorder.from(said);
  const Command& zero = tail.back();
  EXPECT_GE((zero.arrived - end).toSec(), kCoastLimit - 1e-3);
  EXPECT_LT((zero.arrived - end).toSec(), kCoastLimit + 2.0 / kCommandRate);
  for (size_t i = 0; i + 1 < tail.size(); ++i) EXPECT_TRUE(slowedDown(tail[i], next, end)) << i;
  for (size_t i = 0; i + 2 < tail.size(); ++i) EXPECT_GE(tail[i].u.norm(), tail[i + 1].u.norm()) << i;
  EXPECT_TRUE(world.continueAction(duration, problem)) << problem;  // late: nothing left to run
}

}  // namespace
}  // namespace gic::ros_bridge

int main(int argc, char** argv) { return gic::test::runRostests(argc, argv, "test_execution_world"); }
