// The Robotiq 2F's activation as the adapter drives it, read from the
// driver's status alone. The driver (robotiq_2f_gripper_control's
// Robotiq2FGripperRtuNode.py) keeps only the latest command and writes it
// once a loop, so each write is held as the latest until the status shows
// that the gripper took it: a reset written and then an activation 0.1 s
// later would lose the reset, and a gripper already at rACT 1 (after a major
// fault, say 0x0D or an automatic release) would never see the 0 -> 1 edge
// it needs. ROS-free, on a clock the caller passes.
//
//   first status    active (gSTA 3, no fault that needs a reset): done;
//                   otherwise reset
//   reset           write rACT 0 until the status shows it (gACT 0, gSTA 0)
//   activate        write rACT 1 until gSTA 3
//   failed          a fault that needs a reset during the activation, or no
//                   activation within `timeout` of the first status
#pragma once

#include <cstdint>
#include <string>

namespace gic
{

struct RobotiqStatus
{
  std::uint8_t gACT = 0, gSTA = 0, gFLT = 0;
};

class RobotiqActivation
{
public:
  enum class Write
  {
    kNothing,   // active (commands may go out) or failed
    kReset,     // rACT 0
    kActivate,  // rACT 1, rGTO 0
  };

  explicit RobotiqActivation(double timeout) : timeout_(timeout) {}

  void onStatus(const RobotiqStatus& status, double now);
  Write write() const;
  bool active() const { return state_ == State::kActive; }
  // Why the activation failed, naming the gripper's state; "" unless it did.
  const std::string& failure() const { return failure_; }

private:
  enum class State
  {
    kUnknown,
    kReset,
    kActivate,
    kActive,
    kFailed
  };
  void fail(const std::string& why, const RobotiqStatus& status);

  double timeout_;
  State state_ = State::kUnknown;
  double started_ = 0.0;
  std::string failure_;
};

}  // namespace gic
