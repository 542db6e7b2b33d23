#include "grasp_in_clutter/core/base/arm_hold.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace gic
{

ArmHold::ArmHold(ArmHoldOptions options) : options_(std::move(options)), seen_(options_.joints.size())
{
  if (options_.joints.empty()) throw std::invalid_argument("arm hold: no joints given");
  if (options_.joints.size() != options_.positions.size())
    throw std::invalid_argument("arm hold: " + std::to_string(options_.joints.size()) + " joints but " +
                                std::to_string(options_.positions.size()) + " hold positions");
  for (double p : options_.positions)
    if (!std::isfinite(p)) throw std::invalid_argument("arm hold: a hold position is not finite");
  if (!(options_.tolerance > 0.0)) throw std::invalid_argument("arm hold: the tolerance must be positive");
  if (!(options_.timeout > 0.0)) throw std::invalid_argument("arm hold: the timeout must be positive");
}

void ArmHold::onJointStates(const std::vector<std::string>& names, const std::vector<double>& positions, double now)
{
  // A message may carry other joints or only some: each hold joint keeps its
  // last position. Only a message with a hold joint says the arm's driver is
  // alive: on the robot the Ridgeback's wheels come on /joint_states too, at
  // 50 Hz from another publisher.
  bool arm = false;
  for (size_t i = 0; i < names.size() && i < positions.size(); ++i)
    for (size_t j = 0; j < options_.joints.size(); ++j)
      if (names[i] == options_.joints[j])
      {
        seen_[j] = positions[i];
        arm = true;
      }
  if (arm) joints_at_ = now;
}

void ArmHold::onProgramRunning(bool running, double now)
{
  program_running_ = running;
  program_at_ = now;
}

void ArmHold::onSafetyMode(int mode)
{
  safety_mode_ = mode;
}

void ArmHold::onRobotMode(int mode)
{
  robot_mode_ = mode;
}

void ArmHold::onSpeedScaling(double factor)
{
  speed_scaling_ = factor;
}

namespace
{

// ur_dashboard_msgs/SafetyMode's constants, 1 to 13.
std::string safetyModeName(int mode)
{
  static const char* names[] = {"NORMAL",         "REDUCED",
                                "PROTECTIVE_STOP", "RECOVERY",
                                "SAFEGUARD_STOP",  "SYSTEM_EMERGENCY_STOP",
                                "ROBOT_EMERGENCY_STOP", "VIOLATION",
                                "FAULT",           "VALIDATE_JOINT_ID",
                                "UNDEFINED_SAFETY_MODE", "AUTOMATIC_MODE_SAFEGUARD_STOP",
                                "SYSTEM_THREE_POSITION_ENABLING_STOP"};
  return mode >= 1 && mode <= 13 ? names[mode - 1] : "unknown";
}

// ur_dashboard_msgs/RobotMode's constants, -1 to 8.
std::string robotModeName(int mode)
{
  static const char* names[] = {"NO_CONTROLLER", "DISCONNECTED", "CONFIRM_SAFETY", "BOOTING",          "POWER_OFF",
                                "POWER_ON",      "IDLE",         "BACKDRIVE",      "RUNNING",          "UPDATING_FIRMWARE"};
  return mode >= -1 && mode <= 8 ? names[mode + 1] : "unknown";
}

}  // namespace

std::optional<std::string> ArmHold::fault(double now, bool count_silence) const
{
  char text[200];
  constexpr int kNormal = 1, kReduced = 2, kRunning = 7;
  if (safety_mode_ && *safety_mode_ != kNormal && *safety_mode_ != kReduced)
    return "the UR arm's safety mode is " + safetyModeName(*safety_mode_) + " (" + std::to_string(*safety_mode_) +
           "): the arm is stopped";
  if (robot_mode_ && *robot_mode_ != kRunning)
    return "the UR arm's robot mode is " + robotModeName(*robot_mode_) + " (" + std::to_string(*robot_mode_) +
           "), not RUNNING";
  // robot_program_running is latched and sent on change: the last one holds.
  if (program_at_ && !program_running_)
    return std::string("the UR robot program is not running (a protective stop or a halt)");
  if (!program_at_ && count_silence) return std::string("no robot_program_running from the UR driver yet");
  // Not above 0 (NaN included): the program is paused, or the slider at 0.
  if (speed_scaling_ && !(*speed_scaling_ > 1e-3))
    return std::string("the UR robot program is paused (speed_scaling_factor 0): press play on the teach pendant");
  const bool joints_silent = !joints_at_ || now - *joints_at_ > options_.timeout;
  if (joints_silent)
  {
    // While the drivers start, only a driver not heard yet may be silent: one
    // that was heard and went quiet has died.
    if (!count_silence && !joints_at_) return std::nullopt;
    std::snprintf(text, sizeof text, "no joint states from the arm for over %.2f s", options_.timeout);
    return std::string(text);
  }
  for (size_t j = 0; j < options_.joints.size(); ++j)
  {
    if (!seen_[j]) return "joint " + options_.joints[j] + " is not in the joint states";
    if (!std::isfinite(*seen_[j])) return "joint " + options_.joints[j] + "'s position is not finite";
    const double off = std::abs(*seen_[j] - options_.positions[j]);
    if (off > options_.tolerance)
    {
      std::snprintf(text, sizeof text, "joint %s is %.3f rad from its hold pose (tolerance %.3f): the arm moved",
                    options_.joints[j].c_str(), off, options_.tolerance);
      return std::string(text);
    }
  }
  return std::nullopt;
}

}  // namespace gic
