// state_estimator: fuses OptiTrack rigid-body poses (pose_topic:
// mocap_optitrack's /mocap_node/<body>/pose or vrpn_client_ros's
// /vrpn_client_node/<body>/pose) into /world_state at a fixed rate. Each pose
// is transformed from its header.frame_id into the table frame with tf2 (the
// table's pose in the mocap frame: a static table_in_mocap, or a rigid body
// on the table), and from the body's pivot to the object's centre
// (core/base/mocap_frames.h). One PoseTracker per body (core/pose_tracker.h):
// a staleness timeout, jump, NaN, quaternion and stamp checks. Until an
// object has once stood upright at its height, the world state carries a
// fault that names it (a wrong axis convention shows up there). The robot's
// x, y, rotation come from the base's pose through base_link and the fixed
// gripper-in-base transform; the opening from gripper/opening. Optional
// artificial position noise as in the paper's real-robot study. tf for the
// gripper and every object; /diagnostics.
// A rigid body the driver streams but config does not name is never
// subscribed to: a periodic look at the master's topics finds it, warns
// (throttled) and lists it in the diagnostics.
#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <grasp_in_clutter/LoadScene.h>
#include <grasp_in_clutter/WorldState.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <std_msgs/Float64.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>
#include <pluginlib/class_list_macros.hpp>

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <set>

#include "grasp_in_clutter/core/base/base_transform.h"
#include "grasp_in_clutter/core/base/mocap_frames.h"
#include "grasp_in_clutter/core/base/pose_tracker.h"
#include "grasp_in_clutter/core/common/rng.h"
#include "grasp_in_clutter/ros/conversions.h"
#include "grasp_in_clutter/ros/memory_policy.h"
#include "grasp_in_clutter/ros/params.h"
#include "grasp_in_clutter/ros/start_up.h"

namespace gic::ros_bridge
{

class StateEstimatorNodelet : public nodelet::Nodelet
{
private:
  struct Body
  {
    std::string rigid_body;
    Eigen::Vector3d pivot = Eigen::Vector3d::Zero();  // in the object's frame
    double height = 0.0;                              // objects only: the upright check's
    std::string not_upright;                          // the tilt check's last finding
    bool stood_upright = false;                       // checked at start-up until it does
    PoseTracker tracker;
    std::string last_rejection;
    int rejections = 0;  // for any reason: the tracker's checks, no transform
    ros::WallTime last_warning;
    ros::Subscriber sub;  // last, so destroyed before what its callback writes
  };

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
    frames_ = framesParam(pnh);
    frame_ = frames_.table();
    tracking_.timeout = positiveParam(pnh, "timeout", 0.25);
    tracking_.max_jump = positiveParam(pnh, "max_jump", 0.10);
    position_noise_ = param(pnh, "position_noise", 0.0);
    robot_body_ = param<std::string>(pnh, "robot_body", "ridgeback");
    pose_topic_ = param<std::string>(pnh, "pose_topic", "mocap_node/{body}/pose");
    bodyTopic(pose_topic_, "check");  // throws naming the format without {body}
    pivots_ = pivotParams(pnh);
    upright_.max_tilt = positiveParam(pnh, "upright/max_tilt", upright_.max_tilt);
    upright_.height = positiveParam(pnh, "upright/height_tolerance", upright_.height);
    base_link_in_body_ = planarParam(pnh, "base_link_in_body");
    startTableFrame(pnh);
    world_options_ = loadWorldOptions(param<std::string>(pnh, "world_config", defaultConfigDir() + "/world.yaml"));
    useScene(sceneFrom(sceneParams(pnh), true));
    // A new scene between goals: its objects' rigid bodies (the planner and
    // the simulator have the same service).
    load_srv_ = pnh.advertiseService("load_scene", &StateEstimatorNodelet::onLoadScene, this);
    opening_sub_ = nh.subscribe("gripper/opening", 1, &StateEstimatorNodelet::onOpening, this);
    state_pub_ = nh.advertise<grasp_in_clutter::WorldState>("world_state", 1);
    diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh);
    diagnostics_->setHardwareID("optitrack");
    diagnostics_->add("mocap bodies", this, &StateEstimatorNodelet::diagnose);
    timer_ =
        nh.createTimer(ros::Duration(1.0 / positiveParam(pnh, "rate", 50.0)), &StateEstimatorNodelet::publish, this);
    // A wall timer: the master is asked even while /clock is paused.
    discovery_timer_ = nh.createWallTimer(ros::WallDuration(positiveParam(pnh, "discovery_period", 2.0)),
                                          &StateEstimatorNodelet::findUnknownBodies, this);
  }

  // The table in the mocap frame: a rigid body on it (table_body), tracked
  // like the others, or a fixed table_in_mocap (its frame, x, y, z, yaw)
  // published on /tf_static. Neither: poses must come in the table frame.
  void startTableFrame(const ros::NodeHandle& pnh)
  {
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_);
    table_body_ = param<std::string>(pnh, "table_body", "");
    const std::string mocap_frame = param<std::string>(pnh, "table_in_mocap/frame", "");
    if (!table_body_.empty() || mocap_frame.empty()) return;
    geometry_msgs::TransformStamped t =
        tf2::eigenToTransform(Eigen::Isometry3d(Eigen::Translation3d(rigidParam(pnh, "table_in_mocap").position) *
                                                rigidParam(pnh, "table_in_mocap").orientation));
    t.header.stamp = ros::Time::now();
    t.header.frame_id = mocap_frame;
    t.child_frame_id = frame_;
    static_tf_.sendTransform(t);  // our listener has it from /tf_static, as everyone else
  }

  // Rigid bodies on pose topics that no Body subscribes to.
  void findUnknownBodies(const ros::WallTimerEvent&)
  {
    ros::master::V_TopicInfo topics;
    if (!ros::master::getTopics(topics)) return;
    const size_t at = pose_topic_.find("{body}");
    const std::string namespace_part = pose_topic_.substr(0, at);  // "mocap_node/"
    const std::string prefix =
        getNodeHandle().resolveName(namespace_part.empty() ? "" : namespace_part.substr(0, at - 1)) + "/";
    const std::string suffix = pose_topic_.substr(at + 6);
    std::lock_guard<std::mutex> lock(mutex_);
    std::set<std::string> unknown;
    for (const ros::master::TopicInfo& t : topics)
    {
      const std::string& n = t.name;
      if (n.size() <= prefix.size() + suffix.size() || n.compare(0, prefix.size(), prefix) != 0 ||
          n.compare(n.size() - suffix.size(), suffix.size(), suffix) != 0)
        continue;
      const std::string body = n.substr(prefix.size(), n.size() - prefix.size() - suffix.size());
      const bool named = std::any_of(bodies_.begin(), bodies_.end(),
                                     [&](const std::unique_ptr<Body>& b) { return b->rigid_body == body; });
      if (!named && body.find('/') == std::string::npos) unknown.insert(body);
    }
    std::string list;
    for (const std::string& b : unknown) list += (list.empty() ? "" : ", ") + forLog(b);
    if (!list.empty())
      NODELET_WARN_THROTTLE(10.0,
                            "state_estimator: ignoring rigid bodies that config does not name: %s "
                            "(name them under rigid_bodies in config/mocap.yaml)",
                            list.c_str());
    unknown_bodies_ = list;
  }

  // The scene's objects and the robot, each tracked afresh. Callbacks run on
  // this nodelet's single-threaded queue, and a Subscriber's shutdown drops its
  // queued callbacks, so no callback sees a Body that is gone.
  void useScene(const Scene& scene)
  {
    auto model = WorldModel::build(scene, world_options_);
    std::lock_guard<std::mutex> lock(mutex_);
    model_ = std::move(model);
    for (auto& body : bodies_) body->sub.shutdown();
    bodies_.clear();
    addBody(robot_body_, 0.0, false);  // bodies_[0]
    for (const ObjectSpec& o : scene.objects)
      addBody(param<std::string>(getPrivateNodeHandle(), "rigid_bodies/" + o.name, o.name), o.height, true);
    if (!table_body_.empty()) addBody(table_body_, 0.0, false);  // last
  }

  bool onLoadScene(grasp_in_clutter::LoadScene::Request& req, grasp_in_clutter::LoadScene::Response& res)
  {
    try
    {
      const Scene scene = sceneFrom(sceneRequestOf(req), true);
      useScene(scene);
      res.success = true;
      res.message = "tracking the robot and " + std::to_string(scene.objects.size()) + " objects";
    }
    catch (const std::exception& e)
    {
      res.success = false;
      res.message = e.what();
    }
    return true;
  }

  // object: checked for standing upright (height tall) until it once does.
  void addBody(const std::string& rigid_body, double height, bool object)
  {
    auto body = std::make_unique<Body>();
    body->rigid_body = rigid_body;
    body->pivot = pivots_.of(rigid_body, height);
    body->height = height;
    body->stood_upright = !object;
    body->tracker = PoseTracker(tracking_);
    Body* raw = body.get();
    body->sub = getNodeHandle().subscribe<geometry_msgs::PoseStamped>(
        bodyTopic(pose_topic_, rigid_body), 5,
        [this, raw](const geometry_msgs::PoseStamped::ConstPtr& msg) { onPose(*raw, *msg); });
    bodies_.push_back(std::move(body));
  }

  void onPose(Body& body, const geometry_msgs::PoseStamped& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    RigidPose pivot;
    tf2::fromMsg(msg.pose.position, pivot.position);
    tf2::fromMsg(msg.pose.orientation, pivot.orientation);
    if (&body == table_body()) return useTablePose(body, msg, pivot);
    std::string rejection;
    if (msg.header.frame_id != frame_ && !toTableFrame(msg.header.frame_id, pivot, rejection))
    {
      // Quiet until the table's frame is first found: the drivers start in
      // any order, and the table's pose reaches our listener after the next.
      if (table_body() && !table_frame_found_)
      {
        body.last_rejection = rejection;
        return;
      }
      return reject(body, rejection);
    }
    const RigidPose centre = centreFromPivot(pivot, body.pivot);
    const Verdict v = body.tracker.offer(centre.position, centre.orientation, msg.header.stamp.toSec(),
                                         ros::Time::now().toSec());
    if (v != Verdict::kAccepted) return reject(body, verdictName(v));
    if (!body.stood_upright) checkUpright(body, centre);
  }

  // At start-up: a tilted object is a fault in the world state until it
  // stands; one at the wrong height is an error in the log, once (a scene
  // with uncertain sizes is off by that much; the planner copes).
  void checkUpright(Body& body, const RigidPose& centre)
  {
    body.not_upright = tiltProblem(body.rigid_body, centre, upright_);
    if (!body.not_upright.empty())
    {
      NODELET_ERROR_THROTTLE(5.0, "state_estimator: %s", body.not_upright.c_str());
      return;
    }
    body.stood_upright = true;
    const std::string height = heightProblem(body.rigid_body, centre, body.height, upright_);
    if (!height.empty()) NODELET_ERROR("state_estimator: %s", height.c_str());
  }

  const Body* table_body() const { return table_body_.empty() ? nullptr : bodies_.back().get(); }

  // The table's rigid body: mocap frame -> table, on tf and in our buffer.
  void useTablePose(Body& body, const geometry_msgs::PoseStamped& msg, const RigidPose& pivot)
  {
    const Verdict v = body.tracker.offer(pivot.position, pivot.orientation, msg.header.stamp.toSec(),
                                         ros::Time::now().toSec());
    if (v != Verdict::kAccepted) return reject(body, verdictName(v));
    const RigidPose table = centreFromPivot(pivot, body.pivot);
    geometry_msgs::TransformStamped t =
        tf2::eigenToTransform(Eigen::Isometry3d(Eigen::Translation3d(table.position) * table.orientation));
    t.header = msg.header;
    t.child_frame_id = frame_;
    tf_.sendTransform(t);  // our listener has it from /tf, as everyone else
  }

  // A pose in `frame` to the table frame with the latest transform tf2 has.
  bool toTableFrame(const std::string& frame, RigidPose& pose, std::string& problem)
  {
    if (frame.empty())
    {
      problem = "empty header.frame_id";
      return false;
    }
    try
    {
      const Eigen::Isometry3d t = tf2::transformToEigen(tf_buffer_->lookupTransform(frame_, frame, ros::Time(0)));
      pose.position = t * pose.position;
      pose.orientation = Eigen::Quaterniond(t.rotation()) * pose.orientation;
      table_frame_found_ = true;
      return true;
    }
    catch (const tf2::TransformException& e)
    {
      problem = "no transform from its frame '" + forLog(frame) + "' to '" + frame_ + "' (" + e.what() +
                "): give table_in_mocap or table_body in the mocap config";
      return false;
    }
  }

  void reject(Body& body, const std::string& why)
  {
    body.last_rejection = why;
    ++body.rejections;
    // Throttled per body, so one noisy body does not hide another.
    const ros::WallTime now = ros::WallTime::now();
    if (now - body.last_warning > ros::WallDuration(1.0))
    {
      body.last_warning = now;
      NODELET_WARN("state_estimator: rigid body '%s': measurement rejected: %s (%d so far)", body.rigid_body.c_str(),
                   why.c_str(), body.rejections);
    }
  }

  void onOpening(const std_msgs::Float64& msg)
  {
    if (!std::isfinite(msg.data)) return;
    std::lock_guard<std::mutex> lock(mutex_);
    opening_ = msg.data;
    opening_seen_ = true;
  }

  void publish(const ros::TimerEvent&)
  {
    publishState();
    diagnostics_->update();  // outside the lock: diagnose() takes it
  }

  void publishState()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const double now = ros::Time::now().toSec();
    const Body& base = *bodies_.front();
    if (!base.tracker.seen()) return;  // nothing to say about the robot yet
    WorldState x = model_->initialState();
    const Eigen::Vector3d bp = base.tracker.position();
    const Eigen::Vector3d heading = base.tracker.orientation() * Eigen::Vector3d::UnitX();
    const PlanarPose2 base_link =
        baseLinkFromBody({bp.x(), bp.y(), std::atan2(heading.y(), heading.x())}, base_link_in_body_);
    const PlanarPose2 gripper = gripperFromBase(base_link, mount_);
    x.robot << gripper.x, gripper.y, gripper.theta, opening_seen_ ? opening_ : x.robot[kGripperOpening];
    grasp_in_clutter::WorldState msg;
    for (int b = 1; b <= model_->objectCount(); ++b)
    {
      const Body& body = *bodies_[b];
      ObjectPose& pose = x.objects[b - 1];
      if (body.tracker.seen())
      {
        pose.position = body.tracker.position();
        pose.orientation = body.tracker.orientation();
      }
      if (position_noise_ > 0)
      {
        pose.position.x() += noise_.gaussian(0.0, position_noise_);
        pose.position.y() += noise_.gaussian(0.0, position_noise_);
      }
    }
    msg = toMessage(x, *model_, frame_);
    msg.header.stamp = ros::Time::now();
    msg.robot_stale = base.tracker.stale(now);
    for (int b = 1; b <= model_->objectCount(); ++b)
    {
      msg.objects[b - 1].stale = bodies_[b]->tracker.stale(now);
      msg.objects[b - 1].unseen_for = ros::Duration(bodies_[b]->tracker.unseenFor(now));
      if (!bodies_[b]->not_upright.empty()) msg.fault += (msg.fault.empty() ? "" : "; ") + bodies_[b]->not_upright;
    }
    state_pub_.publish(msg);

    broadcastFrames(msg.header, gripper, x);
  }

  // tf: the gripper and every object in the table frame, under the stack's
  // prefix (gic/table -> gic/target), apart from the drivers' frames.
  void broadcastFrames(const std_msgs::Header& header, const PlanarPose2& gripper, const WorldState& x)
  {
    std::vector<geometry_msgs::TransformStamped> transforms;
    auto frame = [&](const std::string& child, const Eigen::Vector3d& p, const Eigen::Quaterniond& q)
    {
      geometry_msgs::TransformStamped t;
      t.header = header;
      t.child_frame_id = child;
      t.transform.translation.x = p.x();
      t.transform.translation.y = p.y();
      t.transform.translation.z = p.z();
      t.transform.rotation.w = q.w();
      t.transform.rotation.x = q.x();
      t.transform.rotation.y = q.y();
      t.transform.rotation.z = q.z();
      transforms.push_back(t);
    };
    frame(frames_.of("gripper"), Eigen::Vector3d(gripper.x, gripper.y, 0.03),
          Eigen::Quaterniond(Eigen::AngleAxisd(gripper.theta, Eigen::Vector3d::UnitZ())));
    for (int i = 0; i < model_->objectCount(); ++i)
      frame(frames_.of(model_->scene().objects[i].name), x.objects[i].position, x.objects[i].orientation);
    tf_.sendTransform(transforms);
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const double now = ros::Time::now().toSec();
    int stale = 0;
    std::string not_upright;
    for (const auto& body : bodies_)
    {
      if (!body->not_upright.empty()) not_upright = body->not_upright;
      const bool s = body->tracker.stale(now);
      stale += s;
      status.add(body->rigid_body, s ? "stale for " + std::to_string(body->tracker.unseenFor(now)) + " s" : "tracked");
      if (!body->last_rejection.empty())
      {
        status.add(body->rigid_body + " last rejection", body->last_rejection);
        status.add(body->rigid_body + " rejected", body->rejections);
      }
    }
    if (!unknown_bodies_.empty()) status.add("unknown rigid bodies", unknown_bodies_);
    if (!not_upright.empty())
      status.summary(diagnostic_msgs::DiagnosticStatus::ERROR, not_upright);
    else if (bodies_.front()->tracker.stale(now))
      status.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "the robot's rigid body is stale");
    else if (stale)
      status.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "%d rigid bodies stale", stale);
    else if (!unknown_bodies_.empty())
      status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "rigid bodies not named in config: " + unknown_bodies_);
    else
      status.summary(diagnostic_msgs::DiagnosticStatus::OK, "all rigid bodies tracked");
  }

  GripperInBase mount_;
  PlanarPose2 base_link_in_body_;
  PivotOffsets pivots_;
  UprightTolerance upright_;
  std::string pose_topic_, table_body_;
  PoseTrackerOptions tracking_;
  WorldOptions world_options_;
  StackFrames frames_;
  bool table_frame_found_ = false;  // a pose has been taken into it
  std::string frame_, robot_body_;  // frame_: frames_.table()
  double position_noise_ = 0.0, opening_ = 0.0;
  bool opening_seen_ = false;
  std::shared_ptr<const WorldModel> model_;
  std::vector<std::unique_ptr<Body>> bodies_;  // [0] the robot's base, then the objects, then any table body
  std::string unknown_bodies_;                 // comma-separated, from findUnknownBodies
  std::mutex mutex_;
  Rng noise_{4242};
  ros::Subscriber opening_sub_;
  ros::Publisher state_pub_;
  ros::ServiceServer load_srv_;
  ros::Timer timer_;
  ros::WallTimer discovery_timer_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
};

}  // namespace gic::ros_bridge

PLUGINLIB_EXPORT_CLASS(gic::ros_bridge::StateEstimatorNodelet, nodelet::Nodelet)
