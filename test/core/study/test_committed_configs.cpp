// Every config committed beside a study in docs/results loads with today's
// loader, so that each study can be run again as its notebook entry says.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "grasp_in_clutter/core/physics/world_options.h"
#include "grasp_in_clutter/core/planning/planner_options.h"

namespace gic
{
namespace
{

// The planner and world configs under `folder` (recursively): the study
// data's, the package's own, the tests'.
std::vector<std::filesystem::path> configsUnder(const std::string& folder, bool recursive)
{
  std::vector<std::filesystem::path> files;
  const auto take = [&](const std::filesystem::path& p)
  {
    const std::string name = p.filename().string();
    if (p.extension() == ".yaml" && (recursive || name.rfind("planner", 0) == 0 || name.rfind("world", 0) == 0))
      files.push_back(p);
  };
  const std::string root = std::string(GIC_SOURCE_DIR) + "/" + folder;
  if (recursive)
  {
    for (const auto& e : std::filesystem::recursive_directory_iterator(root))
      if (e.is_regular_file()) take(e.path());
  }
  else
  {
    for (const auto& e : std::filesystem::directory_iterator(root))
      if (e.is_regular_file()) take(e.path());
  }
  return files;
}

// A world config that gives only some keys is an overlay on config/world.yaml.
bool isOverlay(const std::filesystem::path& file) { return file.filename() == "world_execution_unlike.yaml"; }

// A world config has the world's sections; anything else is a planner config.
bool isWorldConfig(const std::filesystem::path& file)
{
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("physics:", 0) == 0 || line.rfind("regions:", 0) == 0) return true;
  return false;
}

void expectAllLoad(const std::vector<std::filesystem::path>& files)
{
  const WorldOptions world = loadWorldOptions(std::string(GIC_SOURCE_DIR) + "/config/world.yaml");
  for (const auto& file : files)
  {
    try
    {
      if (isWorldConfig(file))
        loadWorldOptions(file.string(), isOverlay(file) ? &world : nullptr);
      else
        loadPlannerOptions(file.string());
    }
    catch (const std::exception& e)
    {
      ADD_FAILURE() << file.string() << ": " << e.what();
    }
  }
}

TEST(CommittedConfigs, EveryConfigUnderDocsResultsLoads)
{
  expectAllLoad(configsUnder("docs/results", true));
}

// The package's planner and world configs, and the tests' own.
TEST(CommittedConfigs, EveryPlannerAndWorldConfigOfThePackageAndItsTestsLoads)
{
  const auto package = configsUnder("config", false), tests = configsUnder("test/data", false);
  ASSERT_GE(package.size(), 5u);
  ASSERT_GE(tests.size(), 1u);
  expectAllLoad(package);
  expectAllLoad(tests);
}

}  // namespace
}  // namespace gic
