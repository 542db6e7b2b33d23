// base_controller: the planner's gripper velocity (GripperVelocity, table
// frame) to the Ridgeback's body twist on cmd_vel through the fixed
// gripper-in-base transform (core/base_transform.h), and the opening rate to
// an opening command for the Robotiq on gripper/command. After
// diff_drive_controller: velocity and acceleration limits, non-finite
// commands ignored, zero twist once no command has come for cmd_timeout,
// and e_stop (true) latches zero until it is released (false). /diagnostics
// says which of those holds the base.
#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/Twist.h>
#include <grasp_in_clutter/GripperVelocity.h>
#include <grasp_in_clutter/WorldState.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float64.h>
#include <pluginlib/class_list_macros.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>

#include "grasp_in_clutter/core/base/base_transform.h"
#include "grasp_in_clutter/core/base/velocity_limiter.h"
#include "grasp_in_clutter/ros/params.h"
#include "grasp_in_clutter/ros/start_up.h"

namespace gic::ros_bridge
{

class BaseControllerNodelet : public nodelet::Nodelet
{
private:
  void onInit() override
  {
    startOrExplain(getName(), [this] { start(); });
  }

  void start()
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    const BaseConfig base = baseParams(pnh);
    mount_ = base.mount;
    limits_ = base.limits;
    cmd_timeout_ = positiveParam(pnh, "cmd_timeout", 0.25);
    max_opening_ = positiveParam(pnh, "max_opening", 0.14);
    opening_lookahead_ = positiveParam(pnh, "opening_lookahead", 0.25);
    twist_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 1);
    gripper_pub_ = nh.advertise<std_msgs::Float64>("gripper/command", 1);
    command_sub_ = nh.subscribe("gripper_velocity", 1, &BaseControllerNodelet::onCommand, this);
    state_sub_ = nh.subscribe("world_state", 1, &BaseControllerNodelet::onState, this);
    estop_sub_ = nh.subscribe("e_stop", 1, &BaseControllerNodelet::onEStop, this);
    diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh);
    diagnostics_->setHardwareID("ridgeback");
    diagnostics_->add("base controller", this, &BaseControllerNodelet::diagnose);
    timer_ =
        nh.createTimer(ros::Duration(1.0 / positiveParam(pnh, "rate", 50.0)), &BaseControllerNodelet::update, this);
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    const bool tracked = have_state_ && !robot_stale_ && (now - last_state_).toSec() <= cmd_timeout_;
    const bool fresh = have_command_ && (now - last_command_).toSec() <= cmd_timeout_;
    if (estopped_)
      status.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "e-stop pressed: the base is held at zero");
    else if (!tracked)
      status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "the robot is not tracked: zero twist");
    else if (!fresh)
      status.summary(diagnostic_msgs::DiagnosticStatus::OK, "no fresh command: zero twist");
    else
      status.summary(diagnostic_msgs::DiagnosticStatus::OK, "following the planner's commands");
    status.add("twist (vx vy wz)",
               std::to_string(output_.vx) + " " + std::to_string(output_.vy) + " " + std::to_string(output_.wz));
    status.add("max_linear", limits_.max_linear);
    status.add("max_angular", limits_.max_angular);
    status.add("cmd_timeout", cmd_timeout_);
  }

  void onCommand(const grasp_in_clutter::GripperVelocity& msg)
  {
    if (!std::isfinite(msg.x_dot) || !std::isfinite(msg.y_dot) || !std::isfinite(msg.rotation_dot) ||
        !std::isfinite(msg.opening_dot))
    {
      NODELET_WARN_THROTTLE(1.0, "base_controller: ignoring a non-finite gripper_velocity command");
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    command_ = msg;
    last_command_ = ros::Time::now();
    have_command_ = true;
  }

  void onState(const grasp_in_clutter::WorldState& msg)
  {
    if (!std::isfinite(msg.robot_rotation) || !std::isfinite(msg.gripper_opening)) return;
    std::lock_guard<std::mutex> lock(mutex_);
    base_theta_ = msg.robot_rotation - mount_.yaw;
    opening_ = msg.gripper_opening;
    robot_stale_ = msg.robot_stale;
    last_state_ = ros::Time::now();
    have_state_ = true;
  }

  void onEStop(const std_msgs::Bool& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (msg.data && !estopped_) NODELET_WARN("base_controller: e-stop pressed: the base is held at zero");
    if (!msg.data && estopped_) NODELET_INFO("base_controller: e-stop released");
    estopped_ = msg.data;
  }

  void update(const ros::TimerEvent& event)
  {
    std::unique_lock<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    // Moving needs a fresh command and a tracked robot (its heading sets the transform).
    const bool tracked = have_state_ && !robot_stale_ && (now - last_state_).toSec() <= cmd_timeout_;
    const bool fresh = have_command_ && (now - last_command_).toSec() <= cmd_timeout_ && tracked;
    BaseTwist wanted;
    if (fresh && !estopped_ && have_state_)
      wanted = gripperToBaseTwist(Eigen::Vector3d(command_.x_dot, command_.y_dot, command_.rotation_dot), base_theta_,
                                  mount_);
    const double dt = event.last_real.isZero() ? 0.0 : (event.current_real - event.last_real).toSec();
    // Stopping is not rate limited: a timed-out or e-stopped base gets zero at once.
    output_ = (fresh && !estopped_) ? limitTwist(wanted, output_, dt, limits_) : BaseTwist{};
    geometry_msgs::Twist twist;
    twist.linear.x = output_.vx;
    twist.linear.y = output_.vy;
    twist.angular.z = output_.wz;
    twist_pub_.publish(twist);
    if (fresh && !estopped_ && have_state_)
    {
      std_msgs::Float64 opening;
      opening.data = std::clamp(opening_ + command_.opening_dot * opening_lookahead_, 0.0, max_opening_);
      gripper_pub_.publish(opening);
    }
    lock.unlock();
    diagnostics_->update();  // at its own period; diagnose() takes the lock
  }

  GripperInBase mount_;
  VelocityLimits limits_;
  double cmd_timeout_ = 0.25, max_opening_ = 0.14, opening_lookahead_ = 0.25;
  std::mutex mutex_;
  grasp_in_clutter::GripperVelocity command_;
  ros::Time last_command_;
  bool have_command_ = false, have_state_ = false, estopped_ = false, robot_stale_ = true;
  ros::Time last_state_;
  double base_theta_ = 0.0, opening_ = 0.0;
  BaseTwist output_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;  // before the timer: destroyed after it
  ros::Publisher twist_pub_, gripper_pub_;
  ros::Subscriber command_sub_, state_sub_, estop_sub_;
  ros::Timer timer_;
};

}  // namespace gic::ros_bridge

PLUGINLIB_EXPORT_CLASS(gic::ros_bridge::BaseControllerNodelet, nodelet::Nodelet)
