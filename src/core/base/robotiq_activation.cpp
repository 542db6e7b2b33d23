#include "grasp_in_clutter/core/base/robotiq_activation.h"

#include <cstdio>

#include "grasp_in_clutter/core/base/robotiq_registers.h"

namespace gic
{

void RobotiqActivation::fail(const std::string& why, const RobotiqStatus& status)
{
  char registers[48];
  std::snprintf(registers, sizeof registers, "gACT %d, gSTA %d, gFLT 0x%02X", status.gACT, status.gSTA, status.gFLT);
  failure_ = "the Robotiq gripper " + why + " (" + registers +
             (status.gFLT ? ": " + robotiqFaultText(status.gFLT) : std::string()) + ")";
  state_ = State::kFailed;
}

void RobotiqActivation::onStatus(const RobotiqStatus& s, double now)
{
  const bool needs_reset = robotiqFaultNeedsReset(s.gFLT);
  switch (state_)
  {
    case State::kUnknown:
      started_ = now;
      state_ = s.gSTA == 3 && !needs_reset ? State::kActive : State::kReset;
      if (state_ == State::kActive) return;
      [[fallthrough]];  // a gripper already in reset activates at once
    case State::kReset:
      if (s.gACT == 0 && s.gSTA == 0) state_ = State::kActivate;
      break;
    case State::kActivate:
      if (needs_reset)
        fail("faulted while activating", s);
      else if (s.gSTA == 3)
        state_ = State::kActive;
      break;
    case State::kActive:
    case State::kFailed: return;
  }
  if ((state_ == State::kReset || state_ == State::kActivate) && now - started_ > timeout_)
  {
    char within[48];
    std::snprintf(within, sizeof within, " within %.1f s, robotiq/activation_timeout", timeout_);
    fail((state_ == State::kReset ? "did not reset" : "did not activate") + std::string(within), s);
  }
}

RobotiqActivation::Write RobotiqActivation::write() const
{
  switch (state_)
  {
    case State::kReset: return Write::kReset;
    case State::kActivate: return Write::kActivate;
    default: return Write::kNothing;
  }
}

}  // namespace gic
