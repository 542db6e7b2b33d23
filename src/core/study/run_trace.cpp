#include "grasp_in_clutter/core/study/run_trace.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace gic
{

namespace
{

std::string number(double v)
{
  if (!std::isfinite(v)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

// A JSON string literal: quotes, backslashes and control characters escaped.
std::string quoted(const std::string& text)
{
  std::string out = "\"";
  for (char c : text)
  {
    if (c == '"' || c == '\\')
    {
      out += '\\';
      out += c;
    }
    else if (static_cast<unsigned char>(c) < 0x20)
    {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    }
    else
    {
      out += c;
    }
  }
  return out + "\"";
}

// {"robot": [x, y, rotation, opening], "objects": [[x, y, z, yaw, tilt], ...]}
std::string json(const WorldState& x)
{
  std::ostringstream out;
  out << "{\"robot\": [" << number(x.robot[0]) << ", " << number(x.robot[1]) << ", " << number(x.robot[2]) << ", "
      << number(x.robot[3]) << "], \"objects\": [";
  for (size_t i = 0; i < x.objects.size(); ++i)
  {
    const ObjectPose& p = x.objects[i];
    out << (i ? ", " : "") << "[" << number(p.position.x()) << ", " << number(p.position.y()) << ", "
        << number(p.position.z()) << ", " << number(p.yaw()) << ", " << number(p.tilt()) << "]";
  }
  out << "]}";
  return out.str();
}

std::string json(const Control& u)
{
  return "[" + number(u[0]) + ", " + number(u[1]) + ", " + number(u[2]) + ", " + number(u[3]) + "]";
}

std::string json(const Scene& scene)
{
  std::ostringstream out;
  out << "[";
  for (size_t i = 0; i < scene.objects.size(); ++i)
  {
    const ObjectSpec& o = scene.objects[i];
    out << (i ? ",\n    " : "") << "{\"name\": \"" << o.name << "\", \"shape\": \"" << shapeName(o.shape)
        << "\", \"extent_x\": " << number(o.extent_x) << ", \"extent_y\": " << number(o.extent_y)
        << ", \"radius\": " << number(o.radius) << ", \"height\": " << number(o.height)
        << ", \"mass\": " << number(o.mass) << ", \"friction\": " << number(o.friction) << "}";
  }
  out << "]";
  return out.str();
}

}  // namespace

RunTrace::RunTrace(const Scene& truth, const Scene& planning, double safe_zone_margin, const WorldModel& model)
  : truth_(truth),
    planning_(planning),
    safe_zone_margin_(safe_zone_margin),
    grasp_point_(model.gripper().grasp_point),
    pregrasp_half_length_(model.options().regions.pregrasp_half_length),
    pregrasp_half_width_(model.options().regions.pregrasp_half_width)
{
}

RunHooks RunTrace::record(RunHooks hooks)
{
  auto on_plan = hooks.on_plan;
  hooks.on_plan = [this, on_plan](const Trajectory& plan)
  {
    plans_.push_back({static_cast<int>(steps_.size()), plan});
    if (on_plan) on_plan(plan);
  };
  auto on_step = hooks.on_step;
  hooks.on_step = [this, on_step](const Control& u, const WorldState& observed)
  {
    steps_.push_back({u, observed});
    if (on_step) on_step(u, observed);
  };
  return hooks;
}

void RunTrace::write(const std::string& path, const std::string& header, const RunResult& result,
                     const WorldState& final_state, const Scene& learnt) const
{
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write the trace " + path);
  out << "{" << header << ",\n"
      << " \"outcome\": \"" << outcomeName(result.outcome) << "\", \"grasped\": " << (result.grasped ? "true" : "false")
      << ", \"replans\": " << result.replans << ", \"message\": " << quoted(result.message) << ",\n"
      << " \"back_offs\": [";
  for (size_t i = 0; i < result.back_offs.size(); ++i)
    out << (i ? ", " : "") << "{\"at_action\": " << result.back_offs[i].at_action << ", \"reason\": \""
        << backOffReasonName(result.back_offs[i].reason) << "\"}";
  out << "],\n"
      << " \"table\": {\"size_x\": " << number(truth_.table.size_x) << ", \"size_y\": " << number(truth_.table.size_y)
      << ", \"safe_zone_margin\": " << number(safe_zone_margin_) << "},\n"
      << " \"gripper\": {\"grasp_point\": " << number(grasp_point_)
      << ", \"pregrasp_half_length\": " << number(pregrasp_half_length_)
      << ", \"pregrasp_half_width\": " << number(pregrasp_half_width_) << "},\n"
      << " \"objects\": " << json(truth_) << ",\n"
      << " \"planning_objects\": " << json(planning_) << ",\n"
      << " \"planning_objects_learnt\": " << json(learnt) << ",\n"
      << " \"initial_state\": " << json(initial_) << ",\n"
      << " \"steps\": [";
  for (size_t i = 0; i < steps_.size(); ++i)
    out << (i ? ",\n  " : "\n  ") << "{\"control\": " << json(steps_[i].control)
        << ", \"observed\": " << json(steps_[i].observed) << "}";
  out << "],\n \"plans\": [";
  for (size_t i = 0; i < plans_.size(); ++i)
  {
    const Trajectory& t = plans_[i].trajectory;
    out << (i ? ",\n  " : "\n  ") << "{\"at_action\": " << plans_[i].at_action << ", \"cost\": " << number(t.cost)
        << ", \"controls\": [";
    for (size_t k = 0; k < t.controls.size(); ++k) out << (k ? ", " : "") << json(t.controls[k]);
    out << "], \"states\": [";
    for (size_t k = 0; k < t.states.size(); ++k) out << (k ? ",\n    " : "\n    ") << json(t.states[k]);
    out << "]}";
  }
  out << "],\n \"final_state\": " << json(final_state) << "\n}\n";
}

}  // namespace gic
