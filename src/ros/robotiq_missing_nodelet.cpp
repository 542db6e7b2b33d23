// Built in place of the Robotiq adapter and emulator when CMake did not find
// robotiq_2f_gripper_control: the same two nodelet types, which refuse to
// start, naming the missing package and what to do, so that a launch file
// that loads them stops at once with that message instead of a plugin error
// buried in the manager's log.
#include <nodelet/nodelet.h>

#include <stdexcept>
#include <pluginlib/class_list_macros.hpp>

#include "grasp_in_clutter/ros/start_up.h"

namespace gic::ros_bridge
{

class RobotiqMissing : public nodelet::Nodelet
{
private:
  void onInit() override
  {
    startOrExplain(getName(),
                   []
                   {
                     throw std::runtime_error(
                         "grasp_in_clutter was built without robotiq_2f_gripper_control, so its Robotiq adapter "
                         "is not built. Build this package in one catkin workspace beside "
                         "robotiq_2f_gripper_control (README, \"On the real robot\"), or run a gripper driver "
                         "that speaks metres itself with gripper:=topics");
                   });
  }
};

class RobotiqAdapterNodelet : public RobotiqMissing
{
};
class RobotiqEmulatorNodelet : public RobotiqMissing
{
};

}  // namespace gic::ros_bridge

PLUGINLIB_EXPORT_CLASS(gic::ros_bridge::RobotiqAdapterNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(gic::ros_bridge::RobotiqEmulatorNodelet, nodelet::Nodelet)
