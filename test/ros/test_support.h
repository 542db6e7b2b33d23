// Shared by the rostest clients: waiting on a condition, loading a scene into
// the running simulated stack and waiting until the estimator reports it, and
// a node's resident memory.
#pragma once

#include <grasp_in_clutter/LoadScene.h>
#include <grasp_in_clutter/WorldState.h>
#include <ros/master.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <mutex>
#include <string>

namespace gic::test {

inline bool waitFor(const std::function<bool()>& condition, double seconds) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::WallTime::now() < end) {
    if (condition()) return true;
    ros::WallDuration(0.01).sleep();
  }
  return condition();
}

// Watches the simulator's ground truth and the estimator's /world_state.
class SceneSync {
 public:
  explicit SceneSync(ros::NodeHandle& nh) {
    truth_sub_ = nh.subscribe<grasp_in_clutter::WorldState>("sim_world/ground_truth", 1, [this](const auto& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      truth_ = *m;
    });
    state_sub_ = nh.subscribe<grasp_in_clutter::WorldState>("world_state", 1, [this](const auto& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      state_ = *m;
    });
  }
  grasp_in_clutter::WorldState groundTruth() {
    std::lock_guard<std::mutex> lock(mutex_);
    return truth_;
  }
  // The estimator reports the simulator's scene: the same objects, none
  // stale, the robot fresh and where the simulator has it.
  bool inStep() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (state_.robot_stale || state_.objects.empty() || state_.objects.size() != truth_.objects.size()) return false;
    if (std::hypot(state_.robot_x - truth_.robot_x, state_.robot_y - truth_.robot_y) > 1e-3) return false;
    for (size_t i = 0; i < state_.objects.size(); ++i) {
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
  std::string load(int seed, const std::string& uncertainty) {
    for (const std::string service : {"sim_world/load_scene", "state_estimator/load_scene", "planner/load_scene"}) {
      grasp_in_clutter::LoadScene srv;
      srv.request.seed = seed;
      srv.request.uncertainty = uncertainty;
      if (!ros::service::call(service, srv)) return service + ": the call failed";
      if (!srv.response.success) return service + ": " + srv.response.message;
    }
    if (!waitFor([this] { return inStep(); }, 5.0)) return "the estimator never reported the new scene";
    return "";
  }

 private:
  std::mutex mutex_;
  grasp_in_clutter::WorldState truth_, state_;
  // Last, so destroyed first: no callback writes into a destroyed member.
  ros::Subscriber truth_sub_, state_sub_;
};

// Resident memory of a running node in MB (its pid from the node's own
// XML-RPC API), NaN if it cannot be read.
// The pid of a node's process, from its XML-RPC getPid; -1 if unknown.
inline int nodePid(const std::string& node) {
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

inline double residentMegabytes(const std::string& node) {
  const int pid = nodePid(node);
  if (pid < 0) return std::numeric_limits<double>::quiet_NaN();
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return std::numeric_limits<double>::quiet_NaN();
}

// Whether the node's process was started with the environment variable set.
inline bool environmentHas(const std::string& node, const std::string& variable) {
  std::ifstream environ("/proc/" + std::to_string(nodePid(node)) + "/environ");
  for (std::string entry; std::getline(environ, entry, '\0');)
    if (entry.rfind(variable + "=", 0) == 0) return true;
  return false;
}

}  // namespace gic::test
