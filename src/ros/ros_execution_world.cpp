#include "grasp_in_clutter/ros/ros_execution_world.h"

#include <grasp_in_clutter/GripperVelocity.h>

#include <stdexcept>

#include "grasp_in_clutter/ros/conversions.h"

namespace gic::ros_bridge {

RosExecutionWorld::RosExecutionWorld(ros::NodeHandle& nh, std::shared_ptr<const WorldModel> planning_model,
                                     double command_rate, double state_timeout)
    : model_(std::move(planning_model)), command_rate_(command_rate), state_timeout_(state_timeout) {
  command_pub_ = nh.advertise<grasp_in_clutter::GripperVelocity>("gripper_velocity", 1);
  state_sub_ = nh.subscribe("world_state", 1, &RosExecutionWorld::onState, this);
}

void RosExecutionWorld::onState(const grasp_in_clutter::WorldState::ConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = msg;
    latest_arrival_ = ros::Time::now();
  }
  arrived_.notify_all();
}

bool RosExecutionWorld::waitForState(double timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  return arrived_.wait_for(lock, std::chrono::duration<double>(timeout), [this] {
    return latest_ && !latest_->robot_stale && (ros::Time::now() - latest_arrival_).toSec() < state_timeout_;
  });
}

WorldState RosExecutionWorld::observe() {
  if (!waitForState(state_timeout_))
    throw std::runtime_error("no fresh world state for " + std::to_string(state_timeout_) +
                             " s (is the state estimator running and the robot tracked?)");
  grasp_in_clutter::WorldState::ConstPtr msg;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    msg = latest_;
  }
  WorldState x;
  std::string problem;
  if (!fromMessage(*msg, *model_, x, problem)) throw std::runtime_error(problem);
  return x;
}

void RosExecutionWorld::publish(const Control& u) {
  grasp_in_clutter::GripperVelocity msg;
  msg.header.stamp = ros::Time::now();
  msg.x_dot = u[kRobotX];
  msg.y_dot = u[kRobotY];
  msg.rotation_dot = u[kRobotRotation];
  msg.opening_dot = u[kGripperOpening];
  command_pub_.publish(msg);
}

bool RosExecutionWorld::hold(const Control& u, double duration, std::string& problem) {
  ros::Rate rate(command_rate_);
  const ros::Time end = ros::Time::now() + ros::Duration(duration);
  while (ros::Time::now() < end) {
    if (stop_requested_ || !ros::ok()) {
      stop();
      problem = "stopped on request";
      return false;
    }
    publish(u);
    rate.sleep();
  }
  return true;
}

bool RosExecutionWorld::execute(const Control& u, double duration, std::string& problem) {
  return hold(u, duration, problem);
}

bool RosExecutionWorld::closeGripper(int object, double rate, double duration) {
  std::string problem;
  if (!hold(Control(0, 0, 0, rate), duration, problem)) return false;
  stop();
  // Held: the fingers stopped on something and the target is still between them.
  const WorldState x = observe();
  return x.robot[kGripperOpening] > 0.01 && model_->inPregrasp(x, object);
}

void RosExecutionWorld::stop() { publish(Control::Zero()); }

}  // namespace gic::ros_bridge
