#include "grasp_in_clutter/core/planning/planner_options.h"

#include <cmath>
#include <optional>
#include <sstream>

#include "grasp_in_clutter/core/common/errors.h"
#include "grasp_in_clutter/core/common/yaml_fields.h"

namespace gic
{

namespace
{

// The shortest text that reads back the same, without an exponent where one
// is not needed (90, not 9e+01).
std::string number(double x)
{
  for (int digits = 1; digits <= 17; ++digits)
  {
    std::ostringstream t;
    t.precision(digits);
    t << x;
    if (std::stod(t.str()) == x && (t.str().find('e') == std::string::npos || digits == 17)) return t.str();
  }
  std::ostringstream t;
  t.precision(17);
  t << x;
  return t.str();
}

// Degrees as the file writes them: rounded to 1e-9, so that radians(30)
// reads 30, not 29.999999999999996.
double degrees(double radians) { return std::round(radians * 180.0 / M_PI * 1e9) / 1e9; }

}  // namespace

std::string SettingRange::text() const
{
  if (std::isinf(low) && std::isinf(high)) return "";
  if (!zero_allowed) return "must be a number of degrees in (" + number(low) + ", " + number(high) + "), not 0";
  if (std::isinf(high))
  {
    if (low == 0.0) return low_open ? "must be positive" : "must not be negative";
    return "must be at least " + number(low);
  }
  return std::string("must be degrees in ") + (low_open ? "(" : "[") + number(low) + ", " + number(high) +
         (high_open ? ")" : "]");
}

bool SettingRange::holds(double x) const
{
  if (!std::isfinite(x)) return false;
  if (!zero_allowed && x == 0.0) return false;
  return (low_open ? x > low : x >= low) && (high_open ? x < high : x <= high);
}

std::string PlannerSetting::key() const
{
  const bool in_degrees = kind == SettingKind::kDegrees || kind == SettingKind::kDegreesList;
  return section + "." + member + (in_degrees ? "_deg" : "");
}

const std::vector<PlannerSetting>& plannerSettings()
{
#define GIC_SETTING_ROW(section_, kind_, type, member_, value, range_, doc_)                                         \
  PlannerSetting{#section_, #member_, SettingKind::kind_, range_, doc_,                                            \
                 [](PlannerOptions& o) -> std::variant<double*, int*, bool*, std::vector<double>*, PbstoUpdate*> \
                 { return &o.section_.member_; }},
  static const std::vector<PlannerSetting> settings = {
      GIC_COST_SETTINGS(GIC_SETTING_ROW) GIC_APPROACH_SETTINGS(GIC_SETTING_ROW)
          GIC_FEASIBILITY_SETTINGS(GIC_SETTING_ROW) GIC_PBSTO_SETTINGS(GIC_SETTING_ROW)
              GIC_REPLAN_SETTINGS(GIC_SETTING_ROW)};
#undef GIC_SETTING_ROW
  return settings;
}

std::string settingText(const PlannerSetting& s, const PlannerOptions& options)
{
  PlannerOptions o = options;
  const auto value = s.in(o);
  switch (s.kind)
  {
    case SettingKind::kNumber:
      return number(*std::get<double*>(value));
    case SettingKind::kInteger:
      return std::to_string(*std::get<int*>(value));
    case SettingKind::kFlag:
      return *std::get<bool*>(value) ? "true" : "false";
    case SettingKind::kDegrees:
      return number(degrees(*std::get<double*>(value)));
    case SettingKind::kDegreesList:
    {
      std::string text = "[";
      for (double a : *std::get<std::vector<double>*>(value)) text += (text.size() > 1 ? ", " : "") + number(degrees(a));
      return text + "]";
    }
    case SettingKind::kUpdate:
      return *std::get<PbstoUpdate*>(value) == PbstoUpdate::kBestOfK ? "best" : "weighted";
  }
  return "";
}

std::string plannerSettingsTable()
{
  std::string table = "| key | default | range | what |\n| --- | --- | --- | --- |\n";
  for (const PlannerSetting& s : plannerSettings())
  {
    const SettingRange& r = s.range;
    std::string range;
    if (s.kind == SettingKind::kFlag)
      range = "true or false";
    else if (s.kind == SettingKind::kUpdate)
      range = "best or weighted";
    else if (std::isinf(r.high))
      range = (r.low_open ? "> " : "≥ ") + number(r.low);
    else
      range = (r.low_open ? "(" : "[") + number(r.low) + ", " + number(r.high) + (r.high_open ? ")" : "]") +
              (r.zero_allowed ? "" : ", not 0");
    if (s.kind == SettingKind::kDegrees || s.kind == SettingKind::kDegreesList) range += " degrees";
    table += "| `" + s.key() + "` | " + settingText(s, PlannerOptions{}) + " | " + range + " | " + s.doc + " |\n";
  }
  return table;
}

namespace
{

void readSetting(const YamlFields& fields, const PlannerSetting& s, PlannerOptions& o)
{
  const std::string key = s.key().substr(s.section.size() + 1);
  if (!fields.has(key)) return;
  const auto fail = [&](const std::string& at, const std::string& what)
  { throw InputError(fields.source(), fields.fieldPath(at), what); };
  const auto checked = [&](const std::string& at, double x)
  {
    if (!s.range.holds(x)) fail(at, s.range.text());
    return x;
  };
  const auto value = s.in(o);
  switch (s.kind)
  {
    case SettingKind::kNumber:
      *std::get<double*>(value) = checked(key, fields.number(key));
      break;
    case SettingKind::kInteger:
    {
      const int n = fields.integer(key);
      checked(key, n);
      *std::get<int*>(value) = n;
      break;
    }
    case SettingKind::kFlag:
      *std::get<bool*>(value) = fields.flag(key, *std::get<bool*>(value));
      break;
    case SettingKind::kDegrees:
      *std::get<double*>(value) = radians(checked(key, fields.number(key)));
      break;
    case SettingKind::kDegreesList:
    {
      const YAML::Node list = fields.sequence(key);
      std::vector<double> angles;
      for (size_t i = 0; i < list.size(); ++i)
      {
        const std::string at = key + "[" + std::to_string(i) + "]";
        double x = 0.0;
        if (!YAML::convert<double>::decode(list[i], x)) fail(at, s.range.text());
        angles.push_back(radians(checked(at, x)));
      }
      *std::get<std::vector<double>*>(value) = angles;
      break;
    }
    case SettingKind::kUpdate:
    {
      const std::string text = fields.text(key);
      if (text == "best")
        *std::get<PbstoUpdate*>(value) = PbstoUpdate::kBestOfK;
      else if (text == "weighted")
        *std::get<PbstoUpdate*>(value) = PbstoUpdate::kWeightedMean;
      else
        fail(key, "must be best or weighted, not '" + text + "'");
      break;
    }
  }
}

// What one setting alone cannot say: the overlapped lead is part of one action.
void checkTogether(const YamlFields& doc, const PlannerOptions& o)
{
  const ReplanOptions& r = o.replan;
  const double window = PlannerConstants::kOverlapVelocityWindow, action = o.pbsto.control_duration;
  const auto fail = [&](const std::string& key, const std::string& what)
  { throw InputError(doc.source(), "replan." + key, what); };
  if (r.overlap_lead + window >= action)
    fail("overlap_lead", "with the 50 ms velocity window, must be shorter than pbsto.control_duration "
                         "(the lead is part of one action)");
  if (r.overlap_lead_max < r.overlap_lead) fail("overlap_lead_max", "must be at least overlap_lead");
  if (r.overlap_lead_factor > 0.0 && r.overlap_lead_max + window >= action)
    fail("overlap_lead_max", "with the 50 ms velocity window, must be shorter than pbsto.control_duration "
                             "(the lead is part of one action)");
}

}  // namespace

PlannerOptions loadPlannerOptions(const std::string& path, const PlannerOptions& base)
{
  YAML::Node root = loadYamlFile(path);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);  // an empty file: the base
  const YamlFields doc(root, path, "");
  PlannerOptions o = base;
  std::optional<YamlFields> section;
  std::string section_name;
  const auto finishSection = [&]
  {
    if (section) section->rejectUnknownKeys();
    section.reset();
  };
  for (const PlannerSetting& s : plannerSettings())
  {
    if (s.section != section_name)
    {
      finishSection();
      section_name = s.section;
      if (doc.has(section_name)) section.emplace(doc.map(section_name));
    }
    if (section) readSetting(*section, s, o);
  }
  finishSection();
  doc.rejectUnknownKeys();
  checkTogether(doc, o);
  return o;
}

}  // namespace gic
