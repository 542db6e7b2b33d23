#include "grasp_in_clutter/ros/ros_execution_world.h"

#include <grasp_in_clutter/GripperVelocity.h>

#include <algorithm>
#include <stdexcept>

#include "grasp_in_clutter/ros/conversions.h"

namespace gic::ros_bridge
{

RosExecutionWorld::RosExecutionWorld(ros::NodeHandle& nh, std::shared_ptr<const WorldModel> planning_model,
                                     double command_rate, double state_timeout, double robot_grace,
                                     std::string robot_body, double coast_limit)
  : model_(std::move(planning_model)),
    coast_limit_(coast_limit),
    command_rate_(command_rate),
    state_timeout_(state_timeout),
    robot_grace_(robot_grace),
    robot_body_(std::move(robot_body))
{
  command_pub_ = nh.advertise<grasp_in_clutter::GripperVelocity>("gripper_velocity", 1);
  state_sub_ = nh.subscribe("world_state", 1, &RosExecutionWorld::onState, this);
  streamer_ = std::thread([this] { stream(); });
}

RosExecutionWorld::~RosExecutionWorld()
{
  shutdown_ = true;
  streamer_.join();
}

// Wall-clock rate: the thread must end at shutdown even when /clock stops.
void RosExecutionWorld::stream()
{
  ros::WallRate rate(command_rate_);
  while (!shutdown_)
  {
    {
      std::lock_guard<std::mutex> lock(command_mutex_);
      if (holding_)
      {
        if (ros::Time::now() < held_until_)
          publish(held_command_);
        else
          holding_ = false;  // what follows is the caller's: coast(), the next action, or stop()
      }
      else if (coasting_)
      {
        // A stop, a lost robot, or a re-plan so late that the planner may
        // have hung: zero now (the executor ends or pauses the run when it
        // returns; a hung one never commands again).
        if (stop_requested_ || !ros::ok() || !robotTracked() ||
            ros::Time::now() > action_end_ + ros::Duration(coast_limit_))
        {
          coasting_ = false;
          publish(Control::Zero());
        }
        else if (ros::Time::now() < action_end_)
        {
          publish(coast_command_);
        }
        else
        {
          // A late plan: the robot slows down, from the follow-up's speed at
          // the action's end to none at the coast limit, rather than stop.
          const double late = (ros::Time::now() - action_end_).toSec();
          publish(follow_up_ * std::max(0.0, 1.0 - late / coast_limit_));
        }
      }
    }
    rate.sleep();
  }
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
    std::lock_guard<std::mutex> lock(command_mutex_);
    follow_up_ = u;
  }
  if (!hold(u, run_for, problem)) return false;
  coast(u);
  return true;
}

bool RosExecutionWorld::continueAction(double until, std::string& problem)
{
  {
    std::lock_guard<std::mutex> lock(command_mutex_);
    holding_ = coasting_ = false;
  }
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
  if (part_end < action_end_) coast(pending_control_);  // more parts to come
  return true;
}

void RosExecutionWorld::setFollowUp(const Control& next)
{
  std::lock_guard<std::mutex> lock(command_mutex_);
  follow_up_ = next;
}

void RosExecutionWorld::coast(const Control& u)
{
  std::lock_guard<std::mutex> lock(command_mutex_);
  holding_ = false;
  coast_command_ = u;
  coasting_ = true;
  publish(u);  // no wait for the command thread's next period
}

void RosExecutionWorld::streamHeld(const Control& u, ros::Time until)
{
  std::lock_guard<std::mutex> lock(command_mutex_);
  coasting_ = false;
  held_command_ = u;
  held_until_ = until;
  holding_ = true;
  publish(u);  // no wait for the command thread's next period
}

void RosExecutionWorld::onState(const grasp_in_clutter::WorldState::ConstPtr& msg)
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = msg;
    latest_arrival_ = ros::Time::now();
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
  streamHeld(u, end);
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
      streamHeld(u, end);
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
  std::lock_guard<std::mutex> lock(command_mutex_);
  holding_ = coasting_ = false;
  publish(Control::Zero());
}

}  // namespace gic::ros_bridge
