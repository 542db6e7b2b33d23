#include "grasp_in_clutter/core/planning/planner_options.h"

#include <cmath>

#include "grasp_in_clutter/core/common/errors.h"
#include "grasp_in_clutter/core/common/yaml_fields.h"

namespace gic {

namespace {

double positive(const YamlFields& f, const std::string& key) {
  const double value = f.number(key);
  if (value <= 0.0) throw InputError(f.source(), f.fieldPath(key), "must be positive");
  return value;
}

double nonNegative(const YamlFields& f, const std::string& key) {
  const double value = f.number(key);
  if (value < 0.0) throw InputError(f.source(), f.fieldPath(key), "must not be negative");
  return value;
}

int atLeast(const YamlFields& f, const std::string& key, int least) {
  const int value = f.integer(key);
  if (value < least)
    throw InputError(f.source(), f.fieldPath(key), "must be at least " + std::to_string(least));
  return value;
}

}  // namespace

PlannerOptions loadPlannerOptions(const std::string& path) {
  const YamlFields doc(loadYamlFile(path), path, "");
  PlannerOptions o;

  const YamlFields cost = doc.map("cost");
  o.cost.w_g = nonNegative(cost, "w_g");
  o.cost.w_phi = nonNegative(cost, "w_phi");
  o.cost.w_e = nonNegative(cost, "w_e");
  o.cost.k = nonNegative(cost, "k");
  o.cost.w_a = nonNegative(cost, "w_a");
  o.cost.w_d = nonNegative(cost, "w_d");
  o.cost.safe_zone_margin = nonNegative(cost, "safe_zone_margin");
  o.cost.w_clear = nonNegative(cost, "w_clear");
  o.cost.w_target = nonNegative(cost, "w_target");
  o.cost.w_before = nonNegative(cost, "w_before");
  cost.rejectUnknownKeys();

  const YamlFields approach = doc.map("approach");
  const YAML::Node angles = approach.sequence("angles_deg");
  for (size_t i = 0; i < angles.size(); ++i) {
    double degrees = 0.0;
    if (!YAML::convert<double>::decode(angles[i], degrees) || !(std::abs(degrees) < 90.0) ||
        degrees == 0.0)
      throw InputError(path, approach.fieldPath("angles_deg") + "[" + std::to_string(i) + "]",
                       "must be a number of degrees in (-90, 90), not 0 (the straight line is always tried)");
    o.approach.angles.push_back(degrees * M_PI / 180.0);
  }
  o.approach.via_distance = nonNegative(approach, "via_distance");
  const double avoid_deg = approach.number("avoid_failed_deg", 0.0);
  if (!(avoid_deg >= 0.0 && avoid_deg < 90.0))
    throw InputError(path, approach.fieldPath("avoid_failed_deg"), "must be degrees in [0, 90)");
  o.approach.avoid_failed = avoid_deg * M_PI / 180.0;
  o.approach.prefer_clear = approach.flag("prefer_clear", o.approach.prefer_clear);
  o.approach.clear_along_approach = approach.flag("clear_along_approach", false);  // absent: off
  approach.rejectUnknownKeys();

  const YamlFields goal = doc.map("goal");
  o.goal.clear_between_fingers = goal.flag("clear_between_fingers", o.goal.clear_between_fingers);
  goal.rejectUnknownKeys();

  const YamlFields feasibility = doc.map("feasibility");
  o.feasibility.reject_unsafe = feasibility.flag("reject_unsafe", o.feasibility.reject_unsafe);
  o.feasibility.backoff_distance = nonNegative(feasibility, "backoff_distance");
  o.feasibility.backoff_iterations = atLeast(feasibility, "backoff_iterations", 0);
  // Optional, as the keys added since the studies' configs (docs/results/) were written: absent is off.
  if (feasibility.has("backoff_clear_distance"))
    o.feasibility.backoff_clear_distance = nonNegative(feasibility, "backoff_clear_distance");
  o.feasibility.stuck_replans = atLeast(feasibility, "stuck_replans", 0);
  o.feasibility.push_limit = nonNegative(feasibility, "push_limit");
  o.feasibility.clear_before_target = feasibility.flag("clear_before_target", false);  // absent: off
  if (feasibility.has("clear_attempts")) o.feasibility.clear_attempts = atLeast(feasibility, "clear_attempts", 0);
  if (feasibility.has("clear_reach")) o.feasibility.clear_reach = nonNegative(feasibility, "clear_reach");
  if (feasibility.has("clear_target_margin"))
    o.feasibility.clear_target_margin = nonNegative(feasibility, "clear_target_margin");
  o.feasibility.clear_once_per_side = feasibility.flag("clear_once_per_side", false);  // absent: off
  if (feasibility.has("clear_repeat_distance"))
    o.feasibility.clear_repeat_distance = nonNegative(feasibility, "clear_repeat_distance");
  if (feasibility.has("clear_repeat_turn_deg"))
    o.feasibility.clear_repeat_turn = nonNegative(feasibility, "clear_repeat_turn_deg") * M_PI / 180.0;
  o.feasibility.clear_needs_open_side = feasibility.flag("clear_needs_open_side", false);  // absent: off
  o.feasibility.clear_when_off_course = feasibility.flag("clear_when_off_course", false);  // absent: off
  o.feasibility.stuck_plan_in_place = feasibility.flag("stuck_plan_in_place", false);  // absent: off
  feasibility.rejectUnknownKeys();

  const YamlFields robust = doc.map("robust");
  o.robust.worlds = atLeast(robust, "worlds", 0);
  o.robust.candidates = atLeast(robust, "candidates", 1);
  const std::string aggregate = robust.text("aggregate");
  if (aggregate != "mean" && aggregate != "worst")
    throw InputError(path, robust.fieldPath("aggregate"), "must be mean or worst, not '" + aggregate + "'");
  o.robust.worst_case = aggregate == "worst";
  robust.rejectUnknownKeys();

  const YamlFields pbsto = doc.map("pbsto");
  o.pbsto.samples = atLeast(pbsto, "samples", 1);
  const std::string update = pbsto.has("update") ? pbsto.text("update") : "best";
  if (update == "best") o.pbsto.update = PbstoUpdate::kBestOfK;
  else if (update == "weighted") o.pbsto.update = PbstoUpdate::kWeightedMean;
  else throw InputError(path, pbsto.fieldPath("update"), "must be best or weighted, not '" + update + "'");
  o.pbsto.weight_sharpness = pbsto.number("weight_sharpness", o.pbsto.weight_sharpness);
  if (!(o.pbsto.weight_sharpness > 0.0))
    throw InputError(path, pbsto.fieldPath("weight_sharpness"), "must be positive");
  o.pbsto.sampling_stddev = nonNegative(pbsto, "sampling_stddev");
  o.pbsto.fine_samples = atLeast(pbsto, "fine_samples", 0);
  if (o.pbsto.fine_samples > o.pbsto.samples)
    throw InputError(path, pbsto.fieldPath("fine_samples"), "must not be more than samples");
  o.pbsto.fine_scale = nonNegative(pbsto, "fine_scale");
  const YAML::Node scale = pbsto.sequence("noise_scale");
  if (scale.size() != 4)
    throw InputError(path, pbsto.fieldPath("noise_scale"), "must list 4 numbers (x, y, rotation, gripper)");
  for (int i = 0; i < 4; ++i) {
    double value = 0.0;
    if (!YAML::convert<double>::decode(scale[i], value) || !(value >= 0.0) || value > 1e3)
      throw InputError(path, pbsto.fieldPath("noise_scale") + "[" + std::to_string(i) + "]",
                       "must be a non-negative number");
    o.pbsto.noise_scale[i] = value;
  }
  o.pbsto.settle_time = nonNegative(pbsto, "settle_time");
  o.pbsto.settle_overlap_depth = nonNegative(pbsto, "settle_overlap_depth");
  o.pbsto.max_speed = nonNegative(pbsto, "max_speed");
  o.pbsto.cost_threshold = nonNegative(pbsto, "cost_threshold");
  o.pbsto.min_steps = atLeast(pbsto, "min_steps", 1);
  o.pbsto.control_duration = positive(pbsto, "control_duration");
  o.pbsto.threads = atLeast(pbsto, "threads", 0);
  pbsto.rejectUnknownKeys();

  const YamlFields replan = doc.map("replan");
  o.replan.many_iterations = atLeast(replan, "many_iterations", 0);
  o.replan.few_iterations = atLeast(replan, "few_iterations", 0);
  o.replan.fresh_line = replan.flag("fresh_line", o.replan.fresh_line);
  o.replan.state_deviation_threshold = nonNegative(replan, "state_deviation_threshold");
  o.replan.initial_actions = atLeast(replan, "initial_actions", 1);
  o.replan.initial_speed = positive(replan, "initial_speed");
  o.replan.line_to_goal = replan.flag("line_to_goal", o.replan.line_to_goal);
  o.replan.warm_start_to_goal = replan.flag("warm_start_to_goal", false);  // absent: off
  o.replan.time_limit = positive(replan, "time_limit");
  o.replan.close_duration = positive(replan, "close_duration");
  o.replan.close_rate = replan.number("close_rate");
  if (o.replan.close_rate >= 0.0)
    throw InputError(path, replan.fieldPath("close_rate"), "must be negative (closing)");
  o.replan.close_advance_speed = nonNegative(replan, "close_advance_speed");
  if (replan.has("close_turns_deg")) {
    const YAML::Node turns = replan.sequence("close_turns_deg");
    for (size_t i = 0; i < turns.size(); ++i) {
      double degrees = 0.0;
      if (!YAML::convert<double>::decode(turns[i], degrees) || !(std::abs(degrees) <= 180.0) || degrees == 0.0)
        throw InputError(path, replan.fieldPath("close_turns_deg") + "[" + std::to_string(i) + "]",
                         "must be a number of degrees in [-180, 180], not 0 (closing in place is always tried first)");
      o.replan.close_turns.push_back(degrees * M_PI / 180.0);
    }
  }
  o.replan.charge_per_rollout_action = nonNegative(replan, "charge_per_rollout_action");
  o.replan.grasp_attempts = atLeast(replan, "grasp_attempts", 1);
  o.replan.overlap = replan.flag("overlap", o.replan.overlap);
  o.replan.overlap_lead = positive(replan, "overlap_lead");
  if (o.replan.overlap_lead >= o.pbsto.control_duration)
    throw InputError(path, replan.fieldPath("overlap_lead"),
                     "must be shorter than pbsto.control_duration (the lead is part of one action)");
  o.replan.overlap_velocity_window = nonNegative(replan, "overlap_velocity_window");
  if (o.replan.overlap_lead + o.replan.overlap_velocity_window >= o.pbsto.control_duration)
    throw InputError(path, replan.fieldPath("overlap_velocity_window"),
                     "with overlap_lead, must be shorter than pbsto.control_duration");
  o.replan.velocity_window = nonNegative(replan, "velocity_window");
  if (o.replan.velocity_window >= o.pbsto.control_duration)
    throw InputError(path, replan.fieldPath("velocity_window"),
                     "must be shorter than pbsto.control_duration (the window is the end of one action)");
  replan.rejectUnknownKeys();

  doc.rejectUnknownKeys();
  return o;
}

}  // namespace gic
