#include "grasp_in_clutter/core/study/experiment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include "grasp_in_clutter/core/common/errors.h"
#include "grasp_in_clutter/core/common/number_format.h"
#include "grasp_in_clutter/core/scene/random_scene.h"
#include "grasp_in_clutter/core/study/run_trace.h"
#include "grasp_in_clutter/core/study/sim_execution_world.h"

namespace gic
{

std::string RunSpec::key() const
{
  return std::to_string(scene_seed) + "," + level.name + "," + strategyName(strategy);
}

StudyWorlds buildStudyWorlds(const RunSpec& spec, const StudySetup& setup)
{
  RandomSceneOptions scene_options;
  scene_options.other_objects = setup.other_objects;
  scene_options.difficult = setup.difficult;
  StudyWorlds w;
  w.truth = setup.scene ? *setup.scene : makeRandomScene(spec.scene_seed, scene_options);
  w.planning = makePlanningScene(w.truth, spec.level, spec.scene_seed);
  w.execution_model = WorldModel::build(w.truth, setup.execution_world, "execution world");
  w.planning_model = WorldModel::build(w.planning, setup.planning_world, "planning world");
  return w;
}

RunRecord runExperiment(const RunSpec& spec, const StudySetup& setup, const PlannerOptions& planner_options,
                        const RunHooks& hooks, const std::string& trace_dir)
{
  const StudyWorlds worlds = buildStudyWorlds(spec, setup);
  const Scene& truth = worlds.truth;
  const Scene& planning = worlds.planning;
  const auto& true_model = worlds.execution_model;
  const auto& planning_model = worlds.planning_model;
  Pbsto planner(planning_model, planner_options, planning_model->targetIndex(), setup.base);
  SimExecutionWorld execution(true_model, planning, spec.level.executionVelocityNoise(), spec.scene_seed * 7919 + 1,
                              setup.base);

  RunRecord record;
  record.spec = spec;
  std::optional<RunTrace> trace;
  if (!trace_dir.empty())
  {
    trace.emplace(truth, planning, planner_options.cost.safe_zone_margin, *planning_model);
    trace->start(execution.trueState());
  }
  record.result = runStrategy(spec.strategy, planner, execution, spec.scene_seed * 104729 + 3,
                              trace ? trace->record(hooks) : hooks);
  // The paper's success: the run stopped with the target in the pre-grasp
  // region and nothing dropped. The executor decides it on the observed
  // state before closing the gripper, which here is the true one; closing
  // may then move the target, so the end state is no judge of it.
  record.success = (record.result.outcome == Outcome::kSucceeded || record.result.outcome == Outcome::kNotHeld) &&
                   true_model->objectsOffTable(execution.trueState()).empty();
  if (trace)
  {
    const std::string header = "\"scene_seed\": " + std::to_string(spec.scene_seed) + ", \"level\": \"" +
                               spec.level.name + "\", \"planner\": \"" + strategyName(spec.strategy) +
                               "\", \"success\": " + (record.success ? "true" : "false");
    trace->write(trace_dir + "/" + std::to_string(spec.scene_seed) + "_" + spec.level.name + "_" +
                     strategyName(spec.strategy) + ".json",
                 header, record.result, execution.trueState(), planner.model().scene());
  }
  for (double s : record.result.replan_s)
  {
    record.replan_s_sum += s;
    record.replan_s_sumsq += s * s;
  }
  return record;
}

namespace
{
// The header before the accountings' columns (up to 48351bc).
const std::string kHeaderBeforeAccountings =
    "scene_seed,level,planner,success,outcome,grasped,replans,execution_cost,elapsed_s,"
    "initial_plan_s,mean_replan_s,dropped,executed_actions,replan_s_sum,replan_s_sumsq,"
    "unstable_rollouts,planning_charged_s,rollout_actions,late_replans,fallback_replans";
}  // namespace

std::string csvHeader()
{
  return kHeaderBeforeAccountings + ",initial_plan_charged_s,planning_waited_s,planning_overlapped_s,elapsed_papers_s";
}

namespace
{
// Older headers read too: the missing columns as 0 (the header cut before
// the accountings, fallback_replans, late_replans or planning_charged_s), and
// the column of a removed lever (closing_turns, up to 9d9770b) ignored.
bool legacyCsvHeader(const std::string& line)
{
  const std::string& h = kHeaderBeforeAccountings;
  if (line == h || line == h + ",closing_turns") return true;
  for (const char* first_missing : {",fallback_replans", ",late_replans", ",planning_charged_s"})
    if (line == h.substr(0, h.find(first_missing))) return true;
  return false;
}
}  // namespace

std::string csvRow(const RunRecord& r)
{
  std::ostringstream out;
  const RunResult& x = r.result;
  std::string dropped;
  for (const auto& name : x.dropped) dropped += (dropped.empty() ? "" : " ") + name;
  const double mean_replan = x.replans > 0 ? r.replan_s_sum / x.replans : 0.0;
  out << r.spec.key() << "," << (r.success ? 1 : 0) << "," << outcomeName(x.outcome) << "," << (x.grasped ? 1 : 0)
      << "," << x.replans << "," << formatExact(x.execution_cost) << "," << formatExact(x.elapsed_s) << ","
      << formatExact(x.initial_plan_s) << "," << formatExact(mean_replan) << "," << dropped << "," << x.executed_actions
      << "," << formatExact(r.replan_s_sum) << "," << formatExact(r.replan_s_sumsq) << "," << x.unstable_rollouts << ","
      << formatExact(x.planning_charged_s) << "," << x.rollout_actions << "," << x.late_replans << ","
      << x.fallback_replans << "," << formatExact(x.initial_plan_charged_s) << "," << formatExact(x.planning_waited_s)
      << "," << formatExact(x.planning_overlapped_s) << "," << formatExact(x.elapsed_papers_s);
  return out.str();
}

namespace
{

std::vector<std::string> split(const std::string& line)
{
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

Outcome parseOutcome(const std::string& name)
{
  for (Outcome o : {Outcome::kSucceeded, Outcome::kNotHeld, Outcome::kObjectDropped, Outcome::kTimedOut,
                    Outcome::kStopped, Outcome::kError})
    if (name == outcomeName(o)) return o;
  throw std::invalid_argument("unknown outcome '" + name + "'");
}

}  // namespace

std::vector<RunRecord> readCsv(const std::string& path)
{
  std::vector<RunRecord> records;
  std::ifstream in(path);
  if (!in) return records;
  std::string line;
  const size_t all_columns = split(csvHeader()).size();
  size_t columns = all_columns;
  for (int number = 1; std::getline(in, line); ++number)
  {
    if (number == 1)
    {
      if (legacyCsvHeader(line))
        columns = split(line).size();
      else if (line != csvHeader())
        throw InputError(path, "line 1", "not a results file of this version (header differs)");
      continue;
    }
    // Empty, or the header again: shards appending to one file may each
    // have written it.
    if (line.empty() || line == csvHeader()) continue;
    const auto f = split(line);
    // A row cut off by a stop mid-write is ignored; the run is done again.
    if (f.size() != columns) continue;
    try
    {
      RunRecord r;
      r.spec.scene_seed = std::stoull(f[0]);
      r.spec.level = parseUncertainty(f[1]);
      if (f[2] != "OR" && f[2] != "NR") throw std::invalid_argument("planner '" + f[2] + "'");
      r.spec.strategy = f[2] == "OR" ? Strategy::kOnlineReplanning : Strategy::kNaiveReplanning;
      r.success = f[3] == "1";
      r.result.outcome = parseOutcome(f[4]);
      r.result.grasped = f[5] == "1";
      r.result.replans = std::stoi(f[6]);
      r.result.execution_cost = std::stod(f[7]);
      r.result.elapsed_s = std::stod(f[8]);
      r.result.initial_plan_s = std::stod(f[9]);
      std::stringstream names(f[11]);
      for (std::string name; names >> name;) r.result.dropped.push_back(name);
      r.result.executed_actions = std::stoi(f[12]);
      r.replan_s_sum = std::stod(f[13]);
      r.replan_s_sumsq = std::stod(f[14]);
      r.result.unstable_rollouts = std::stoi(f[15]);
      if (f.size() > 17)
      {
        r.result.planning_charged_s = std::stod(f[16]);
        r.result.rollout_actions = std::stoi(f[17]);
      }
      if (f.size() > 18) r.result.late_replans = std::stoi(f[18]);
      if (f.size() > 19) r.result.fallback_replans = std::stoi(f[19]);
      r.result.elapsed_papers_s = std::nan("");  // not in a study from before the accountings
      if (f.size() == all_columns)
      {
        r.result.initial_plan_charged_s = std::stod(f[20]);
        r.result.planning_waited_s = std::stod(f[21]);
        r.result.planning_overlapped_s = std::stod(f[22]);
        r.result.elapsed_papers_s = std::stod(f[23]);
      }
      records.push_back(r);
    }
    catch (const std::exception& e)
    {
      throw InputError(path, "line " + std::to_string(number), e.what());
    }
  }
  return records;
}

namespace
{

struct Stats
{
  double n = 0, sum = 0, sumsq = 0;
  void add(double x) { ++n, sum += x, sumsq += x * x; }
  double mean() const { return n > 0 ? sum / n : NAN; }
  double sd() const { return n > 1 ? std::sqrt(std::max(0.0, (sumsq - sum * sum / n) / (n - 1))) : 0.0; }
  // Normal approximation; fine for the 100 runs per cell of the study.
  double ci95() const { return n > 1 ? 1.96 * sd() / std::sqrt(n) : 0.0; }
};

std::string meanCi(const Stats& s, const char* format)
{
  if (s.n == 0) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, s.mean(), s.ci95());
  return buffer;
}

}  // namespace

std::string summaryTable(const std::vector<RunRecord>& records)
{
  struct Cell
  {
    int runs = 0, successes = 0, grasped = 0;
    Stats replans, cost, elapsed, elapsed_papers, initial;
    std::vector<double> costs;  // for the median: the edge term makes the mean explode
    double replan_n = 0, replan_sum = 0, replan_sumsq = 0;
  };
  std::map<std::pair<Uncertainty, std::string>, Cell> cells;
  for (const RunRecord& r : records)
  {
    Cell& c = cells[{r.spec.level, strategyName(r.spec.strategy)}];
    ++c.runs;
    c.replans.add(r.result.replans);
    c.initial.add(r.result.initial_plan_s);
    c.replan_n += r.result.replans;
    c.replan_sum += r.replan_s_sum;
    c.replan_sumsq += r.replan_s_sumsq;
    if (r.success)
    {
      ++c.successes;
      c.grasped += r.result.grasped;
      c.cost.add(r.result.execution_cost);
      c.costs.push_back(r.result.execution_cost);
      c.elapsed.add(r.result.elapsed_s);
      if (std::isfinite(r.result.elapsed_papers_s)) c.elapsed_papers.add(r.result.elapsed_papers_s);
    }
  }
  std::ostringstream out;
  out << "| level | planner | runs | success | grasped | re-plans | execution cost (successes) | "
         "median cost | elapsed s (successes) | elapsed s, the paper's times | initial plan s (mean ± sd) | "
         "re-plan s (mean ± sd) |\n"
      << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (auto& [key, c] : cells)
  {
    char line[512];
    std::sort(c.costs.begin(), c.costs.end());
    const double median_cost = c.costs.empty() ? NAN : c.costs[c.costs.size() / 2];
    const double rmean = c.replan_n > 0 ? c.replan_sum / c.replan_n : NAN;
    const double rsd =
        c.replan_n > 1
            ? std::sqrt(std::max(0.0, (c.replan_sumsq - c.replan_sum * c.replan_sum / c.replan_n) / (c.replan_n - 1)))
            : 0.0;
    std::snprintf(line, sizeof line,
                  "| %s | %s | %d | %.0f%% | %.0f%% | %s | %s | %.3g | %s | %s | %.2f ± %.2f | %.3f ± %.3f |\n",
                  key.first.name.c_str(), key.second.c_str(), c.runs,
                  100.0 * c.successes / c.runs, c.successes ? 100.0 * c.grasped / c.successes : 0.0,
                  meanCi(c.replans, "%.1f ± %.1f").c_str(), meanCi(c.cost, "%.3g ± %.2g").c_str(), median_cost,
                  meanCi(c.elapsed, "%.1f ± %.1f").c_str(), meanCi(c.elapsed_papers, "%.1f ± %.1f").c_str(),
                  c.initial.mean(), c.initial.sd(), rmean, rsd);
    out << line;
  }
  return out.str();
}

}  // namespace gic
