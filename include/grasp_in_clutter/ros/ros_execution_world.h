// The execution world of the ROS stack: observations from /world_state,
// commands to the base controller on gripper_velocity at a fixed rate. OR
// and NR drive it exactly as they drive the in-process world.
#pragma once

#include <grasp_in_clutter/WorldState.h>
#include <ros/ros.h>
#include <semaphore.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "grasp_in_clutter/core/base/command_stream.h"
#include "grasp_in_clutter/core/common/latest_value.h"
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
  // stream commands zero (a hung planner). realtime_priority: the command
  // thread's SCHED_FIFO priority (0: normal; without the privilege, a warning).
  RosExecutionWorld(ros::NodeHandle& nh, std::shared_ptr<const WorldModel> planning_model, double command_rate,
                    double state_timeout, double robot_grace, std::string robot_body, double coast_limit,
                    int realtime_priority);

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
  // Streams u for `duration` (the command thread publishes it); false if stopped.
  bool hold(const Control& u, double duration, std::string& problem);
  // Hands the command thread a new order (kind, command, end) and wakes it.
  void order(StreamOrder::Kind kind, const Control& u = Control::Zero(), ros::Time until = ros::Time());
  bool robotTracked();

  std::shared_ptr<const WorldModel> model_;
  double coast_limit_;
  ros::Publisher command_pub_;
  double command_rate_, state_timeout_, robot_grace_;
  std::string robot_body_;
  std::atomic<bool> state_lost_{false};
  std::mutex mutex_;
  std::condition_variable arrived_;
  grasp_in_clutter::WorldState::ConstPtr latest_;
  ros::Time latest_arrival_;
  std::atomic<bool> stop_requested_{false};
  // The latest state's arrival [ns of ros::Time] if it has the robot tracked,
  // else -1: what the command thread reads, without mutex_.
  std::atomic<std::int64_t> tracked_arrival_ns_{-1};

  // The command thread: the one thread that publishes the commands, at the
  // command rate, real-time (realtime_priority) while the goal's thread plans
  // at normal priority. It runs a CommandStream on the orders it reads from
  // orders_ and waits on nothing but its clock and wake_: the plan's threads
  // never hold anything it needs (no priority inversion).
  void stream(int realtime_priority);
  std::mutex order_mutex_;  // the plan's threads among themselves, never the command thread
  StreamOrder last_order_;
  Control follow_up_ = Control::Zero();  // from the action's end on (startAction: its own control)
  LatestValue<StreamOrder> orders_;
  sem_t wake_;                                // posted with each order: it is sent at once
  std::atomic<std::uint64_t> sent_serial_{0};  // the last order the command thread has acted on
  std::atomic<bool> started_{false};          // the command thread has set its priority
  std::string realtime_refused_;              // why the command thread is not real-time, or ""
  ros::Time action_start_, action_end_;
  std::atomic<bool> shutdown_{false};
  std::thread streamer_;
  // Last, so destroyed first: onState never writes into a destroyed member.
  ros::Subscriber state_sub_;
};

}  // namespace gic::ros_bridge
