// The in-process demo: a random paper scene, its planning world at an
// uncertainty level, and OR (or NR) grasping the target in the MuJoCo
// execution world. Prints the progress and the outcome. No ROS.
//
//   grasp_demo [--seed N] [--level none|low|medium|high|x<M>|p<M>e<N>|var-<level>] [--planner OR|NR]
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "grasp_in_clutter/core/study/experiment.h"

namespace
{

int usage(const std::string& why)
{
  std::fprintf(stderr,
               "grasp_demo: %s\nusage: grasp_demo [--seed N] [--level none|low|medium|high|x<M>|p<M>e<N>|var-<level>] [--planner OR|NR]\n",
               why.c_str());
  return 2;
}

// The run the arguments ask for; false with `why` on a bad argument.
bool parseSpec(int argc, char** argv, gic::RunSpec& spec, std::string& why)
{
  for (int i = 1; i < argc; i += 2)
  {
    const std::string flag = argv[i];
    if (i + 1 >= argc) return why = "missing value after " + flag, false;
    const std::string value = argv[i + 1];
    if (flag == "--seed")
    {
      char* end = nullptr;
      spec.scene_seed = std::strtoull(value.c_str(), &end, 10);
      if (*end || value.empty()) return why = "--seed takes a whole number", false;
    }
    else if (flag == "--level")
    {
      try
      {
        spec.level = gic::parseUncertainty(value);
      }
      catch (const std::exception& e)
      {
        return why = e.what(), false;
      }
    }
    else if (flag == "--planner")
    {
      if (value != "OR" && value != "NR") return why = "--planner takes OR or NR", false;
      spec.strategy = value == "OR" ? gic::Strategy::kOnlineReplanning : gic::Strategy::kNaiveReplanning;
    }
    else
      return why = "unknown argument " + flag, false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv)
{
  gic::RunSpec spec;
  spec.scene_seed = static_cast<std::uint64_t>(std::time(nullptr)) % 1000;
  spec.level = gic::Uncertainty::high();
  std::string why;
  if (!parseSpec(argc, argv, spec, why)) return usage(why);
  try
  {
    std::printf("scene %llu, %s uncertainty, %s: planning...\n", static_cast<unsigned long long>(spec.scene_seed),
                spec.level.name.c_str(), gic::strategyName(spec.strategy));
    gic::RunHooks hooks;
    hooks.on_progress = [](const gic::Progress& p)
    {
      if (p.phase == gic::Phase::kExecuting)
        std::printf("  %-10s action %2d  re-plans %2d  predicted cost %10.3g  last re-plan %.3f s\n",
                    gic::phaseName(p.phase), p.executed_actions + 1, p.replans, p.predicted_cost, p.last_replan_s);
      else if (p.phase == gic::Phase::kGrasping)
        std::printf("  %-10s closing the gripper\n", gic::phaseName(p.phase));
      std::fflush(stdout);
    };
    const gic::RunRecord r =
        gic::runExperiment(spec, gic::loadWorldOptions(gic::defaultConfigDir() + "/world.yaml"),
                           gic::loadPlannerOptions(gic::defaultConfigDir() + "/planner.yaml"), hooks);
    const gic::RunResult& x = r.result;
    std::printf(
        "outcome: %s (%s)\n  success: %s, grasped: %s\n  actions %d, re-plans %d, "
        "initial plan %.2f s, mean re-plan %.3f s, elapsed %.1f s\n",
        gic::outcomeName(x.outcome), x.message.c_str(), r.success ? "yes" : "no", x.grasped ? "yes" : "no",
        x.executed_actions, x.replans, x.initial_plan_s, x.replans ? r.replan_s_sum / x.replans : 0.0, x.elapsed_s);
    return 0;
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "grasp_demo: %s\n", e.what());
    return 1;
  }
}
