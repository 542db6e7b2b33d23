// One simulation of a WorldModel: an mjData, the state x_t read and written,
// and the transition x_{t+1} = f(x_t, u_t) of the paper's Eq. (1) as step().
// Cheap to create once, never created in a planning loop: each planner worker
// owns one World and restores a Snapshot at the start of every rollout.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "grasp_in_clutter/core/base/velocity_limiter.h"
#include "grasp_in_clutter/core/common/rng.h"
#include "grasp_in_clutter/core/physics/frozen_objects.h"
#include "grasp_in_clutter/core/physics/world_model.h"
#include "grasp_in_clutter/core/physics/world_state.h"

namespace gic
{

// Everything mj_step reads, so that a restored world continues bit for bit.
struct Snapshot
{
  std::vector<mjtNum> qpos, qvel, act, ctrl, qacc_warmstart;
  mjtNum time = 0.0;
  std::vector<char> frozen;  // per object (FrozenObjects); empty: none
};

// The contacts the physics steps have had: their mean says what a step costs.
struct ContactCount
{
  long long steps = 0, contacts = 0;
  double mean() const { return steps > 0 ? static_cast<double>(contacts) / steps : 0.0; }
};

struct StepResult
{
  bool ok = true;
  std::string problem;  // set when !ok: what went wrong, naming the body
};

class World
{
public:
  explicit World(std::shared_ptr<const WorldModel> model);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldModel& worldModel() const { return *model_; }
  // The model stepped: the shared one, or this world's copy when it freezes.
  const mjModel* model() const { return frozen_ ? frozen_->model() : model_->model(); }
  mjData* data() { return data_; }
  const mjData* data() const { return data_; }
  double time() const { return data_->time; }

  // Back to the scene's initial state, at rest.
  void reset();
  WorldState state() const;
  // The same into an existing state, without allocating once it has the size.
  void readState(WorldState& out) const;
  // Poses as given, all velocities zero, every object awake.
  void setState(const WorldState& state);
  // After setState(now): the velocities of the robot's x, y, rotation and of
  // every object from the poses' change since `earlier`, `window` seconds
  // before (the fingers stay at rest).
  void setVelocitiesFrom(const WorldState& earlier, const WorldState& now, double window);
  Snapshot snapshot() const;
  void restore(const Snapshot& snapshot);

  // Ours (pbsto.freeze_margin), planning worlds only: from now on this world
  // steps its own copy of the model, in which freezeOutOfReach() freezes the
  // objects out of the gripper's reach (frozen_objects.h); they wake as
  // moving bodies come near, and snapshots keep which are frozen.
  void enableFreezing(double margin);
  void freezeOutOfReach();
  int frozenCount() const { return frozen_ ? frozen_->frozenCount() : 0; }

  const ContactCount& contactCount() const { return contacts_; }

  // Eq. (3): from now on add N(0, beta^2) to the robot's x, y, rotation
  // velocities and to all six velocities of every object after each physics
  // step. beta = 0 switches the noise off. Not in a world that freezes.
  void setVelocityNoise(double beta, std::uint64_t seed);

  // Ours: from now on the robot's x, y and rotation commands go through the
  // base controller's limiter, as on the robot and in the simulated stack
  // (base_controller): before each physics step the gripper velocity becomes
  // the base's twist through the mount, limited in speed and in its change
  // since the last step (limitTwist), and back. A plan's action then starts
  // with the base's acceleration, not with a one-step jump. The study's
  // execution world and the planner's worlds alike, so that a rollout
  // predicts the motion the robot makes. The limiter starts from the robot's
  // velocity whenever a state is set or restored.
  void limitCommandsAsTheBase(const VelocityLimits& limits, const GripperInBase& mount);

  // Applies u for `duration` seconds (the paper's Delta_t). Stops early and
  // reports a problem if MuJoCo warns (instability) or a value turns NaN.
  StepResult step(const Control& u, double duration);
  // The same for a number of physics steps.
  StepResult stepPhysics(const Control& u, int steps);

  // True when both fingers touch the object (used after closing the gripper).
  bool fingersTouch(int object) const;
  // Applies `closing` for `duration` (at least ten physics steps); true when
  // both fingers touch the object in most of the last ten steps (the
  // execution noise breaks a squeezed contact for a step now and then, so
  // one instant says little). False if the physics breaks.
  bool closeGripper(int object, const Control& closing, double duration);

private:
  void setControl(const Control& u);
  // limitCommandsAsTheBase: u with its x, y and rotation limited from the last step's.
  Control baseLimited(const Control& u);
  // The limiter's last output: the robot's velocity as the base's twist.
  void followRobotVelocity();
  // physics.servo_force_limit / servo_torque_limit: before each physics step,
  // the x, y and rotation ctrl such that the servo pushes with at most the limit.
  void limitServoEffort(const Control& u);
  void addVelocityNoise();
  std::optional<std::string> findProblem() const;

  std::shared_ptr<const WorldModel> model_;
  mjData* data_ = nullptr;
  std::unique_ptr<FrozenObjects> frozen_;
  ContactCount contacts_;
  double noise_beta_ = 0.0;
  Rng noise_rng_{0};
  struct BaseLimiter
  {
    VelocityLimits limits;
    GripperInBase mount;
    BaseTwist output;  // the last step's; the robot's velocity after setState and restore
  };
  std::optional<BaseLimiter> base_;
};

}  // namespace gic
