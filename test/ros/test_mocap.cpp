// Bad motion-capture input pushed through the running state estimator
// (test/ros/mocap.test): this node plays the OptiTrack driver, streaming
// every rigid body at 50 Hz, and slips one bad frame into a stream. Each case
// checks that the frame is rejected with its reason in /diagnostics and that
// no /world_state published after it (what the planner reads) ever carries
// it. Also: a rigid body that config does not name, a body going stale, a
// body's pivot offset, and poses in another frame through tf2.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <grasp_in_clutter/WorldState.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "test_support.h"

namespace
{

using gic::test::waitFor;

// The OptiTrack driver: /mocap_node/<body>/pose for every body, stamped now.
class MocapStream
{
public:
  explicit MocapStream(ros::NodeHandle& nh)
  {
    add(nh, "ridgeback", 0.0, -1.2, M_PI / 2);
    add(nh, "target", 0.0, 0.0, 0.0);
    add(nh, "object_1", 0.0, -0.1, 0.3);
    add(nh, "stranger", 0.2, 0.2, 0.0);  // not in the scene nor in config
    thread_ = std::thread([this] { run(); });
  }
  ~MocapStream()
  {
    running_ = false;
    thread_.join();
  }
  geometry_msgs::PoseStamped nominal(const std::string& body)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    geometry_msgs::PoseStamped m = bodies_.at(body).nominal;
    m.header.stamp = ros::Time::now();
    return m;
  }
  // From now on `body` streams `pose` (another frame, say).
  void setNominal(const std::string& body, const geometry_msgs::PoseStamped& pose)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    bodies_.at(body).nominal = pose;
  }
  // The next frame of `body` is `frame` instead of its nominal pose.
  void inject(const std::string& body, const geometry_msgs::PoseStamped& frame)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    bodies_.at(body).injected = frame;
  }
  void pause(const std::string& body, bool paused)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    bodies_.at(body).paused = paused;
  }

private:
  struct Body
  {
    ros::Publisher pub;
    geometry_msgs::PoseStamped nominal;
    std::optional<geometry_msgs::PoseStamped> injected;
    bool paused = false;
  };
  void add(ros::NodeHandle& nh, const std::string& name, double x, double y, double yaw)
  {
    Body b;
    b.pub = nh.advertise<geometry_msgs::PoseStamped>("mocap_node/" + name + "/pose", 10);
    b.nominal.header.frame_id = "gic/table";  // the estimator's table frame (~frame_prefix gic/)
    b.nominal.pose.position.x = x;
    b.nominal.pose.position.y = y;
    b.nominal.pose.position.z = 0.025;
    b.nominal.pose.orientation.w = std::cos(yaw / 2);
    b.nominal.pose.orientation.z = std::sin(yaw / 2);
    bodies_[name] = b;
  }
  void run()
  {
    ros::WallRate rate(50.0);
    while (running_ && ros::ok())
    {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        for (auto& [name, b] : bodies_)
        {
          if (b.paused) continue;
          geometry_msgs::PoseStamped m = b.nominal;
          m.header.stamp = ros::Time::now();
          if (b.injected)
          {
            m = *b.injected;
            b.injected.reset();
          }
          b.pub.publish(m);
        }
      }
      rate.sleep();
    }
  }
  std::mutex mutex_;
  std::map<std::string, Body> bodies_;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

// What the planner would read, and what the estimator says about it.
class Observer
{
public:
  explicit Observer(ros::NodeHandle& nh)
  {
    state_sub_ = nh.subscribe<grasp_in_clutter::WorldState>(
        "world_state", 100,
        [this](const auto& m)
        {
          std::lock_guard<std::mutex> lock(mutex_);
          last_state_ = *m;
          ++states_;
          for (const auto& o : m->objects)
            if (o.name == watched_) worst_ = std::max(worst_, deviation(o.pose.position, watched_position_));
          if (watched_ == "robot") worst_ = std::max(worst_, std::hypot(m->robot_x - robot_x_, m->robot_y - robot_y_));
        });
    diag_sub_ = nh.subscribe<diagnostic_msgs::DiagnosticArray>("diagnostics", 10,
                                                               [this](const auto& m)
                                                               {
                                                                 std::lock_guard<std::mutex> lock(mutex_);
                                                                 for (const auto& s : m->status)
                                                                   if (s.name.find("mocap bodies") != std::string::npos)
                                                                   {
                                                                     diag_ = s;
                                                                     ++diagnostics_;
                                                                   }
                                                               });
  }
  static double deviation(const geometry_msgs::Point& a, const geometry_msgs::Point& b)
  {
    const double d = std::hypot(a.x - b.x, a.y - b.y, a.z - b.z);
    return std::isfinite(d) ? d : std::numeric_limits<double>::infinity();
  }
  // From now on, records how far `object` (or "robot") strays from where it is now.
  void watch(const std::string& object)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    watched_ = object;
    worst_ = 0.0;
    robot_x_ = last_state_.robot_x;
    robot_y_ = last_state_.robot_y;
    for (const auto& o : last_state_.objects)
      if (o.name == object) watched_position_ = o.pose.position;
  }
  double worstDeviation()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return worst_;
  }
  std::string diagnostic(const std::string& key)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& kv : diag_.values)
      if (kv.key == key) return kv.value;
    return "";
  }
  int diagnosticLevel()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return diag_.level;
  }
  std::optional<grasp_in_clutter::ObjectState> object(const std::string& name)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& o : last_state_.objects)
      if (o.name == name) return o;
    return std::nullopt;
  }
  grasp_in_clutter::WorldState state()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_state_;
  }
  int states()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return states_;
  }
  int diagnosticsSeen()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return diagnostics_;
  }

private:
  std::mutex mutex_;
  grasp_in_clutter::WorldState last_state_;
  diagnostic_msgs::DiagnosticStatus diag_;
  int states_ = 0, diagnostics_ = 0;
  std::string watched_;
  geometry_msgs::Point watched_position_;
  double robot_x_ = 0, robot_y_ = 0, worst_ = 0;
  // Last, so destroyed first: no callback writes into a destroyed member.
  ros::Subscriber state_sub_, diag_sub_;
};

MocapStream* stream = nullptr;
Observer* observer = nullptr;

int rejectedCount(const std::string& body)
{
  const std::string n = observer->diagnostic(body + " rejected");
  return n.empty() ? 0 : std::stoi(n);
}

// Slips `frame` into `body`'s stream and checks it is rejected for `reason`
// and never reaches /world_state (`watched`: the object, or "robot").
void expectRejected(const std::string& body, const std::string& watched, const geometry_msgs::PoseStamped& frame,
                    const std::string& reason)
{
  const int before = rejectedCount(body);
  observer->watch(watched);
  stream->inject(body, frame);
  ASSERT_TRUE(waitFor([&] { return rejectedCount(body) > before; }, 5.0)) << "no rejection reported for " << body;
  EXPECT_EQ(observer->diagnostic(body + " last rejection"), reason);
  const int states = observer->states();
  ASSERT_TRUE(waitFor([&] { return observer->states() >= states + 5; }, 2.0));
  EXPECT_LT(observer->worstDeviation(), 1e-9) << "the bad frame of " << body << " reached /world_state";
}

TEST(Mocap, GoodPosesReachTheWorldState)
{
  ASSERT_TRUE(waitFor([] { return observer->object("target").has_value() && observer->diagnosticsSeen() > 0; }, 30.0))
      << "no world state from the estimator";
  const auto target = observer->object("target");
  EXPECT_NEAR(target->pose.position.x, 0.0, 1e-9);
  EXPECT_NEAR(target->pose.position.z, 0.025, 1e-9);
  EXPECT_FALSE(target->stale);
  EXPECT_FALSE(observer->state().robot_stale);
}

// object_1's rigid body has its pivot 1 cm along its x and 3 cm above its
// centre (mocap.test): the world state has the centre, in the table frame.
TEST(Mocap, ThePivotOffsetIsTakenOffInTheBodysFrame)
{
  ASSERT_TRUE(waitFor([] { return observer->object("object_1").has_value(); }, 30.0));
  const auto centre = observer->object("object_1")->pose.position;
  EXPECT_NEAR(centre.x, -0.01 * std::cos(0.3), 1e-9);
  EXPECT_NEAR(centre.y, -0.1 - 0.01 * std::sin(0.3), 1e-9);
  EXPECT_NEAR(centre.z, 0.025 - 0.03, 1e-9);
}

// The drivers publish in `world`; with the table's pose there on tf
// (here /tf_static from this test), the estimator takes each pose from its
// header.frame_id into the table frame: the world state does not move when
// the stream changes frame.
TEST(Mocap, APoseInAnotherFrameIsTransformedWithTf2)
{
  static tf2_ros::StaticTransformBroadcaster broadcaster;
  geometry_msgs::TransformStamped table;
  table.header.stamp = ros::Time::now();
  table.header.frame_id = "world";
  table.child_frame_id = "gic/table";
  table.transform.translation.x = 1.5;
  table.transform.translation.y = -2.0;
  table.transform.translation.z = 0.74;
  table.transform.rotation.z = std::sin(0.25);
  table.transform.rotation.w = std::cos(0.25);  // yaw 0.5
  broadcaster.sendTransform(table);
  ASSERT_TRUE(waitFor([] { return observer->object("object_1").has_value(); }, 30.0));
  ros::WallDuration(0.5).sleep();  // the estimator's listener has the transform
  geometry_msgs::PoseStamped in_table = stream->nominal("object_1");
  const double c = std::cos(0.5), s = std::sin(0.5);
  geometry_msgs::PoseStamped in_world = in_table;
  in_world.header.frame_id = "world";
  in_world.pose.position.x = 1.5 + c * in_table.pose.position.x - s * in_table.pose.position.y;
  in_world.pose.position.y = -2.0 + s * in_table.pose.position.x + c * in_table.pose.position.y;
  in_world.pose.position.z = 0.74 + in_table.pose.position.z;
  const double yaw = 0.5 + 2 * std::atan2(in_table.pose.orientation.z, in_table.pose.orientation.w);
  in_world.pose.orientation.z = std::sin(yaw / 2);
  in_world.pose.orientation.w = std::cos(yaw / 2);
  observer->watch("object_1");
  const int states = observer->states();
  stream->setNominal("object_1", in_world);
  ASSERT_TRUE(waitFor([&] { return observer->states() >= states + 25; }, 5.0));
  EXPECT_LT(observer->worstDeviation(), 1e-6) << "the pose in world did not come out where it was in the table frame";
  EXPECT_FALSE(observer->object("object_1")->stale) << "the poses in world were rejected";
  EXPECT_EQ(observer->diagnostic("object_1 last rejection"), "");
  stream->setNominal("object_1", in_table);
}

TEST(Mocap, APoseInAFrameWithoutATransformIsRejectedNamingTheFrame)
{
  geometry_msgs::PoseStamped f = stream->nominal("target");
  f.header.frame_id = "motive";
  const int before = rejectedCount("target");
  observer->watch("target");
  stream->inject("target", f);
  ASSERT_TRUE(waitFor([&] { return rejectedCount("target") > before; }, 5.0));
  EXPECT_NE(observer->diagnostic("target last rejection").find("no transform from its frame 'motive'"),
            std::string::npos)
      << observer->diagnostic("target last rejection");
}

TEST(Mocap, AJumpOfHalfAMetreIsRejected)
{
  geometry_msgs::PoseStamped f = stream->nominal("target");
  f.pose.position.x += 0.5;
  ASSERT_NO_FATAL_FAILURE(expectRejected("target", "target", f, "jumped too far"));
}

TEST(Mocap, ARobotJumpIsRejected)
{
  geometry_msgs::PoseStamped f = stream->nominal("ridgeback");
  f.pose.position.y += 0.5;
  ASSERT_NO_FATAL_FAILURE(expectRejected("ridgeback", "robot", f, "jumped too far"));
}

TEST(Mocap, ANaNPositionIsRejected)
{
  geometry_msgs::PoseStamped f = stream->nominal("object_1");
  f.pose.position.y = std::numeric_limits<double>::quiet_NaN();
  ASSERT_NO_FATAL_FAILURE(expectRejected("object_1", "object_1", f, "not finite"));
}

TEST(Mocap, ANonUnitQuaternionIsRejected)
{
  geometry_msgs::PoseStamped f = stream->nominal("target");
  f.pose.orientation.w = 2.0;
  f.pose.position.x += 0.01;  // a small move: only the quaternion is wrong
  ASSERT_NO_FATAL_FAILURE(expectRejected("target", "target", f, "not a unit quaternion"));
}

TEST(Mocap, AStampOutOfOrderIsRejected)
{
  geometry_msgs::PoseStamped f = stream->nominal("target");
  f.header.stamp -= ros::Duration(1.0);
  f.pose.position.x += 0.01;
  ASSERT_NO_FATAL_FAILURE(expectRejected("target", "target", f, "stamp older than the last one"));
}

TEST(Mocap, AStampFarInTheFutureIsRejected)
{
  geometry_msgs::PoseStamped f = stream->nominal("object_1");
  f.header.stamp += ros::Duration(10.0);
  f.pose.position.x += 0.01;
  ASSERT_NO_FATAL_FAILURE(expectRejected("object_1", "object_1", f, "stamp in the future"));
}

TEST(Mocap, ARigidBodyConfigDoesNotNameIsReportedAndIgnored)
{
  ASSERT_TRUE(waitFor([] { return observer->diagnostic("unknown rigid bodies") == "stranger"; }, 10.0))
      << "the unnamed rigid body was not reported";
  EXPECT_EQ(observer->diagnosticLevel(), diagnostic_msgs::DiagnosticStatus::WARN);
  const grasp_in_clutter::WorldState x = observer->state();
  ASSERT_EQ(x.objects.size(), 2u);
  for (const auto& o : x.objects) EXPECT_NE(o.name, "stranger");
}

TEST(Mocap, AnOccludedBodyGoesStaleAndComesBack)
{
  stream->pause("object_1", true);
  EXPECT_TRUE(waitFor([] { return observer->object("object_1")->stale; }, 2.0));
  EXPECT_FALSE(observer->object("target")->stale);
  stream->pause("object_1", false);
  EXPECT_TRUE(waitFor([] { return !observer->object("object_1")->stale; }, 2.0));
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_mocap");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(1);
  spinner.start();
  MocapStream mocap(nh);
  Observer watch(nh);
  stream = &mocap;
  observer = &watch;
  const int result = RUN_ALL_TESTS();
  ros::shutdown();
  return result;
}
