// Shared by the rostest clients: waiting on a condition, loading a scene into
// the running simulated stack and waiting until the estimator reports it, a
// rig that sends goals and watches what reaches the base, and a node's
// resident memory.
#pragma once

#include <actionlib/client/simple_action_client.h>
#include <geometry_msgs/Twist.h>
#include <grasp_in_clutter/GraspInClutterAction.h>
#include <grasp_in_clutter/GripperVelocity.h>
#include <grasp_in_clutter/LoadScene.h>
#include <grasp_in_clutter/WorldState.h>
#include <gtest/gtest.h>
#include <ros/master.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/String.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <atomic>
#include <cmath>
#include <deque>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace gic::test
{

inline bool waitFor(const std::function<bool()>& condition, double seconds)
{
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::WallTime::now() < end)
  {
    if (condition()) return true;
    ros::WallDuration(0.01).sleep();
  }
  return condition();
}

// Watches the simulator's ground truth and the estimator's /world_state.
class SceneSync
{
public:
  explicit SceneSync(ros::NodeHandle& nh)
  {
    truth_sub_ = nh.subscribe<grasp_in_clutter::WorldState>("sim_world/ground_truth", 1,
                                                            [this](const auto& m)
                                                            {
                                                              std::lock_guard<std::mutex> lock(mutex_);
                                                              truth_ = *m;
                                                            });
    state_sub_ = nh.subscribe<grasp_in_clutter::WorldState>("world_state", 1,
                                                            [this](const auto& m)
                                                            {
                                                              std::lock_guard<std::mutex> lock(mutex_);
                                                              state_ = *m;
                                                            });
  }
  grasp_in_clutter::WorldState groundTruth()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return truth_;
  }
  // The estimator reports the simulator's scene: the same objects, none
  // stale, the robot fresh and where the simulator has it.
  bool inStep()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (state_.robot_stale || state_.objects.empty() || state_.objects.size() != truth_.objects.size()) return false;
    if (std::hypot(state_.robot_x - truth_.robot_x, state_.robot_y - truth_.robot_y) > 1e-3) return false;
    for (size_t i = 0; i < state_.objects.size(); ++i)
    {
      const auto& a = state_.objects[i].pose.position;
      const auto& b = truth_.objects[i].pose.position;
      if (state_.objects[i].name != truth_.objects[i].name || state_.objects[i].stale ||
          std::hypot(a.x - b.x, a.y - b.y) > 0.05)  // observation noise of the highest level
        return false;
    }
    return true;
  }
  // Loads one scene into the simulator, the estimator and the planner (each
  // has load_scene) and waits until the estimator tracks it. Empty: all well.
  std::string load(int seed, const std::string& uncertainty, bool difficult = false)
  {
    for (const std::string service : {"sim_world/load_scene", "state_estimator/load_scene", "planner/load_scene"})
    {
      grasp_in_clutter::LoadScene srv;
      srv.request.seed = seed;
      srv.request.uncertainty = uncertainty;
      srv.request.difficult = difficult;
      // Waited for: on a loaded machine a node may still be starting.
      if (!ros::service::waitForService(service, ros::Duration(30.0))) return service + ": not advertised in 30 s";
      if (!ros::service::call(service, srv)) return service + ": the call failed";
      if (!srv.response.success) return service + ": " + srv.response.message;
    }
    if (!waitFor([this] { return inStep(); }, 30.0)) return "the estimator never reported the new scene in 30 s";
    return "";
  }

private:
  std::mutex mutex_;
  grasp_in_clutter::WorldState truth_, state_;
  // Last, so destroyed first: no callback writes into a destroyed member.
  ros::Subscriber truth_sub_, state_sub_;
};

using Client = actionlib::SimpleActionClient<grasp_in_clutter::GraspInClutterAction>;

// A client of the running simulated stack (stack.test, faults.test): two
// action clients, the publishers a test drives (gripper commands, e-stop,
// occlusion, a jammed gripper), what reaches /cmd_vel and, while recording,
// the planner's gripper_velocity stream. Helpers that ASSERT are called
// through ASSERT_NO_FATAL_FAILURE.
class StackRig
{
public:
  struct Twist
  {
    ros::WallTime at;
    double vx = 0, vy = 0, wz = 0;
  };
  struct Command
  {
    ros::WallTime arrived;
    grasp_in_clutter::GripperVelocity velocity;
  };

  StackRig() : client("grasp_in_clutter", true), second("grasp_in_clutter", true)
  {
    command_pub = nh.advertise<grasp_in_clutter::GripperVelocity>("gripper_velocity", 10);
    estop_pub = nh.advertise<std_msgs::Bool>("e_stop", 1, true);
    occlude_pub = nh.advertise<std_msgs::String>("sim_world/occlude", 10);
    jam_pub = nh.advertise<std_msgs::Bool>("sim_world/jam_gripper", 1, true);
    twist_sub = nh.subscribe<geometry_msgs::Twist>(
        "cmd_vel", 100,
        [this](const geometry_msgs::Twist::ConstPtr& m)
        {
          std::lock_guard<std::mutex> lock(mutex);
          twists.push_back({ros::WallTime::now(), m->linear.x, m->linear.y, m->angular.z});
          if (twists.size() > 2000) twists.pop_front();
        });
    command_sub = nh.subscribe<grasp_in_clutter::GripperVelocity>("gripper_velocity", 100,
                                                                  [this](const auto& m)
                                                                  {
                                                                    std::lock_guard<std::mutex> lock(mutex);
                                                                    if (recording)
                                                                      commands.push_back({ros::WallTime::now(), *m});
                                                                  });
  }

  bool waitFor(const std::function<bool()>& condition, double seconds) { return test::waitFor(condition, seconds); }
  grasp_in_clutter::WorldState groundTruth() { return scene.groundTruth(); }
  // Scene `seed` afresh, once the estimator reports it.
  void reload(int seed = 3) { ASSERT_EQ(scene.load(seed, "none"), ""); }

  // The last twist on /cmd_vel; whether it moves the base; whether a zero
  // one came after `since`.
  Twist last()
  {
    std::lock_guard<std::mutex> lock(mutex);
    return twists.empty() ? Twist{} : twists.back();
  }
  bool moving()
  {
    const Twist t = last();
    return std::hypot(t.vx, t.vy) > 1e-4 || std::abs(t.wz) > 1e-4;
  }
  bool zeroSince(ros::WallTime since)
  {
    const Twist t = last();
    return t.at > since && t.vx == 0.0 && t.vy == 0.0 && t.wz == 0.0;
  }

  // The largest gap between twists on /cmd_vel (the base controller's
  // output) that arrived in [from, to]; 0 with fewer than two. The last 2000
  // (40 s at 50 Hz) are kept.
  double largestTwistGap(ros::WallTime from, ros::WallTime to)
  {
    std::lock_guard<std::mutex> lock(mutex);
    double gap = 0.0;
    const Twist* before = nullptr;
    for (const Twist& t : twists)
    {
      if (t.at < from || t.at > to) continue;
      if (before) gap = std::max(gap, (t.at - before->at).toSec());
      before = &t;
    }
    return gap;
  }

  // Sends an OR goal for the target on `c`; true once its feedback reports
  // `phase` with at least `actions` executed actions.
  bool sendGoalUntil(Client& c, const std::string& phase, unsigned actions)
  {
    auto reached = std::make_shared<std::atomic<bool>>(false);
    grasp_in_clutter::GraspInClutterGoal goal;
    goal.target = "target";
    c.sendGoal(goal, Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
               [reached, phase, actions](const grasp_in_clutter::GraspInClutterFeedbackConstPtr& f)
               {
                 if (f->phase == phase && f->executed_actions >= actions) *reached = true;
               });
    return waitFor([reached] { return reached->load(); }, 60.0);
  }
  // Sends a goal and returns once it is executing and the base moves.
  void startGoal(Client& c)
  {
    ASSERT_TRUE(sendGoalUntil(c, "EXECUTING", 0));
    ASSERT_TRUE(waitFor([this] { return moving(); }, 5.0)) << "the base never moved";
  }
  // One goal with `strategy` to its result, with `time_limit` [s] for it.
  grasp_in_clutter::GraspInClutterResult run(uint8_t strategy, double time_limit = 120.0)
  {
    grasp_in_clutter::GraspInClutterGoal goal;
    goal.target = "target";
    goal.strategy = strategy;
    goal.time_limit = ros::Duration(time_limit);
    client.sendGoal(goal);
    EXPECT_TRUE(client.waitForResult(ros::Duration(time_limit + 30.0)));
    return *client.getResult();
  }

  // Starts (clearing it) or stops recording the planner's command stream.
  void record(bool on)
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (on) commands.clear();
    recording = on;
  }
  // Stops recording and hands over what was recorded.
  std::vector<Command> takeCommands()
  {
    std::lock_guard<std::mutex> lock(mutex);
    recording = false;
    return std::move(commands);
  }
  // The simulator hides these bodies from the mocap stream ("" shows all).
  void occlude(const std::string& bodies)
  {
    std_msgs::String m;
    m.data = bodies;
    occlude_pub.publish(m);
  }

  ros::NodeHandle nh;
  SceneSync scene{nh};
  Client client, second;
  ros::Publisher command_pub, estop_pub, occlude_pub, jam_pub;
  std::mutex mutex;  // guards what the callbacks write below
  std::deque<Twist> twists;
  bool recording = false;
  std::vector<Command> commands;
  // Last, so destroyed first: no callback writes into a destroyed member.
  ros::Subscriber twist_sub, command_sub;
};

// The pid of a node's process, from its XML-RPC getPid; -1 if unknown.
inline int nodePid(const std::string& node)
{
  XmlRpc::XmlRpcValue args, reply, payload;
  args[0] = ros::this_node::getName();
  args[1] = node;
  if (!ros::master::execute("lookupNode", args, reply, payload, false)) return -1;
  std::string host;
  uint32_t port = 0;
  if (!ros::network::splitURI(static_cast<std::string>(payload), host, port)) return -1;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue pid_args, pid_reply;
  pid_args[0] = ros::this_node::getName();
  if (!client.execute("getPid", pid_args, pid_reply) || pid_reply.getType() != XmlRpc::XmlRpcValue::TypeArray ||
      pid_reply.size() < 3)
    return -1;
  return static_cast<int>(pid_reply[2]);
}

// Resident memory of a running node in MB, NaN if it cannot be read.
inline double residentMegabytes(const std::string& node)
{
  const int pid = nodePid(node);
  if (pid < 0) return std::numeric_limits<double>::quiet_NaN();
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return std::numeric_limits<double>::quiet_NaN();
}

// Whether the node's process was started with the environment variable set.
inline bool environmentHas(const std::string& node, const std::string& variable)
{
  std::ifstream environ("/proc/" + std::to_string(nodePid(node)) + "/environ");
  for (std::string entry; std::getline(environ, entry, '\0');)
    if (entry.rfind(variable + "=", 0) == 0) return true;
  return false;
}

// The fixture of the tests of a running stack: its StackRig (the clients,
// publishers and subscribers an outside node has) is made before a suite's
// first test, once ROS is up, and gone after its last. A file derives one
// class per suite from it; rig() is the suite's rig, for the tests and the
// helpers they call.
class StackTest : public ::testing::Test
{
public:
  static StackRig& rig() { return *rig_; }

protected:
  // Its action clients connected before the first test: a goal sent by a
  // client the server has not yet seen is lost.
  static void SetUpTestSuite()
  {
    rig_ = std::make_unique<StackRig>();
    rig_->client.waitForServer(ros::Duration(60.0));
    rig_->second.waitForServer(ros::Duration(60.0));
  }
  static void TearDownTestSuite() { rig_.reset(); }

private:
  static inline std::unique_ptr<StackRig> rig_;
};

}  // namespace gic::test
