// The execution world of the ROS stack: observations from /world_state,
// commands to the base controller on gripper_velocity at a fixed rate. OR
// and NR drive it exactly as they drive the in-process world.
#pragma once

#include <grasp_in_clutter/WorldState.h>
#include <ros/ros.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "grasp_in_clutter/core/physics/world_model.h"
#include "grasp_in_clutter/core/planning/execution_world.h"

namespace gic::ros_bridge
{

class RosExecutionWorld : public ExecutionWorld
{
public:
  // robot_grace: how long an action waits, robot at zero, for the robot's
  // tracking to come back before the run ends; robot_body names it.
  // coast_limit: how long past an action's end the follow-up streams on
  // while a late plan runs, slowing down to none at the limit, before the
  // stream commands zero (a hung planner).
  RosExecutionWorld(ros::NodeHandle& nh, std::shared_ptr<const WorldModel> planning_model, double command_rate,
                    double state_timeout, double robot_grace, std::string robot_body, double coast_limit);

  // The planning model that observations are mapped into (between goals).
  void setModel(std::shared_ptr<const WorldModel> model)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    model_ = std::move(model);
  }

  // Waits up to `timeout` for a world state; false if none came.
  bool waitForState(double timeout);

  ~RosExecutionWorld() override;

  WorldState observe() override;  // throws std::runtime_error if the state is lost
  bool execute(const Control& u, double duration, std::string& problem) override;
  bool closeGripper(int object, const Control& closing, double duration) override;
  void stop() override;
  // Overlapped re-planning: between the parts of an action, the command
  // thread goes on publishing u at the command rate while the caller
  // observes and re-plans, so the base never waits on a stale or missing
  // command; continueAction waits for what is left of the part (nothing when
  // the re-plan took longer: it is late, and u has run on until then). A stop
  // request or a lost robot zeroes the stream at once, re-plan in flight or not.
  bool startAction(const Control& u, double duration, double run_for, std::string& problem) override;
  bool continueAction(double until, std::string& problem) override;
  // From the action's end on, the stream commands `next` (the old plan's
  // next control) while a late re-plan is still running; until this is
  // called, the action's own control.
  void setFollowUp(const Control& next) override;
  bool timeRunsWhilePlanning() const override { return true; }

  // Set from the action server's thread: ends execute() early.
  void requestStop(bool stop) { stop_requested_ = stop; }
  // Objects whose pose in the latest world state is stale (last seen pose).
  std::vector<std::string> staleObjects();
  // The latest world state's fault (WorldState.fault), or "".
  std::string stateFault();
  // The last run ended because the robot's state was lost for longer than the grace.
  bool stateLost() const { return state_lost_; }
  void clearStateLost() { state_lost_ = false; }

private:
  void onState(const grasp_in_clutter::WorldState::ConstPtr& msg);
  void publish(const Control& u);
  // Streams u for `duration` (the command thread publishes it, stream());
  // false if stopped.
  bool hold(const Control& u, double duration, std::string& problem);
  void streamHeld(const Control& u, ros::Time until);  // the command thread streams u until `until`

  std::shared_ptr<const WorldModel> model_;
  double coast_limit_;
  ros::Publisher command_pub_;
  bool robotTracked();
  double command_rate_, state_timeout_, robot_grace_;
  std::string robot_body_;
  std::atomic<bool> state_lost_{false};
  std::mutex mutex_;
  std::condition_variable arrived_;
  grasp_in_clutter::WorldState::ConstPtr latest_;
  ros::Time latest_arrival_;
  std::atomic<bool> stop_requested_{false};

  // The command thread: the one thread that streams the commands at the
  // command rate, so that it alone needs to be on time (real-time under
  // scripts/realtime.sh, while the goal's thread plans at normal priority).
  // It publishes held_command_ until held_until_ (hold), and coast_command_
  // while coasting_ (between the parts of an action: startAction,
  // continueAction), then the follow-up.
  void stream();
  void coast(const Control& u);  // start the stream with u
  std::mutex command_mutex_;     // a zero from stop() is never followed by a stale command
  bool holding_ = false;
  Control held_command_ = Control::Zero();
  ros::Time held_until_;
  bool coasting_ = false;
  Control coast_command_ = Control::Zero();
  Control follow_up_ = Control::Zero();  // from action_end_ on (startAction: its own control)
  ros::Time action_start_, action_end_;
  std::atomic<bool> shutdown_{false};
  std::thread streamer_;
  // Last, so destroyed first: onState never writes into a destroyed member.
  ros::Subscriber state_sub_;
};

}  // namespace gic::ros_bridge
