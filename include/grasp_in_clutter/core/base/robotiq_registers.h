// The Robotiq 2F gripper's registers as its ROS driver
// (robotiq_2f_gripper_control) has them: rPR / gPO, a position byte (0 open,
// 255 closed), for the opening in metres the stack speaks; the fault codes of
// gFLT in words; and the rule for writing commands. The driver writes only
// the latest command, once a loop (about 2.2 Hz over Modbus RTU, ros-
// industrial robotiq issue 201), so a command is published only when its
// byte changes, and at most every min_write_period. ROS-free; the
// robotiq_adapter nodelet uses it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace gic
{

struct RobotiqOptions
{
  double max_opening = 0.14;     // m between the fingers at open_byte (2F-140)
  int open_byte = 0;             // rPR of the fully open gripper
  int closed_byte = 255;         // rPR of the closed gripper (0 m)
  int speed = 80;                // rSP: 30 + 80/255 x 220 = 100 mm/s, the model's opening speed
  int force = 10;                // rFR: near the 2F-140's lowest (10 N at 0), as the model assumes
  double min_write_period = 0.1; // s: at most 10 Hz
  double resend_after = 1.0;     // s: a command the status does not echo (gPR) by then is written again
  double activation_timeout = 10.0;  // s from the first status to an active gripper (robotiq_activation.h)
  double close_threshold = 0.003;  // m a request must lie below the fingers to be a closing
};

// Throws std::invalid_argument naming the bad field.
void validate(const RobotiqOptions& o);

// The position byte for an opening [m] (clamped to the stroke) and back.
std::uint8_t positionByte(double opening, const RobotiqOptions& o);
double openingFromByte(std::uint8_t position, const RobotiqOptions& o);

// What to write for a requested opening with the fingers at `position`
// (gPO). A closing (the request below the fingers by more than
// close_threshold) writes closed_byte: the gripper closes until it meets the
// object, with force rFR, holds it, and reports gOBJ 2, as the model's
// closing pushes until it stalls. An opening writes the request's byte.
// Within the threshold nothing new is written (the request follows the
// fingers while the planner keeps the opening).
std::optional<std::uint8_t> commandByte(double requested_opening, std::uint8_t position, const RobotiqOptions& o);

// gFLT in words (the 2F-85/2F-140 manual, section 4.4); "" for 0.
std::string robotiqFaultText(std::uint8_t fault);
// A major fault (0x0A and up): only a reset and a new activation (a rising
// edge of rACT) clear it. The minor ones (0x05, 0x07, 0x08, 0x09) clear
// themselves.
bool robotiqFaultNeedsReset(std::uint8_t fault);

// Whether a command byte goes out now: it differs from the last one written,
// and the last write is at least min_write_period ago. A changed byte held
// back is written at the first call after the period (call it periodically).
// A write the driver never took (its status's gPR still not the byte
// resend_after later: a message lost, say before the driver's subscription
// was connected) goes out again.
class RobotiqCommandGate
{
public:
  RobotiqCommandGate(double min_write_period, double resend_after)
    : period_(min_write_period), resend_after_(resend_after)
  {
  }
  bool shouldWrite(std::uint8_t position, double now);
  // The driver's status at `now`: gPR, the position request it holds.
  void echoed(std::uint8_t requested, double now);
  void forget() { last_.reset(); }  // after a re-activation: write the next one whatever it is

private:
  double period_, resend_after_;
  std::optional<std::uint8_t> last_;
  double last_at_ = -1e9;
};

}  // namespace gic
