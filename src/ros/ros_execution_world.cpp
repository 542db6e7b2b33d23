#include "grasp_in_clutter/ros/ros_execution_world.h"

#include <grasp_in_clutter/GripperVelocity.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <stdexcept>

#include "grasp_in_clutter/core/common/thread_priority.h"
#include "grasp_in_clutter/ros/conversions.h"

namespace gic::ros_bridge
{

RosExecutionWorld::RosExecutionWorld(ros::NodeHandle& nh, std::shared_ptr<const WorldModel> planning_model,
                                     double command_rate, double state_timeout, double robot_grace,
                                     std::string robot_body, double coast_limit, int realtime_priority)
  : model_(std::move(planning_model)),
    coast_limit_(coast_limit),
    command_rate_(command_rate),
    state_timeout_(state_timeout),
    robot_grace_(robot_grace),
    robot_body_(std::move(robot_body))
{
  sem_init(&wake_, 0, 0);
  command_pub_ = nh.advertise<grasp_in_clutter::GripperVelocity>("gripper_velocity", 1);
  state_sub_ = nh.subscribe("world_state", 1, &RosExecutionWorld::onState, this);
  // Under simulated time ros::Time::now() takes roscpp's clock lock, which
  // the /clock callback holds: the command thread stays normal there.
  if (ros::Time::isSimTime() && realtime_priority > 0)
  {
    ROS_INFO("planner: simulated time: the command thread runs at normal priority");
    realtime_priority = 0;
  }
  streamer_ = std::thread([this, realtime_priority] { stream(realtime_priority); });
  // The command thread has set its priority before it acts on an order.
  while (!started_) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (!realtime_refused_.empty())
    ROS_WARN("planner: the command thread runs at normal priority, and may pause on a busy machine: %s",
             realtime_refused_.c_str());
  else if (realtime_priority > 0)
    ROS_INFO("planner: the command thread runs SCHED_FIFO %d", realtime_priority);
}

RosExecutionWorld::~RosExecutionWorld()
{
  shutdown_ = true;
  sem_post(&wake_);
  streamer_.join();
  sem_destroy(&wake_);
}

namespace
{

timespec plus(timespec t, long ns)
{
  t.tv_nsec += ns;
  while (t.tv_nsec >= 1000000000L)
  {
    t.tv_nsec -= 1000000000L;
    ++t.tv_sec;
  }
  return t;
}

bool before(const timespec& a, const timespec& b)
{
  return a.tv_sec < b.tv_sec || (a.tv_sec == b.tv_sec && a.tv_nsec < b.tv_nsec);
}

}  // namespace

// On the monotonic clock: the thread must tick, and end at shutdown, even
// when /clock stops. It takes no lock of ours: the orders come through
// orders_, the robot's tracking through an atomic. (roscpp's publish takes
// only its own queue locks, which no thread holds across a callback.)
void RosExecutionWorld::stream(int realtime_priority)
{
  realtime_refused_ = runRealTime(realtime_priority);
  started_ = true;  // the constructor's wait ends
  CommandStream machine(coast_limit_);
  const long period_ns = static_cast<long>(1e9 / command_rate_);
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  next = plus(next, period_ns);
  while (!shutdown_)
  {
    const bool woken = sem_clockwait(&wake_, CLOCK_MONOTONIC, &next) == 0;
    StreamOrder order;
    const bool fresh = orders_.read(order);
    if (fresh) machine.take(order);
    if (woken && !fresh) continue;  // an order already taken, or the shutdown
    if (!woken)
    {
      timespec now{};
      clock_gettime(CLOCK_MONOTONIC, &now);
      next = plus(next, period_ns);
      if (before(next, now)) next = plus(now, period_ns);  // far behind: no burst to catch up
    }
    const ros::Time now = ros::Time::now();
    const std::int64_t arrival = tracked_arrival_ns_.load();
    const bool tracked = arrival >= 0 && static_cast<double>(now.toNSec() - arrival) * 1e-9 < state_timeout_;
    if (auto u = machine.tick(now.toSec(), stop_requested_ || !ros::ok(), tracked)) publish(*u);
    if (fresh) sent_serial_ = order.serial;
  }
}

void RosExecutionWorld::order(StreamOrder::Kind kind, const Control& u, ros::Time until)
{
  std::lock_guard<std::mutex> lock(order_mutex_);
  last_order_.kind = kind;
  last_order_.command = u;
  last_order_.until = until.toSec();
  last_order_.follow_up = follow_up_;
  ++last_order_.serial;
  orders_.write(last_order_);
  sem_post(&wake_);  // sent at once, not at the next period
}

bool RosExecutionWorld::startAction(const Control& u, double duration, double run_for, std::string& problem)
{
  action_start_ = ros::Time::now();
  action_end_ = action_start_ + ros::Duration(duration);
  pending_control_ = u;
  pending_done_ = run_for;  // actionTime(): the nominal times; the stream runs on wall time
  {
    // Until the caller says what follows, u itself runs on past the action's
    // end. A zero here would stop the base for a command period whenever the
    // stream ticked between the end and setFollowUp (a late re-plan's
    // prediction takes a few ms; late.test leads by 1 ms), and the coast
    // limit already zeroes a caller that never says.
    std::lock_guard<std::mutex> lock(order_mutex_);
    follow_up_ = u;
  }
  if (!hold(u, run_for, problem)) return false;
  order(StreamOrder::Kind::kCoast, u, action_end_);
  return true;
}

bool RosExecutionWorld::continueAction(double until, std::string& problem)
{
  order(StreamOrder::Kind::kNone);
  const ros::Time part_end = action_start_ + ros::Duration(until);
  pending_done_ = until;
  const double rest = (part_end - ros::Time::now()).toSec();
  if (rest <= 0.0 && (stop_requested_ || !ros::ok()))
  {
    stop();
    problem = "stopped on request";
    return false;
  }
  if (rest > 0.0 && !hold(pending_control_, rest, problem)) return false;
  if (part_end < action_end_) order(StreamOrder::Kind::kCoast, pending_control_, action_end_);  // more parts to come
  return true;
}

void RosExecutionWorld::setFollowUp(const Control& next)
{
  std::lock_guard<std::mutex> lock(order_mutex_);
  follow_up_ = next;
  last_order_.follow_up = next;  // the same serial: the order in force, its follow-up changed
  orders_.write(last_order_);
}

void RosExecutionWorld::onState(const grasp_in_clutter::WorldState::ConstPtr& msg)
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = msg;
    latest_arrival_ = ros::Time::now();
    tracked_arrival_ns_ = msg->robot_stale ? -1 : static_cast<std::int64_t>(latest_arrival_.toNSec());
  }
  arrived_.notify_all();
}

bool RosExecutionWorld::waitForState(double timeout)
{
  std::unique_lock<std::mutex> lock(mutex_);
  return arrived_.wait_for(
      lock, std::chrono::duration<double>(timeout),
      [this]
      { return latest_ && !latest_->robot_stale && (ros::Time::now() - latest_arrival_).toSec() < state_timeout_; });
}

bool RosExecutionWorld::robotTracked()
{
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_ && !latest_->robot_stale && (ros::Time::now() - latest_arrival_).toSec() < state_timeout_;
}

WorldState RosExecutionWorld::observe()
{
  if (!waitForState(robot_grace_))
  {
    state_lost_ = true;
    throw std::runtime_error("lost the robot: no world state with rigid body '" + robot_body_ + "' tracked for " +
                             std::to_string(robot_grace_) + " s");
  }
  grasp_in_clutter::WorldState::ConstPtr msg;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    msg = latest_;
  }
  WorldState x;
  std::string problem;
  if (!fromMessage(*msg, *model_, x, problem)) throw std::runtime_error(problem);
  model_->seatUprightObjects(x);  // as the study's execution world reports them
  return x;
}

std::vector<std::string> RosExecutionWorld::staleObjects()
{
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> names;
  if (latest_)
    for (const auto& o : latest_->objects)
      if (o.stale) names.push_back(o.name);
  return names;
}

std::string RosExecutionWorld::stateFault()
{
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_ ? latest_->fault : "";
}

void RosExecutionWorld::publish(const Control& u)
{
  grasp_in_clutter::GripperVelocity msg;
  msg.header.stamp = ros::Time::now();
  msg.x_dot = u[kRobotX];
  msg.y_dot = u[kRobotY];
  msg.rotation_dot = u[kRobotRotation];
  msg.opening_dot = u[kGripperOpening];
  command_pub_.publish(msg);
}

bool RosExecutionWorld::hold(const Control& u, double duration, std::string& problem)
{
  ros::Rate rate(command_rate_);
  const ros::Duration period(1.0 / command_rate_);
  ros::Time end = ros::Time::now() + ros::Duration(duration);
  order(StreamOrder::Kind::kHold, u, end);
  while (ros::Time::now() < end)
  {
    if (stop_requested_ || !ros::ok())
    {
      stop();
      problem = "stopped on request";
      return false;
    }
    if (!robotTracked())
    {
      // The robot's tracking is gone: stop, wait up to the grace for it to
      // come back, and then finish the action's remaining time.
      const ros::Time paused = ros::Time::now();
      ROS_WARN("planner: rigid body '%s' not tracked: robot stopped, waiting up to %.1f s", robot_body_.c_str(),
               robot_grace_);
      while (!robotTracked())
      {
        stop();
        if (stop_requested_ || !ros::ok())
        {
          problem = "stopped on request";
          return false;
        }
        if ((ros::Time::now() - paused).toSec() > robot_grace_)
        {
          state_lost_ = true;
          problem =
              "lost the robot: rigid body '" + robot_body_ + "' not tracked for " + std::to_string(robot_grace_) + " s";
          return false;
        }
        rate.sleep();
      }
      end += ros::Time::now() - paused;
      order(StreamOrder::Kind::kHold, u, end);
      ROS_INFO("planner: rigid body '%s' tracked again: resuming", robot_body_.c_str());
    }
    // The last period ends with the action, not after it: the next command
    // (the next action's, or the coasting stream's) follows at once.
    if (end - ros::Time::now() < period)
    {
      ros::Time::sleepUntil(end);
      break;
    }
    rate.sleep();
  }
  return true;
}

bool RosExecutionWorld::execute(const Control& u, double duration, std::string& problem)
{
  return hold(u, duration, problem);
}

bool RosExecutionWorld::closeGripper(int object, const Control& closing, double duration)
{
  std::string problem;
  const double opening_before = observe().robot[kGripperOpening];
  if (!hold(closing, duration, problem)) return false;
  stop();
  // Held: the fingers closed by at least 1 cm, stopped on something (not
  // shut) and the target is still between them. A gripper that did not move
  // holds nothing, whatever is between its fingers.
  const WorldState x = observe();
  constexpr double kLeast = 0.01;  // [m]
  return opening_before - x.robot[kGripperOpening] > kLeast && x.robot[kGripperOpening] > kLeast &&
         model_->inPregrasp(x, object);
}

void RosExecutionWorld::stop()
{
  order(StreamOrder::Kind::kZero);
  // The zero is sent when this returns. The command thread takes an order
  // within microseconds; one that has not in 0.1 s is stuck, and the zero is
  // sent from here.
  std::uint64_t serial;
  {
    std::lock_guard<std::mutex> lock(order_mutex_);
    serial = last_order_.serial;
  }
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
  while (sent_serial_.load() < serial)
  {
    if (shutdown_ || std::chrono::steady_clock::now() > give_up)
    {
      ROS_WARN_THROTTLE(1.0, "planner: the command thread did not send a stop in 0.1 s: zero sent from the goal");
      publish(Control::Zero());
      return;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

}  // namespace gic::ros_bridge
