#include "grasp_in_clutter/core/base/command_stream.h"

#include <algorithm>

namespace gic
{

void CommandStream::take(const StreamOrder& order)
{
  if (order.serial == order_.serial)
  {
    order_.follow_up = order.follow_up;
    return;
  }
  order_ = order;
  done_ = false;
}

std::optional<Eigen::Vector4d> CommandStream::tick(double now, bool stop_requested, bool robot_tracked)
{
  if (done_) return std::nullopt;
  switch (order_.kind)
  {
    case StreamOrder::Kind::kNone:
      done_ = true;
      return std::nullopt;
    case StreamOrder::Kind::kZero:
      done_ = true;
      return Eigen::Vector4d::Zero();
    case StreamOrder::Kind::kHold:
      // The plan's thread watches a hold itself (stop, tracking, the grace).
      if (now < order_.until) return order_.command;
      done_ = true;
      return std::nullopt;
    case StreamOrder::Kind::kCoast:
      // A stop, a lost robot, or a re-plan so late that the planner may have
      // hung: zero now (the executor ends or pauses the run when it returns;
      // a hung one never commands again).
      if (stop_requested || !robot_tracked || now > order_.until + coast_limit_)
      {
        done_ = true;
        return Eigen::Vector4d::Zero();
      }
      if (now < order_.until) return order_.command;
      // A late plan: the robot slows down rather than stop.
      return order_.follow_up * std::max(0.0, 1.0 - (now - order_.until) / coast_limit_);
  }
  return std::nullopt;
}

}  // namespace gic
