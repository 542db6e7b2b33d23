// What the command thread sends at each tick of the command rate, from the
// latest order of the thread that runs the plan. It knows no clock and no
// ROS: the caller passes the time (tests step it), and the orders come
// through a LatestValue, so that the command thread never waits on the
// plan's thread.
//
//   hold u until t   u until t, then nothing: what follows is the caller's
//                    (the next order comes on time, or the base's own
//                    command timeout stops it)
//   coast u to end   u until the action's end, then the follow-up (the old
//                    plan's next control) while a late plan runs, slowing
//                    from its speed at the end to none at end + coast_limit;
//                    past the limit (a hung planner), a stop request or an
//                    untracked robot: zero once, then nothing
//   zero             zero once, then nothing
//   none             nothing (the caller's next order follows at once)
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>

namespace gic
{

struct StreamOrder
{
  enum class Kind : std::uint8_t
  {
    kNone,
    kZero,
    kHold,
    kCoast
  };
  Kind kind = Kind::kNone;
  Eigen::Vector4d command = Eigen::Vector4d::Zero();    // held or coasted
  double until = 0.0;                                   // kHold: the hold's end; kCoast: the action's end [s]
  Eigen::Vector4d follow_up = Eigen::Vector4d::Zero();  // kCoast: from the action's end on
  // Numbers each order; an order with the number of the one in force only
  // changes its follow-up (a zero already sent stays sent).
  std::uint64_t serial = 0;
};

class CommandStream
{
public:
  explicit CommandStream(double coast_limit) : coast_limit_(coast_limit) {}

  void take(const StreamOrder& order);

  // The command to send at `now` (the orders' clock), or nothing.
  std::optional<Eigen::Vector4d> tick(double now, bool stop_requested, bool robot_tracked);

private:
  double coast_limit_;
  StreamOrder order_;
  bool done_ = true;  // the order in force has run out
};

}  // namespace gic
