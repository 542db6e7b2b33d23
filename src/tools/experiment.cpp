// The paper's simulation study, resumable and shardable. No ROS master.
//
//   experiment --scenes 100 --seed 0 --levels none,low,medium,high --planners OR,NR
//              --out results.csv [--shard i/N] [--threads T] [--time-limit S]
//              [--world-config F] [--execution-world-config F] [--objects N]
//              [--planner-config F] [--summary-only] [--trace DIR] [--scene F] [--difficult]
//
// --objects N: random scenes with N objects besides the target (the paper's
// 15). --scene F: every run on the scene file F instead (scene_seed then
// seeds the planning scene's errors and the noise only). --world-config is
// the planner's physics; --execution-world-config, if given, the execution
// world's (the "real" one), so that a study can run the plans in physics
// unlike the planner's.
// Runs are enumerated scene by scene (for each scene, each level, each
// planner); --shard i/N (0 <= i < N) takes every N-th run starting at i.
// A row is appended and flushed as soon as its run ends; a run whose key
// (scene_seed,level,planner) is already in --out is skipped, so a stopped
// study resumes where it was. The summary at the end covers every row in
// --out. Exit code: 0 when the runs finished (whatever their outcomes),
// 2 for bad arguments, 1 for any other error.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "grasp_in_clutter/core/scene/scene_file.h"
#include "grasp_in_clutter/core/study/experiment.h"

namespace
{

struct Arguments
{
  int scenes = 100;
  std::uint64_t seed = 0;
  std::vector<gic::Uncertainty> levels;
  std::vector<gic::Strategy> planners;
  std::string out;
  int shard = 0, shards = 1;
  int threads = -1;
  double time_limit = -1;
  std::string world_config = gic::defaultConfigDir() + "/world.yaml";
  std::string execution_world_config;  // empty: world_config
  // The base's limits between the plan and the execution world; "none": the
  // commands as they are (the studies up to 475c82b).
  std::string robot_config = gic::defaultConfigDir() + "/robot.yaml";
  int objects = 15;                    // other objects in each random scene
  std::string scene_file;              // empty: random scenes
  std::string planner_config = gic::defaultConfigDir() + "/planner.yaml";
  bool summary_only = false;
  bool difficult = false;  // the target behind a wall of objects (random_scene.h)
  std::string trace_dir;  // one JSON trace per run (scripts/plot_run.py draws it)
};

constexpr const char* kUsage =
    "usage: experiment --scenes N --seed S --levels none,low,medium,high --planners OR,NR\n"
    "                  --out results.csv [--shard i/N] [--threads T] [--time-limit SECONDS]\n"
    "                  [--world-config FILE] [--execution-world-config FILE] [--objects N]\n"
    "                  [--planner-config FILE] [--summary-only] [--trace DIR] [--scene FILE]\n"
    "                  [--robot-config FILE|none] [--difficult]\n"
    "levels: none, low, medium, high, xM, pMeN, var-LEVEL (docs/study.md)\n";

[[noreturn]] void usageError(const std::string& why)
{
  std::fprintf(stderr, "experiment: %s\n%s", why.c_str(), kUsage);
  std::exit(2);
}

std::vector<std::string> splitList(const std::string& text)
{
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

long parseInteger(const std::string& flag, const std::string& text, long least)
{
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end || value < least)
    usageError(flag + " takes a whole number of at least " + std::to_string(least) + ", not '" + text + "'");
  return value;
}

// One flag with its value into `a`; the lists stay text until parseLists.
void applyFlag(const std::string& flag, const std::string& value, Arguments& a, std::string& levels,
               std::string& planners)
{
  if (flag == "--scenes")
    a.scenes = parseInteger(flag, value, 1);
  else if (flag == "--seed")
    a.seed = parseInteger(flag, value, 0);
  else if (flag == "--levels")
    levels = value;
  else if (flag == "--planners")
    planners = value;
  else if (flag == "--out")
    a.out = value;
  else if (flag == "--trace")
    a.trace_dir = value;
  else if (flag == "--threads")
    a.threads = parseInteger(flag, value, 0);
  else if (flag == "--world-config")
    a.world_config = value;
  else if (flag == "--execution-world-config")
    a.execution_world_config = value;
  else if (flag == "--robot-config")
    a.robot_config = value;
  else if (flag == "--objects")
    a.objects = static_cast<int>(parseInteger(flag, value, 0));
  else if (flag == "--scene")
    a.scene_file = value;
  else if (flag == "--planner-config")
    a.planner_config = value;
  else if (flag == "--time-limit")
  {
    char* end = nullptr;
    a.time_limit = std::strtod(value.c_str(), &end);
    if (*end || !(a.time_limit > 0)) usageError("--time-limit takes a positive number of seconds");
  }
  else if (flag == "--shard")
  {
    const auto slash = value.find('/');
    if (slash == std::string::npos) usageError("--shard takes i/N, e.g. 0/4");
    a.shards = parseInteger(flag, value.substr(slash + 1), 1);
    a.shard = parseInteger(flag, value.substr(0, slash), 0);
    if (a.shard >= a.shards) usageError("--shard i/N needs 0 <= i < N");
  }
  else
    usageError("unknown argument " + flag);
}

void parseLists(const std::string& levels, const std::string& planners, Arguments& a)
{
  for (const auto& name : splitList(levels))
  {
    try
    {
      a.levels.push_back(gic::parseUncertainty(name));
    }
    catch (const std::exception& e)
    {
      usageError(e.what());
    }
  }
  for (const auto& name : splitList(planners))
  {
    if (name == "OR")
      a.planners.push_back(gic::Strategy::kOnlineReplanning);
    else if (name == "NR")
      a.planners.push_back(gic::Strategy::kNaiveReplanning);
    else
      usageError("unknown planner '" + name + "' (OR or NR)");
  }
  if (a.levels.empty() || a.planners.empty()) usageError("--levels and --planners must not be empty");
}

Arguments parse(int argc, char** argv)
{
  Arguments a;
  std::string levels = "none,low,medium,high", planners = "OR,NR";
  for (int i = 1; i < argc; ++i)
  {
    const std::string flag = argv[i];
    if (flag == "--summary-only")
    {
      a.summary_only = true;
      continue;
    }
    if (flag == "--difficult")
    {
      a.difficult = true;
      continue;
    }
    if (flag == "--help" || flag == "-h")
    {
      std::fputs(kUsage, stdout);
      std::exit(0);
    }
    if (i + 1 >= argc) usageError("missing value after " + flag);
    applyFlag(flag, argv[++i], a, levels, planners);
  }
  if (a.out.empty()) usageError("--out is required");
  parseLists(levels, planners, a);
  return a;
}

void progressBar(int done, int total, double seconds, const std::string& last)
{
  const int width = 30, filled = total ? width * done / total : width;
  const double eta = done ? seconds / done * (total - done) : 0.0;
  std::fprintf(stderr, "\r[%s%s] %d/%d  %.0f s, ETA %.0f s  %-40s", std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), done, total, seconds, eta, last.c_str());
  std::fflush(stderr);
}

}  // namespace

int main(int argc, char** argv)
{
  const Arguments args = parse(argc, argv);
  try
  {
    gic::StudySetup setup(gic::loadWorldOptions(args.world_config));
    if (!args.execution_world_config.empty())
      setup.execution_world = gic::loadWorldOptions(args.execution_world_config, &setup.planning_world);
    setup.other_objects = args.objects;
    setup.difficult = args.difficult;
    setup.base = args.robot_config == "none" ? std::nullopt : std::optional(gic::loadBaseConfig(args.robot_config));
    if (!args.scene_file.empty()) setup.scene = gic::loadSceneFile(args.scene_file);
    gic::PlannerOptions planner = gic::loadPlannerOptions(args.planner_config);
    if (args.threads >= 0) planner.pbsto.threads = args.threads;
    if (args.time_limit > 0) planner.replan.time_limit = args.time_limit;

    if (!args.trace_dir.empty()) std::filesystem::create_directories(args.trace_dir);
    std::set<std::string> done;
    for (const auto& r : gic::readCsv(args.out)) done.insert(r.spec.key());
    std::vector<gic::RunSpec> todo;
    int index = 0;
    for (int s = 0; s < args.scenes; ++s)
      for (auto level : args.levels)
        for (auto strategy : args.planners)
        {
          gic::RunSpec spec{args.seed + static_cast<std::uint64_t>(s), level, strategy};
          if (index++ % args.shards == args.shard && !done.count(spec.key())) todo.push_back(spec);
        }

    if (!args.summary_only && !todo.empty())
    {
      const bool fresh = !std::ifstream(args.out).good();
      std::ofstream out(args.out, std::ios::app);
      if (!out) throw std::runtime_error("cannot write " + args.out);
      if (fresh) out << gic::csvHeader() << "\n" << std::flush;
      const bool terminal = isatty(STDERR_FILENO);
      const auto start = std::chrono::steady_clock::now();
      for (size_t i = 0; i < todo.size(); ++i)
      {
        const gic::RunRecord record = gic::runExperiment(todo[i], setup, planner, {}, args.trace_dir);
        out << gic::csvRow(record) << "\n" << std::flush;
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const std::string last = todo[i].key() + " " + gic::outcomeName(record.result.outcome);
        if (terminal)
          progressBar(static_cast<int>(i + 1), static_cast<int>(todo.size()), seconds, last);
        else
          std::fprintf(stderr, "%zu/%zu %s (%.0f s)\n", i + 1, todo.size(), last.c_str(), seconds);
        // Why a run failed is not in the CSV's columns; say it here.
        if (record.result.outcome == gic::Outcome::kError)
          std::fprintf(stderr, "%s%s: %s\n", terminal ? "\n" : "", todo[i].key().c_str(),
                       record.result.message.c_str());
      }
      if (terminal) std::fprintf(stderr, "\n");
    }
    std::printf("%s", gic::summaryTable(gic::readCsv(args.out)).c_str());
    return 0;
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "experiment: %s\n", e.what());
    return 1;
  }
}
