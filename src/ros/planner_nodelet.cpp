// planner: serves the GraspInClutter action. For each goal it runs OR
// (Alg. 2) or NR (Alg. 3) from the core over RosExecutionWorld, with
// x_current from /world_state and a planning model built from the scene
// description it is given (shapes, masses, frictions; the poses come from
// the world state). After move_base: the server is started last, the
// execute callback polls for preemption and shutdown through the run's
// stop hook, every abort carries a sentence, and the robot is commanded to
// zero on every way out. Publishes the planned gripper path and markers, and
// on /diagnostics whether a goal runs, its progress and the last outcome.
#include <actionlib/server/simple_action_server.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <grasp_in_clutter/GraspInClutterAction.h>
#include <grasp_in_clutter/LoadScene.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/String.h>
#include <visualization_msgs/MarkerArray.h>
#include <pluginlib/class_list_macros.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>

#include "grasp_in_clutter/core/common/thread_priority.h"
#include "grasp_in_clutter/core/planning/replanning.h"
#include "grasp_in_clutter/ros/conversions.h"
#include "grasp_in_clutter/ros/memory_policy.h"
#include "grasp_in_clutter/ros/params.h"
#include "grasp_in_clutter/ros/plan_markers.h"
#include "grasp_in_clutter/ros/ros_execution_world.h"
#include "grasp_in_clutter/ros/start_up.h"

namespace gic::ros_bridge
{

using grasp_in_clutter::GraspInClutterAction;
using grasp_in_clutter::GraspInClutterGoalConstPtr;
using grasp_in_clutter::GraspInClutterResult;
using Server = actionlib::SimpleActionServer<GraspInClutterAction>;

class PlannerNodelet : public nodelet::Nodelet
{
public:
  ~PlannerNodelet() override
  {
    shutting_down_ = true;
    if (world_) world_->requestStop(true);
    if (server_) server_->shutdown();
  }

private:
  void onInit() override
  {
    keepLargeBuffersMapped();  // before the first MuJoCo buffer
    startOrExplain(getName(), [this] { start(); });
  }

  void start()
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    frame_ = framesParam(pnh).table();
    const std::string world_config = param<std::string>(pnh, "world_config", defaultConfigDir() + "/world.yaml");
    const std::string planner_config = param<std::string>(pnh, "planner_config", defaultConfigDir() + "/planner.yaml");
    const SceneRequest scene = sceneParams(pnh);
    loadOptions(pnh, planner_config);
    world_options_ = loadWorldOptions(world_config);
    options_.pbsto.threads = param(pnh, "threads", options_.pbsto.threads);
    // config/robot.yaml, loaded into ~: the base controller's limits, which
    // every rollout applies as the base will.
    base_ = baseParams(pnh);
    model_ = WorldModel::build(sceneFrom(scene, true), world_options_,
                               scene.scene_file.empty() ? "random scene" : scene.scene_file);
    state_wait_ = positiveParam(pnh, "state_wait", 3.0);
    const double coast_limit = positiveParam(pnh, "coast_limit", 2.0);
    world_ = std::make_unique<RosExecutionWorld>(
        nh, model_, positiveParam(pnh, "command_rate", 50.0), positiveParam(pnh, "state_timeout", 0.5),
        positiveParam(pnh, "robot_grace", 3.0), param<std::string>(pnh, "robot_body", "ridgeback"), coast_limit,
        param(pnh, "realtime_priority", 0));
    const double overrun_max = options_.feasibility.backoff_plan_overrun_max;
    if (options_.replan.overlap && (overrun_max == 0.0 || overrun_max >= coast_limit))
      NODELET_WARN("planner: feasibility.backoff_plan_overrun_max (%.2f s, 0 = none) is not below ~coast_limit "
                   "(%.2f s): a late fresh plan can outlast the coast limit, and the robot stops for it",
                   overrun_max, coast_limit);
    subscribeEStop(nh);
    // The Robotiq adapter's gOBJ, reported beside the mocap's verdict.
    object_report_wait_ = positiveParam(pnh, "object_report_wait", 1.0);
    object_sub_ = nh.subscribe<std_msgs::Bool>("gripper/object_detected", 1,
                                               [this](const std_msgs::Bool::ConstPtr& m)
                                               {
                                                 {
                                                   std::lock_guard<std::mutex> lock(object_mutex_);
                                                   object_detected_ = m->data;
                                                 }
                                                 object_reported_.notify_all();
                                               });
    // A new planning scene between goals (the simulator's load_scene has its twin).
    scene_srv_ = pnh.advertiseService("load_scene", &PlannerNodelet::onLoadScene, this);
    path_pub_ = nh.advertise<nav_msgs::Path>("grasp_in_clutter/planned_path", 1, true);
    marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("grasp_in_clutter/markers", 1, true);
    server_ = std::make_unique<Server>(
        nh, "grasp_in_clutter", [this](const GraspInClutterGoalConstPtr& goal) { execute(goal); }, false);
    // A preempt (cancel or a new goal) ends the action being executed at the
    // next command cycle, not only between actions.
    server_->registerPreemptCallback([this] { world_->requestStop(true); });
    diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh);
    diagnostics_->setHardwareID("planner");
    diagnostics_->add("planner", this, &PlannerNodelet::diagnose);
    diagnostics_timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { diagnostics_->update(); });
    server_->start();
    NODELET_INFO("planner: serving grasp_in_clutter with %zu objects in the planning scene",
                 model_->scene().objects.size());
  }

  // The planner's options: the stack's own choices (~stack_config,
  // config/planner_stack.yaml: overlap on, planning charged its wall time),
  // the user's ~planner_config over them, and the launch files' arguments.
  void loadOptions(const ros::NodeHandle& pnh, const std::string& planner_config)
  {
    // A bad file stops the nodelet here, with the file and the field named.
    const std::string stack_config =
        param<std::string>(pnh, "stack_config", defaultConfigDir() + "/planner_stack.yaml");
    options_ = loadPlannerOptions(planner_config, loadPlannerOptions(stack_config));
    // false: the paper's blocking Alg. 2 (robot.launch's and sim.launch's overlap argument).
    options_.replan.overlap = param(pnh, "overlap", options_.replan.overlap);
    // How long before an action ends its re-plan starts (replan.overlap_lead
    // by default); a re-plan that takes longer is late and the plan in force
    // runs on (late.test sets it too short for any re-plan).
    options_.replan.overlap_lead = positiveParam(pnh, "overlap_lead", options_.replan.overlap_lead);
    if (options_.replan.overlap_lead + PlannerConstants::kOverlapVelocityWindow >= options_.pbsto.control_duration)
      throw std::invalid_argument("parameter " + pnh.resolveName("overlap_lead") +
                                  " with the 50 ms velocity window must be shorter than pbsto.control_duration");
  }

  void subscribeEStop(ros::NodeHandle& nh)
  {
    // Who pressed the e-stop and why (the arm monitor says so), for the goal's message.
    estop_reason_sub_ = nh.subscribe<std_msgs::String>("e_stop_reason", 1,
                                                       [this](const std_msgs::String::ConstPtr& m)
                                                       {
                                                         std::lock_guard<std::mutex> lock(status_mutex_);
                                                         estop_reason_ = m->data;
                                                       });
    estop_sub_ = nh.subscribe<std_msgs::Bool>("e_stop", 1,
                                              [this](const std_msgs::Bool::ConstPtr& m)
                                              {
                                                if (m->data && !estopped_) world_->requestStop(true);
                                                estopped_ = m->data;
                                                if (!m->data)  // released: the next press says its own why
                                                {
                                                  std::lock_guard<std::mutex> lock(status_mutex_);
                                                  estop_reason_.clear();
                                                }
                                              });
  }

  bool onLoadScene(grasp_in_clutter::LoadScene::Request& req, grasp_in_clutter::LoadScene::Response& res)
  {
    if (server_->isActive())
    {
      res.success = false;
      res.message = "a goal is active: the planning scene changes only between goals";
      return true;
    }
    try
    {
      auto model = WorldModel::build(sceneFrom(sceneRequestOf(req), true), world_options_,
                                     req.scene_file.empty() ? "random scene" : req.scene_file);
      std::lock_guard<std::mutex> lock(model_mutex_);
      model_ = model;
      planner_.reset();  // built for the new scene at the next goal
      world_->setModel(model);
      res.success = true;
      res.message = "planning scene loaded";
    }
    catch (const std::exception& e)
    {
      res.success = false;
      res.message = e.what();
    }
    return true;
  }

  void finish(uint8_t outcome, const std::string& message, GraspInClutterResult result = {})
  {
    world_->stop();
    {
      std::lock_guard<std::mutex> lock(status_mutex_);
      status_ = "waiting for a goal";
      last_outcome_ = outcome;
      last_message_ = message;
    }
    result.outcome = outcome;
    result.message = message;
    if (outcome == GraspInClutterResult::SUCCEEDED)
    {
      server_->setSucceeded(result, message);
    }
    else if (outcome == GraspInClutterResult::PREEMPTED)
    {
      server_->setPreempted(result, message);
    }
    else
    {
      NODELET_WARN("planner: goal aborted: %s", message.c_str());
      server_->setAborted(result, message);
    }
  }

  void execute(const GraspInClutterGoalConstPtr& goal)
  {
    runAtNormalPriority();  // a goal plans: it must not starve the command stream (thread_priority.h)
    std::lock_guard<std::mutex> lock(model_mutex_);
    world_->requestStop(false);
    world_->clearStateLost();
    const int target = goal->target.empty() ? -1 : model_->scene().indexOf(goal->target);
    if (auto refused = refusal(*goal, target)) return finish(refused->first, refused->second);
    const double time_limit = goal->time_limit.toSec() > 0 ? goal->time_limit.toSec() : options_.replan.time_limit;
    try
    {
      // One planner per planning scene, kept across goals: its threads and
      // per-worker mjData are allocated when the scene changes, not per goal.
      if (!planner_) planner_ = std::make_unique<Pbsto>(model_, options_, target, base_);
      planner_->setTarget(target);
      const Strategy strategy = goal->strategy == grasp_in_clutter::GraspInClutterGoal::NAIVE_REPLANNING
                                    ? Strategy::kNaiveReplanning
                                    : Strategy::kOnlineReplanning;
      const RunResult r = runStrategy(strategy, *planner_, *world_,
                                      static_cast<std::uint64_t>(ros::Time::now().toNSec()), hooks(target), time_limit);
      finishRun(r);
    }
    catch (const std::exception& e)
    {
      return finish(GraspInClutterResult::PLANNER_ERROR, std::string("planner failed: ") + e.what());
    }
  }

  // Why a goal cannot start (its outcome and a sentence), or nothing.
  std::optional<std::pair<uint8_t, std::string>> refusal(const grasp_in_clutter::GraspInClutterGoal& goal, int target)
  {
    using R = GraspInClutterResult;
    if (estopped_)
      return {{R::E_STOPPED, "the e-stop is pressed" + estopReason() + ": release it (e_stop false) first"}};
    if (target < 0)
      return {{R::INVALID_GOAL, goal.target.empty() ? "the goal names no target"
                                                    : "unknown target '" + forLog(goal.target) +
                                                          "': no such object in the planning scene"}};
    if (goal.time_limit < ros::Duration(0))
      return {{R::INVALID_GOAL, "time_limit is negative (" + std::to_string(goal.time_limit.toSec()) +
                                    " s): give a positive duration, or 0 for the configured default"}};
    if (goal.strategy > grasp_in_clutter::GraspInClutterGoal::NAIVE_REPLANNING)
      return {{R::INVALID_GOAL, "unknown strategy " + std::to_string(goal.strategy)}};
    if (!world_->waitForState(state_wait_))
      return {{R::NO_STATE, "no world state with a tracked robot within " + std::to_string(state_wait_) + " s"}};
    if (const std::string fault = world_->stateFault(); !fault.empty())
      return {{R::STATE_FAULT, "the state estimator reports: " + fault}};
    return std::nullopt;
  }

  // The run's stop request, feedback and published plans.
  RunHooks hooks(int target)
  {
    RunHooks hooks;
    hooks.stop_requested = [this]
    {
      const bool stop = shutting_down_ || !ros::ok() || estopped_ || server_->isPreemptRequested() ||
                        !world_->stateFault().empty();
      if (stop) world_->requestStop(true);
      return stop;
    };
    hooks.on_progress = [this](const Progress& p)
    {
      {
        std::lock_guard<std::mutex> lock(status_mutex_);
        status_ = std::string("goal active: ") + phaseName(p.phase) + ", " + std::to_string(p.executed_actions) +
                  " actions, " + std::to_string(p.replans) + " re-plans (" + std::to_string(p.late_replans) + " late)";
      }
      grasp_in_clutter::GraspInClutterFeedback f;
      f.phase = phaseName(p.phase);
      f.executed_actions = p.executed_actions;
      f.replans = p.replans;
      f.late_replans = p.late_replans;
      f.predicted_cost = p.predicted_cost;
      f.state_deviation = p.state_deviation;
      f.last_replan_time = ros::Duration(p.last_replan_s);
      // The planner keeps planning with a stale object's last pose; say which.
      f.stale_objects = world_->staleObjects();
      server_->publishFeedback(f);
    };
    hooks.on_plan = [this, target](const Trajectory& plan) { publishPlan(plan.states, target); };
    return hooks;
  }

  // The gripper's gOBJ at the goal's end. After a grasp the Robotiq may not
  // have reported the stalled fingers yet (its status comes at a few Hz):
  // wait up to ~object_report_wait for it, if a gripper reports at all.
  bool objectDetected(bool grasped)
  {
    std::unique_lock<std::mutex> lock(object_mutex_);
    if (grasped && object_sub_.getNumPublishers() > 0)
      object_reported_.wait_for(lock, std::chrono::duration<double>(object_report_wait_),
                                [this] { return object_detected_; });
    return object_detected_;
  }

  // The action's result for a run that ended.
  void finishRun(const RunResult& r)
  {
    using R = GraspInClutterResult;
    R result;
    result.grasped = r.grasped;
    result.object_detected = objectDetected(r.grasped);
    result.replans = r.replans;
    result.late_replans = r.late_replans;
    result.fresh_plans = static_cast<std::uint32_t>(std::count(r.replan_fresh.begin(), r.replan_fresh.end(), true));
    result.execution_cost = r.execution_cost;
    result.elapsed = ros::Duration(r.elapsed_s);
    result.initial_planning_time = ros::Duration(r.initial_plan_s);
    if (shutting_down_ || !ros::ok())
      return finish(R::PLANNER_ERROR, "the planner is shutting down: the robot was stopped", result);
    if (estopped_)
      return finish(R::E_STOPPED,
                    "the e-stop was pressed" + estopReason() + ": the goal ended and the robot is held at zero",
                    result);
    if (world_->stateLost()) return finish(R::NO_STATE, r.message, result);
    if (const std::string fault = world_->stateFault(); !fault.empty())
      return finish(R::STATE_FAULT, "the state estimator reports: " + fault, result);
    switch (r.outcome)
    {
      case Outcome::kSucceeded: return finish(R::SUCCEEDED, r.message, result);
      case Outcome::kNotHeld: return finish(R::NOT_HELD, r.message, result);
      case Outcome::kObjectDropped: return finish(R::OBJECT_DROPPED, r.message, result);
      case Outcome::kTimedOut: return finish(R::TIMED_OUT, r.message, result);
      case Outcome::kStopped: return finish(R::PREEMPTED, "the goal was preempted or cancelled", result);
      case Outcome::kError: return finish(R::PLANNER_ERROR, r.message, result);
    }
  }

  // " (reason)" when the e-stop's presser said why, else nothing.
  std::string estopReason()
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    return estop_reason_.empty() ? "" : " (" + estop_reason_ + ")";
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    using R = GraspInClutterResult;
    const bool failed = last_outcome_ != R::UNKNOWN && last_outcome_ != R::SUCCEEDED && last_outcome_ != R::PREEMPTED;
    status.summary(failed ? diagnostic_msgs::DiagnosticStatus::WARN : diagnostic_msgs::DiagnosticStatus::OK, status_);
    status.add("last outcome", static_cast<int>(last_outcome_));
    status.add("last message", last_message_);
    status.add("e-stop", estopped_.load());
  }

  void publishPlan(const std::vector<WorldState>& states, int target)
  {
    if (states.empty()) return;
    std_msgs::Header header;
    header.frame_id = frame_;
    header.stamp = ros::Time::now();
    path_pub_.publish(plannedPath(states, *model_, header));
    marker_pub_.publish(planMarkers(states, *model_, target, header));
  }

  std::string frame_;
  PlannerOptions options_;
  std::shared_ptr<const WorldModel> model_;
  BaseConfig base_;
  std::unique_ptr<Pbsto> planner_;  // for model_; rebuilt when the scene changes
  WorldOptions world_options_;
  std::mutex model_mutex_;  // held by a goal, so the scene changes only between goals
  ros::ServiceServer scene_srv_;
  double state_wait_ = 3.0;
  std::unique_ptr<RosExecutionWorld> world_;
  std::unique_ptr<Server> server_;
  ros::Publisher path_pub_, marker_pub_;
  std::atomic<bool> shutting_down_{false}, estopped_{false};
  std::mutex object_mutex_;  // the gripper's gOBJ, as the adapter reports it
  std::condition_variable object_reported_;
  bool object_detected_ = false;
  double object_report_wait_ = 1.0;
  std::mutex status_mutex_;  // the diagnostics' view of the goals
  std::string status_ = "waiting for a goal", last_message_, estop_reason_;
  uint8_t last_outcome_ = GraspInClutterResult::UNKNOWN;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
  ros::Timer diagnostics_timer_;                  // after diagnostics_, so destroyed before it
  ros::Subscriber estop_sub_, estop_reason_sub_, object_sub_;  // after what they write, so destroyed before it
};

}  // namespace gic::ros_bridge

PLUGINLIB_EXPORT_CLASS(gic::ros_bridge::PlannerNodelet, nodelet::Nodelet)
