// sim_world: the MuJoCo execution world from the core standing in for the
// UR5 + Ridgeback + Robotiq and the OptiTrack. It takes the base twist on
// cmd_vel and the opening on gripper/command, moves the simulated gripper
// through the fixed base-gripper transform, steps the physics in real time,
// and publishes mocap-like poses (/mocap_node/<body>/pose), the gripper's
// opening, and the ground truth. Service load_scene swaps the scene.
// With /use_sim_time it is the clock: it publishes /clock and runs at
// ~speedup times real time (the other nodes follow /clock).
// Its defaults speak the stack's own convention (sim.launch: poses of the
// object centres in the table frame). launch/emulated_drivers.launch sets it
// to speak the real drivers' (MocapEmulation below): mocap_optitrack's or
// vrpn_client_ros's topics in their `world` frame, with the table somewhere
// in it and pivots off the centres; the UR driver's /joint_states and
// robot_program_running; the Ridgeback's cmd_vel at base_link and e-stop.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <grasp_in_clutter/LoadScene.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Int8.h>
#include <std_msgs/Float64.h>
#include <std_msgs/String.h>
#include <tf2_ros/transform_broadcaster.h>
#include <pluginlib/class_list_macros.hpp>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

#include "grasp_in_clutter/core/base/base_transform.h"
#include "grasp_in_clutter/core/base/mocap_frames.h"
#include "grasp_in_clutter/core/physics/world.h"
#include "grasp_in_clutter/core/scene/uncertainty.h"
#include "grasp_in_clutter/ros/conversions.h"
#include "grasp_in_clutter/ros/memory_policy.h"
#include "grasp_in_clutter/ros/params.h"
#include "grasp_in_clutter/ros/start_up.h"
#include "grasp_in_clutter/ros/ur_modes.h"

namespace gic::ros_bridge
{

// How the simulated OptiTrack reports a body: its topic, its frame, where
// the table stands in that frame, the pivots, and the injected faults.
struct MocapEmulation
{
  std::string topic = "mocap_node/{body}/pose";
  std::string frame;  // empty: the table frame, no table body
  RigidPose table_in_mocap;
  std::string table_body;  // a rigid body on the table (its pivot at the table frame's origin)
  PivotOffsets pivots;
  PlanarPose2 base_link_in_body;
  // The drivers' own tf, <frame> -> <body> with the pose they publish:
  // vrpn_client_ros's sample.launch sets broadcast_tf (child: the tracker's
  // name, vrpn_client_ros.cpp), mocap_optitrack broadcasts a body's
  // child_frame_id (rigid_body_publisher.cpp; from 0.1.1 only with its `tf`
  // key, mocap_config.cpp), which labs name after the body.
  bool broadcast_tf = false;
  bool motive_z_up = false;  // fault: mocap_optitrack's Y-up swap applied to a Z-up stream
  std::string lying_down;    // fault: this body is reported turned a quarter turn about its x axis
};

class SimWorldNodelet : public nodelet::Nodelet
{
public:
  ~SimWorldNodelet() override
  {
    running_ = false;
    if (physics_.joinable()) physics_.join();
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
    mount_ = mountParam(pnh);
    frame_ = framesParam(pnh).table();
    base_body_ = param<std::string>(pnh, "base_body", "ridgeback");
    cmd_timeout_ = positiveParam(pnh, "cmd_timeout", 0.25);
    mocap_noise_ = param(pnh, "mocap_noise", 0.0);
    readMocapEmulation(pnh);
    sim_time_ = param(nh, "/use_sim_time", false);
    speedup_ = sim_time_ ? positiveParam(pnh, "speedup", 1.0) : 1.0;
    if (sim_time_) clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 1);
    world_options_ = loadWorldOptions(param<std::string>(pnh, "world_config", defaultConfigDir() + "/world.yaml"));
    // Physics unlike the planner's: an overlay of what differs.
    const std::string unlike = param<std::string>(pnh, "execution_world_config", "");
    if (!unlike.empty()) world_options_ = loadWorldOptions(unlike, &world_options_);
    std::string problem;
    if (!load(sceneParams(pnh), problem))
      throw std::runtime_error(problem);
    truth_pub_ = nh.advertise<grasp_in_clutter::WorldState>("sim_world/ground_truth", 1);
    opening_pub_ = nh.advertise<std_msgs::Float64>("gripper/opening", 1);
    cmd_sub_ = nh.subscribe("cmd_vel", 1, &SimWorldNodelet::onTwist, this);
    gripper_sub_ = nh.subscribe("gripper/command", 1, &SimWorldNodelet::onGripper, this);
    // Fault injection: "sim_world/occlude" with a body's name stops its mocap
    // stream (a marker occluded), "-name" starts it again, "" clears all.
    occlude_sub_ = nh.subscribe<std_msgs::String>("sim_world/occlude", 10,
                                                  [this](const std_msgs::String::ConstPtr& m)
                                                  {
                                                    std::lock_guard<std::mutex> lock(mutex_);
                                                    if (m->data.empty())
                                                      occluded_.clear();
                                                    else if (m->data[0] == '-')
                                                      occluded_.erase(m->data.substr(1));
                                                    else
                                                      occluded_.insert(m->data);
                                                  });
    // Fault injection: "sim_world/jam_gripper" true makes the gripper ignore
    // its commands (a jammed or unpowered Robotiq), false frees it.
    jam_sub_ = nh.subscribe<std_msgs::Bool>("sim_world/jam_gripper", 10,
                                            [this](const std_msgs::Bool::ConstPtr& m)
                                            {
                                              std::lock_guard<std::mutex> lock(mutex_);
                                              gripper_jammed_ = m->data;
                                            });
    estop_sub_ = nh.subscribe<std_msgs::Bool>("e_stop", 1,
                                              [this](const std_msgs::Bool::ConstPtr& m)
                                              {
                                                std::lock_guard<std::mutex> lock(mutex_);
                                                estopped_ = m->data;
                                              });
    if (param(pnh, "emulate_arm", false)) startArm(nh, pnh);
    load_srv_ = nh.advertiseService("sim_world/load_scene", &SimWorldNodelet::onLoadScene, this);
    mocap_period_ = 1.0 / positiveParam(pnh, "mocap_rate", 120.0);
    if (!sim_time_)
      mocap_timer_ =
          nh.createWallTimer(ros::WallDuration(mocap_period_), [this](const ros::WallTimerEvent&) { publishMocap(); });
    running_ = true;
    physics_ = std::thread([this] { run(); });
  }

  void readMocapEmulation(const ros::NodeHandle& pnh)
  {
    mocap_.topic = param(pnh, "mocap_topic", mocap_.topic);
    bodyTopic(mocap_.topic, "check");  // throws naming the format without {body}
    mocap_.frame = param<std::string>(pnh, "mocap_frame", "");
    mocap_.table_in_mocap = rigidParam(pnh, "table_in_mocap");
    mocap_.table_body = param<std::string>(pnh, "table_body", "");
    mocap_.pivots = pivotParams(pnh);
    mocap_.base_link_in_body = planarParam(pnh, "base_link_in_body");
    mocap_.motive_z_up = param<std::string>(pnh, "motive_up_axis", "y") == "z";
    mocap_.lying_down = param<std::string>(pnh, "lying_down", "");
    mocap_.broadcast_tf = param(pnh, "mocap_tf", false) && !mocap_.frame.empty();
  }

  // The UR driver's side (ur_robot_driver's hardware_interface.cpp): the
  // hold pose on /joint_states, and, latched under ur_hardware_interface/,
  // robot_program_running, safety_mode and robot_mode; and, with the joint
  // states, speed_scaling_factor (its speed_scaling_state_controller, at the
  // control loop's rate, ur5_controllers.yaml). Beside it, as on the
  // robot, the Ridgeback's wheel joints on /joint_states at 50 Hz from
  // another publisher. Faults: emulator/arm_drift (rad/s the first hold
  // joint drifts at; 0 puts it back), emulator/program_running,
  // emulator/safety_mode and emulator/robot_mode (the mode's number), and
  // emulator/arm_joint_states (false: the arm's joint states stop, as when
  // its driver dies; the wheels' go on), and emulator/program_paused (true:
  // the speed scaling falls to 0 and robot_program_running stays true, as
  // pausing on the teach pendant does, controllers.md).
  void startArm(ros::NodeHandle& nh, const ros::NodeHandle& pnh)
  {
    joints_.name = param(pnh, "arm_hold/joints", std::vector<std::string>{});
    hold_ = param(pnh, "arm_hold/positions", std::vector<double>{});
    if (joints_.name.empty() || joints_.name.size() != hold_.size())
      throw std::invalid_argument("parameter " + pnh.resolveName("arm_hold") + " needs as many positions as joints");
    joints_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
    program_pub_ = nh.advertise<std_msgs::Bool>("ur_hardware_interface/robot_program_running", 1, true);
    publishProgramRunning(true);
    drift_sub_ = nh.subscribe<std_msgs::Float64>("emulator/arm_drift", 1,
                                                 [this](const std_msgs::Float64::ConstPtr& m)
                                                 {
                                                   std::lock_guard<std::mutex> lock(mutex_);
                                                   drift_rate_ = m->data;
                                                   if (m->data == 0.0) drift_ = 0.0;
                                                 });
    program_sub_ = nh.subscribe<std_msgs::Bool>("emulator/program_running", 1,
                                                [this](const std_msgs::Bool::ConstPtr& m)
                                                { publishProgramRunning(m->data); });
    safety_pub_ = advertiseUrMode(nh, "ur_hardware_interface/safety_mode", kSafetyModeType);
    robot_mode_pub_ = advertiseUrMode(nh, "ur_hardware_interface/robot_mode", kRobotModeType);
    publishUrMode(safety_pub_, kSafetyModeType, 1);     // NORMAL
    publishUrMode(robot_mode_pub_, kRobotModeType, 7);  // RUNNING
    safety_sub_ = nh.subscribe<std_msgs::Int8>("emulator/safety_mode", 1, [this](const std_msgs::Int8::ConstPtr& m)
                                               { publishUrMode(safety_pub_, kSafetyModeType, m->data); });
    robot_mode_sub_ = nh.subscribe<std_msgs::Int8>("emulator/robot_mode", 1, [this](const std_msgs::Int8::ConstPtr& m)
                                                   { publishUrMode(robot_mode_pub_, kRobotModeType, m->data); });
    speed_pub_ = nh.advertise<std_msgs::Float64>("speed_scaling_factor", 10);
    paused_sub_ = nh.subscribe<std_msgs::Bool>("emulator/program_paused", 1,
                                               [this](const std_msgs::Bool::ConstPtr& m) { paused_ = m->data; });
    arm_states_sub_ = nh.subscribe<std_msgs::Bool>("emulator/arm_joint_states", 1,
                                                   [this](const std_msgs::Bool::ConstPtr& m) { arm_states_ = m->data; });
    wheels_.name = {"front_left_wheel", "front_right_wheel", "rear_left_wheel", "rear_right_wheel"};
    wheels_.position.assign(4, 0.0);
    wheels_.velocity.assign(4, 0.0);
    wheels_timer_ = nh.createWallTimer(ros::WallDuration(0.02),
                                       [this](const ros::WallTimerEvent&)
                                       {
                                         wheels_.header.stamp = ros::Time::now();
                                         joints_pub_.publish(wheels_);
                                       });
    const double period = 1.0 / positiveParam(pnh, "joint_states_rate", 125.0);
    joints_timer_ = nh.createWallTimer(ros::WallDuration(period),
                                       [this, period](const ros::WallTimerEvent&) { publishJoints(period); });
  }

  void publishProgramRunning(bool running)
  {
    std_msgs::Bool m;
    m.data = running;
    program_pub_.publish(m);
  }

  void publishJoints(double period)
  {
    if (!arm_states_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    drift_ += drift_rate_ * period;
    joints_.header.stamp = ros::Time::now();
    joints_.position = hold_;
    joints_.position[0] += drift_;
    joints_.velocity.assign(hold_.size(), 0.0);
    joints_.velocity[0] = drift_rate_;
    joints_pub_.publish(joints_);
    std_msgs::Float64 speed;
    speed.data = paused_ ? 0.0 : 1.0;
    speed_pub_.publish(speed);
  }

  bool load(const SceneRequest& request, std::string& problem)
  {
    try
    {
      const Scene scene = sceneFrom(request, false);
      auto model = WorldModel::build(scene, world_options_, request.scene_file.empty() ? "random scene" : request.scene_file);
      auto world = std::make_unique<World>(model);
      world->setVelocityNoise(parseUncertainty(request.uncertainty).executionVelocityNoise(),
                              static_cast<std::uint64_t>(request.seed) * 7919 + 1);
      std::lock_guard<std::mutex> lock(mutex_);
      model_ = model;
      world_ = std::move(world);
      opening_target_ = scene.robot.gripper;
      twist_ = BaseTwist{};
      for (const ObjectSpec& o : scene.objects) advertiseBody(o.name);
      advertiseBody(base_body_);
      if (!mocap_.table_body.empty()) advertiseBody(mocap_.table_body);
      return true;
    }
    catch (const std::exception& e)
    {
      problem = e.what();
      return false;
    }
  }

  void advertiseBody(const std::string& body)
  {
    if (!pose_pubs_.count(body))
      pose_pubs_[body] = getNodeHandle().advertise<geometry_msgs::PoseStamped>(bodyTopic(mocap_.topic, body), 1);
  }

  bool onLoadScene(grasp_in_clutter::LoadScene::Request& req, grasp_in_clutter::LoadScene::Response& res)
  {
    std::string problem;
    res.success =
        load(sceneRequestOf(req), problem);
    res.message = res.success ? "scene loaded" : problem;
    return true;
  }

  void onTwist(const geometry_msgs::Twist& msg)
  {
    if (!std::isfinite(msg.linear.x) || !std::isfinite(msg.linear.y) || !std::isfinite(msg.angular.z))
    {
      NODELET_WARN_THROTTLE(1.0, "sim_world: ignoring a non-finite cmd_vel");
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    twist_ = {msg.linear.x, msg.linear.y, msg.angular.z};
    last_twist_ = ros::Time::now();
  }

  void onGripper(const std_msgs::Float64& msg)
  {
    if (!std::isfinite(msg.data)) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (!gripper_jammed_) opening_target_ = msg.data;
  }

  // One physics step every timestep / speedup of wall time. In sim time the
  // step advances /clock, and the mocap poses go out with it at their rate.
  void run()
  {
    const double dt = world_options_.physics.timestep;
    ros::WallRate rate(speedup_ / dt);
    double sim_seconds = 0.0, next_mocap = 0.0;
    while (running_ && ros::ok())
    {
      if (sim_time_)
      {
        sim_seconds += dt;
        rosgraph_msgs::Clock clock;
        clock.clock = ros::Time(sim_seconds);
        clock_pub_.publish(clock);
      }
      step();
      if (sim_time_)
        for (; next_mocap <= sim_seconds; next_mocap += mocap_period_) publishMocap();
      rate.sleep();
    }
  }

  void step()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const WorldState x = world_->state();
    // Like the Ridgeback's controller: a twist older than cmd_timeout is zero.
    // The Ridgeback's e-stop holds it still.
    const bool stale = (ros::Time::now() - last_twist_).toSec() > cmd_timeout_;
    const BaseTwist twist = stale || estopped_ ? BaseTwist{} : twist_;
    const Eigen::Vector3d v = baseTwistToGripper(twist, x.robot[kRobotRotation] - mount_.yaw, mount_);
    // The Robotiq drives to the commanded opening at up to 0.1 m/s.
    const double opening_rate = std::clamp(5.0 * (opening_target_ - x.robot[kGripperOpening]), -0.1, 0.1);
    const StepResult r = world_->stepPhysics(Control(v.x(), v.y(), v.z(), opening_rate), 1);
    if (!r.ok) NODELET_ERROR_THROTTLE(1.0, "sim_world: %s", r.problem.c_str());
    state_ = world_->state();
    grasp_in_clutter::WorldState truth = toMessage(state_, *model_, frame_);
    truth.header.stamp = ros::Time::now();
    truth_pub_.publish(truth);
    std_msgs::Float64 opening;
    opening.data = state_.robot[kGripperOpening];
    opening_pub_.publish(opening);
  }

  // A body's centre pose in the table frame as the mocap reports it: its
  // pivot, in the mocap frame, through the driver's axis convention.
  void publishPose(const std::string& body, RigidPose centre, double height, const ros::Time& stamp)
  {
    if (occluded_.count(body)) return;
    if (body == mocap_.lying_down)
      centre.orientation = centre.orientation * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX());
    RigidPose p = pivotFromCentre(centre, mocap_.pivots.of(body, height));
    if (!mocap_.frame.empty()) p = mocap_.table_in_mocap * p;
    if (mocap_.motive_z_up)  // (x, y, z) -> (x, -z, y), a quarter turn about x
      p = RigidPose{Eigen::Vector3d::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))} * p;
    geometry_msgs::PoseStamped msg;
    msg.header.stamp = stamp;
    msg.header.frame_id = mocap_.frame.empty() ? frame_ : mocap_.frame;
    msg.pose.position.x = p.position.x() + (mocap_noise_ > 0 ? noise() : 0.0);
    msg.pose.position.y = p.position.y() + (mocap_noise_ > 0 ? noise() : 0.0);
    msg.pose.position.z = p.position.z();
    msg.pose.orientation.w = p.orientation.w();
    msg.pose.orientation.x = p.orientation.x();
    msg.pose.orientation.y = p.orientation.y();
    msg.pose.orientation.z = p.orientation.z();
    pose_pubs_[body].publish(msg);
    if (!mocap_.broadcast_tf) return;
    geometry_msgs::TransformStamped t;
    t.header = msg.header;
    t.child_frame_id = body;
    t.transform.translation.x = msg.pose.position.x;
    t.transform.translation.y = msg.pose.position.y;
    t.transform.translation.z = msg.pose.position.z;
    t.transform.rotation = msg.pose.orientation;
    driver_tf_.push_back(t);
  }

  double noise() { return noise_rng_.gaussian(0.0, mocap_noise_); }

  void publishMocap()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (state_.objects.empty()) return;
    const ros::Time stamp = ros::Time::now();
    for (int i = 0; i < model_->objectCount(); ++i)
    {
      const ObjectSpec& o = model_->scene().objects[i];
      publishPose(o.name, {state_.objects[i].position, state_.objects[i].orientation}, o.height, stamp);
    }
    // The gripper's mount is measured from base_link; the base's rigid body is offset from it.
    const PlanarPose2 base_link =
        baseFromGripper({state_.robot[kRobotX], state_.robot[kRobotY], state_.robot[kRobotRotation]}, mount_);
    const PlanarPose2 base = bodyFromBaseLink(base_link, mocap_.base_link_in_body);
    publishPose(base_body_,
                {Eigen::Vector3d(base.x, base.y, 0.0),
                 Eigen::Quaterniond(Eigen::AngleAxisd(base.theta, Eigen::Vector3d::UnitZ()))},
                0.0, stamp);
    if (!mocap_.table_body.empty()) publishPose(mocap_.table_body, RigidPose{}, 0.0, stamp);
    if (!driver_tf_.empty()) tf_.sendTransform(driver_tf_);
    driver_tf_.clear();
  }

  GripperInBase mount_;
  MocapEmulation mocap_;
  tf2_ros::TransformBroadcaster tf_;
  std::vector<geometry_msgs::TransformStamped> driver_tf_;  // this publishMocap's, when broadcast_tf
  std::string frame_, base_body_;
  double cmd_timeout_ = 0.25, mocap_noise_ = 0.0;
  WorldOptions world_options_;
  std::mutex mutex_;
  std::shared_ptr<const WorldModel> model_;
  std::unique_ptr<World> world_;
  WorldState state_;
  BaseTwist twist_;
  ros::Time last_twist_;
  bool sim_time_ = false;
  double speedup_ = 1.0, mocap_period_ = 1.0 / 120.0;
  ros::Publisher clock_pub_;
  double opening_target_ = 0.12;
  Rng noise_rng_{12345};
  std::map<std::string, ros::Publisher> pose_pubs_;
  ros::Publisher truth_pub_, opening_pub_;
  bool gripper_jammed_ = false, estopped_ = false;
  sensor_msgs::JointState joints_;  // the emulated UR driver's
  std::vector<double> hold_;
  double drift_ = 0.0, drift_rate_ = 0.0;
  ros::Publisher joints_pub_, program_pub_, safety_pub_, robot_mode_pub_, speed_pub_;
  std::atomic<bool> paused_{false};
  sensor_msgs::JointState wheels_;  // the Ridgeback's, beside the arm's
  std::atomic<bool> arm_states_{true};
  ros::WallTimer joints_timer_, wheels_timer_;
  std::set<std::string> occluded_;
  // After what their callbacks write, so destroyed before it.
  ros::Subscriber cmd_sub_, gripper_sub_, occlude_sub_, jam_sub_, estop_sub_, drift_sub_, program_sub_, safety_sub_,
      robot_mode_sub_, arm_states_sub_, paused_sub_;
  ros::ServiceServer load_srv_;
  ros::WallTimer mocap_timer_;
  std::atomic<bool> running_{false};
  std::thread physics_;
};

}  // namespace gic::ros_bridge

PLUGINLIB_EXPORT_CLASS(gic::ros_bridge::SimWorldNodelet, nodelet::Nodelet)
