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

std::vector<std::filesystem::path> committedConfigs()
{
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(GIC_SOURCE_DIR) + "/docs/results"))
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  return files;
}

// A world config has the world's sections; anything else is a planner config.
bool isWorldConfig(const std::filesystem::path& file)
{
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("physics:", 0) == 0 || line.rfind("regions:", 0) == 0) return true;
  return false;
}

TEST(CommittedConfigs, EveryConfigUnderDocsResultsLoads)
{
  const auto files = committedConfigs();
  for (const auto& file : files)
  {
    try
    {
      if (isWorldConfig(file))
        loadWorldOptions(file.string());
      else
        loadPlannerOptions(file.string());
    }
    catch (const std::exception& e)
    {
      ADD_FAILURE() << file.string() << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace gic
