#include "grasp_in_clutter/core/planning/planner_options.h"

#include <cmath>
#include <functional>
#include <optional>
#include <utility>

#include "grasp_in_clutter/core/common/errors.h"
#include "grasp_in_clutter/core/common/yaml_fields.h"

namespace gic
{

namespace
{

// One section of the file (cost:, pbsto:, ...). A key it does not set keeps
// its default; a key it sets must pass the check.
class Section
{
public:
  Section(const YamlFields& doc, const std::string& name)
  {
    if (doc.has(name)) fields_.emplace(doc.map(name));
  }
  // After the last key: anything else in the section is a typo.
  void finish() const
  {
    if (fields_) fields_->rejectUnknownKeys();
  }

  // `convert` turns the value read into the stored one (degrees to radians).
  void number(const std::string& key, double& value, const std::function<bool(double)>& ok, const char* rule,
              double (*convert)(double) = nullptr)
  {
    if (!set(key)) return;
    const double x = check(key, fields_->number(key), ok, rule);
    value = convert ? convert(x) : x;
  }
  void nonNegative(const std::string& key, double& value)
  {
    number(
        key, value, [](double x) { return x >= 0.0; }, "must not be negative");
  }
  void positive(const std::string& key, double& value)
  {
    number(
        key, value, [](double x) { return x > 0.0; }, "must be positive");
  }
  void atLeast(const std::string& key, int& value, int least)
  {
    if (!set(key)) return;
    value = fields_->integer(key);
    if (value < least) fail(key, "must be at least " + std::to_string(least));
  }
  void flag(const std::string& key, bool& value)
  {
    if (set(key)) value = fields_->flag(key, value);
  }
  // A list of numbers, each checked and converted as number() does.
  void numbers(const std::string& key, std::vector<double>& values, const std::function<bool(double)>& ok,
               const std::string& rule, double (*convert)(double) = nullptr)
  {
    if (!set(key)) return;
    const YAML::Node list = fields_->sequence(key);
    values.clear();
    for (size_t i = 0; i < list.size(); ++i)
    {
      double x = 0.0;
      if (!YAML::convert<double>::decode(list[i], x) || !std::isfinite(x) || !ok(x))
        fail(key + "[" + std::to_string(i) + "]", rule);
      values.push_back(convert ? convert(x) : x);
    }
  }
  std::optional<std::string> text(const std::string& key)
  {
    if (!set(key)) return std::nullopt;
    return fields_->text(key);
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const
  {
    throw InputError(fields_->source(), fields_->fieldPath(key), what);
  }

private:
  bool set(const std::string& key) const { return fields_ && fields_->has(key); }
  double check(const std::string& key, double value, const std::function<bool(double)>& ok, const char* rule) const
  {
    if (!ok(value)) fail(key, rule);
    return value;
  }

  std::optional<YamlFields> fields_;
};

void readCost(const YamlFields& doc, CostWeights& c)
{
  Section s(doc, "cost");
  for (auto [key, value] : {std::pair{"w_g", &c.w_g},
                            {"w_phi", &c.w_phi},
                            {"w_e", &c.w_e},
                            {"k", &c.k},
                            {"w_a", &c.w_a},
                            {"w_d", &c.w_d},
                            {"safe_zone_margin", &c.safe_zone_margin},
                            {"w_clear", &c.w_clear},
                            {"w_target", &c.w_target}})
    s.nonNegative(key, *value);
  s.finish();
}

void readApproach(const YamlFields& doc, ApproachOptions& a)
{
  Section s(doc, "approach");
  s.numbers(
      "angles_deg", a.angles, [](double d) { return std::abs(d) < 90.0 && d != 0.0; },
      "must be a number of degrees in (-90, 90), not 0 (the straight line is always tried)", radians);
  s.nonNegative("via_distance", a.via_distance);
  s.number(
      "avoid_failed_deg", a.avoid_failed, [](double d) { return d >= 0.0 && d < 90.0; }, "must be degrees in [0, 90)",
      radians);
  s.flag("prefer_clear", a.prefer_clear);
  s.finish();
}

void readFeasibility(const YamlFields& doc, FeasibilityOptions& f)
{
  Section s(doc, "feasibility");
  s.flag("reject_unsafe", f.reject_unsafe);
  s.nonNegative("backoff_distance", f.backoff_distance);
  s.atLeast("backoff_iterations", f.backoff_iterations, 0);
  s.nonNegative("backoff_follow_speed", f.backoff_follow_speed);
  s.nonNegative("backoff_plan_overrun_max", f.backoff_plan_overrun_max);
  s.nonNegative("backoff_clear_distance", f.backoff_clear_distance);
  s.atLeast("stuck_replans", f.stuck_replans, 0);
  s.flag("clear_before_target", f.clear_before_target);
  s.nonNegative("clear_reach", f.clear_reach);
  s.finish();
}

void readPbsto(const YamlFields& doc, PbstoOptions& p)
{
  Section s(doc, "pbsto");
  s.atLeast("samples", p.samples, 1);
  if (const auto update = s.text("update"))
  {
    if (*update == "best")
      p.update = PbstoUpdate::kBestOfK;
    else if (*update == "weighted")
      p.update = PbstoUpdate::kWeightedMean;
    else
      s.fail("update", "must be best or weighted, not '" + *update + "'");
  }
  s.positive("weight_sharpness", p.weight_sharpness);
  s.nonNegative("sampling_stddev", p.sampling_stddev);
  std::vector<double> scale(p.noise_scale.data(), p.noise_scale.data() + 4);
  s.numbers(
      "noise_scale", scale, [](double x) { return x >= 0.0 && x <= 1e3; }, "must be a non-negative number");
  if (scale.size() != 4) s.fail("noise_scale", "must list 4 numbers (x, y, rotation, gripper)");
  p.noise_scale = Eigen::Vector4d(scale[0], scale[1], scale[2], scale[3]);
  s.nonNegative("cost_threshold", p.cost_threshold);
  s.atLeast("min_steps", p.min_steps, 1);
  s.positive("control_duration", p.control_duration);
  s.atLeast("threads", p.threads, 0);
  s.nonNegative("freeze_margin", p.freeze_margin);
  s.finish();
}

void readReplan(const YamlFields& doc, ReplanOptions& r, double control_duration)
{
  Section s(doc, "replan");
  s.atLeast("many_iterations", r.many_iterations, 0);
  s.atLeast("few_iterations", r.few_iterations, 0);
  s.flag("fresh_line", r.fresh_line);
  s.nonNegative("state_deviation_threshold", r.state_deviation_threshold);
  s.atLeast("initial_actions", r.initial_actions, 1);
  s.positive("initial_speed", r.initial_speed);
  s.positive("time_limit", r.time_limit);
  s.positive("close_duration", r.close_duration);
  s.number(
      "close_rate", r.close_rate, [](double x) { return x < 0.0; }, "must be negative (closing)");
  s.atLeast("grasp_attempts", r.grasp_attempts, 1);
  s.nonNegative("charge_per_rollout_action", r.charge_per_rollout_action);
  s.flag("overlap", r.overlap);
  s.positive("overlap_lead", r.overlap_lead);
  s.nonNegative("overlap_velocity_window", r.overlap_velocity_window);
  s.nonNegative("overlap_lead_factor", r.overlap_lead_factor);
  s.positive("overlap_lead_max", r.overlap_lead_max);
  if (r.overlap_lead + r.overlap_velocity_window >= control_duration)
    s.fail("overlap_lead",
           "with overlap_velocity_window, must be shorter than pbsto.control_duration "
           "(the lead is part of one action)");
  if (r.overlap_lead_max < r.overlap_lead) s.fail("overlap_lead_max", "must be at least overlap_lead");
  if (r.overlap_lead_factor > 0.0 && r.overlap_lead_max + r.overlap_velocity_window >= control_duration)
    s.fail("overlap_lead_max",
           "with overlap_velocity_window, must be shorter than pbsto.control_duration "
           "(the lead is part of one action)");
  s.finish();
}

void readRobust(const YamlFields& doc, RobustOptions& r)
{
  Section s(doc, "robust");
  s.atLeast("worlds", r.worlds, 0);
  s.atLeast("candidates", r.candidates, 1);
  s.finish();
}

}  // namespace

PlannerOptions loadPlannerOptions(const std::string& path)
{
  YAML::Node root = loadYamlFile(path);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);  // an empty file: the defaults
  const YamlFields doc(root, path, "");
  PlannerOptions o;
  readCost(doc, o.cost);
  readApproach(doc, o.approach);
  readFeasibility(doc, o.feasibility);
  readPbsto(doc, o.pbsto);
  readReplan(doc, o.replan, o.pbsto.control_duration);
  readRobust(doc, o.robust);
  doc.rejectUnknownKeys();
  return o;
}

}  // namespace gic
