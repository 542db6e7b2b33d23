// arm_monitor: the UR5 must hold the gripper where config/robot.yaml says
// (arm_hold: the joints' hold pose and a tolerance) with its robot program
// running, or the fixed gripper-in-base transform the whole stack uses is
// wrong. It watches the UR driver's /joint_states, robot_program_running,
// safety_mode, robot_mode and speed_scaling_factor (core/base/arm_hold.h;
// ros/ur_modes.h) and on a fault presses e_stop and says why on
// e_stop_reason (latched): the base controller holds zero and the planner
// ends the goal E_STOPPED with that reason. It presses again whenever the
// e-stop is released while the fault lasts, and never releases it itself:
// the operator does, once the arm holds again (rostopic pub -1 /e_stop
// std_msgs/Bool false). Messages never heard count only after startup_grace,
// so that the drivers may start after it; joint states heard and then silent
// for arm_hold/timeout count at once (the driver died).
#include <diagnostic_updater/diagnostic_updater.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float64.h>
#include <std_msgs/String.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "grasp_in_clutter/core/base/arm_hold.h"
#include "grasp_in_clutter/ros/e_stop_button.h"
#include "grasp_in_clutter/ros/params.h"
#include "grasp_in_clutter/ros/start_up.h"
#include "grasp_in_clutter/ros/ur_modes.h"

namespace gic::ros_bridge
{

class ArmMonitorNodelet : public nodelet::Nodelet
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
    ArmHoldOptions o;
    o.joints = param(pnh, "arm_hold/joints", std::vector<std::string>{});
    o.positions = param(pnh, "arm_hold/positions", std::vector<double>{});
    o.tolerance = positiveParam(pnh, "arm_hold/tolerance", o.tolerance);
    o.timeout = positiveParam(pnh, "arm_hold/timeout", o.timeout);
    try
    {
      arm_.emplace(o);
    }
    catch (const std::invalid_argument& e)
    {
      throw std::invalid_argument(pnh.resolveName("arm_hold") + ": " + e.what());
    }
    grace_until_ = ros::Time::now().toSec() + param(pnh, "startup_grace", 10.0);
    estop_ = std::make_unique<EStopButton>(nh, "arm monitor");
    joints_sub_ = nh.subscribe("joint_states", 10, &ArmMonitorNodelet::onJoints, this);
    program_sub_ = nh.subscribe("robot_program_running", 1, &ArmMonitorNodelet::onProgram, this);
    safety_sub_ = nh.subscribe<topic_tools::ShapeShifter>(
        "safety_mode", 1, [this](const topic_tools::ShapeShifter::ConstPtr& m) { onMode(*m, kSafetyModeType); });
    robot_mode_sub_ = nh.subscribe<topic_tools::ShapeShifter>(
        "robot_mode", 1, [this](const topic_tools::ShapeShifter::ConstPtr& m) { onMode(*m, kRobotModeType); });
    speed_sub_ = nh.subscribe<std_msgs::Float64>("speed_scaling_factor", 1,
                                                 [this](const std_msgs::Float64::ConstPtr& m)
                                                 {
                                                   std::lock_guard<std::mutex> lock(mutex_);
                                                   arm_->onSpeedScaling(m->data);
                                                 });
    diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh);
    diagnostics_->setHardwareID("ur5");
    diagnostics_->add("arm hold", this, &ArmMonitorNodelet::diagnose);
    timer_ = nh.createTimer(ros::Duration(1.0 / positiveParam(pnh, "rate", 20.0)), &ArmMonitorNodelet::check, this);
  }

  void onJoints(const sensor_msgs::JointState& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    arm_->onJointStates(msg.name, msg.position, ros::Time::now().toSec());
  }

  void onProgram(const std_msgs::Bool& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    arm_->onProgramRunning(msg.data, ros::Time::now().toSec());
  }

  void onMode(const topic_tools::ShapeShifter& msg, const UrModeType& type)
  {
    std::string problem;
    const std::optional<int> mode = readUrMode(msg, type, problem);
    if (!mode)
    {
      NODELET_ERROR_THROTTLE(5.0, "arm_monitor: ignoring %s", problem.c_str());
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (&type == &kSafetyModeType)
      arm_->onSafetyMode(*mode);
    else
      arm_->onRobotMode(*mode);
  }

  // The fault now, or nothing; a missing message is no fault in the grace period.
  std::optional<std::string> currentFault(double now) { return arm_->fault(now, now >= grace_until_); }

  void check(const ros::TimerEvent&)
  {
    std::unique_lock<std::mutex> lock(mutex_);
    fault_ = currentFault(ros::Time::now().toSec());
    if (fault_)
    {
      const std::string reason = estop_->press(*fault_);
      if (!reason.empty()) NODELET_ERROR("%s: e-stop pressed", reason.c_str());
    }
    lock.unlock();
    diagnostics_->update();
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (fault_)
      status.summary(diagnostic_msgs::DiagnosticStatus::ERROR, *fault_);
    else
      status.summary(diagnostic_msgs::DiagnosticStatus::OK, "the arm holds the gripper");
  }

  std::mutex mutex_;
  std::optional<ArmHold> arm_;
  std::optional<std::string> fault_;
  double grace_until_ = 0.0;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
  std::unique_ptr<EStopButton> estop_;
  ros::Subscriber joints_sub_, program_sub_, safety_sub_, robot_mode_sub_, speed_sub_;  // last, so destroyed first
  ros::Timer timer_;
};

}  // namespace gic::ros_bridge

PLUGINLIB_EXPORT_CLASS(gic::ros_bridge::ArmMonitorNodelet, nodelet::Nodelet)
