// Writes a random paper scene (and optionally its planning world for an
// uncertainty level) as a scene file, to look at, edit or load elsewhere.
//
//   make_scene --seed N [--level none|low|medium|high|x<M>|p<M>e<N>|var-<level>] [--objects N]
//              [--difficult] [--out scene.yaml]
//
// --difficult: the target at the back of the table behind a packed wall of
// the other objects (random_scene.h).
// --objects: other objects besides the target (the paper's 15); more than
// the table holds is an error that says how many were placed.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "grasp_in_clutter/core/scene/random_scene.h"
#include "grasp_in_clutter/core/scene/scene_file.h"
#include "grasp_in_clutter/core/scene/uncertainty.h"

int main(int argc, char** argv)
{
  std::uint64_t seed = 0;
  std::string level = "none", out;
  gic::RandomSceneOptions options;
  for (int i = 1; i < argc; i += 2)
  {
    const std::string arg = argv[i];
    if (arg == "--difficult")
    {
      options.difficult = true;
      --i;  // no value
      continue;
    }
    if (i + 1 >= argc || (arg != "--seed" && arg != "--level" && arg != "--out" && arg != "--objects"))
    {
      std::fprintf(stderr,
                   "usage: make_scene --seed N [--level none|low|medium|high|x<M>|p<M>e<N>|var-<level>] [--objects N]\n"
                   "                  [--difficult] [--out file]\n");
      return 2;
    }
    if (arg == "--objects")
    {
      char* end = nullptr;
      options.other_objects = static_cast<int>(std::strtol(argv[i + 1], &end, 10));
      if (*end || end == argv[i + 1] || options.other_objects < 0)
      {
        std::fprintf(stderr, "make_scene: --objects takes a whole number of 0 or more, not '%s'\n", argv[i + 1]);
        return 2;
      }
    }
    if (arg == "--seed") seed = std::strtoull(argv[i + 1], nullptr, 10);
    if (arg == "--level") level = argv[i + 1];
    if (arg == "--out") out = argv[i + 1];
  }
  try
  {
    // The planning world of scene `seed` is drawn with seed `seed` too, as
    // the experiment tool does.
    const gic::Scene scene =
        gic::makePlanningScene(gic::makeRandomScene(seed, options), gic::parseUncertainty(level), seed);
    if (out.empty())
      std::fputs(gic::sceneToYaml(scene).c_str(), stdout);
    else
      gic::saveSceneFile(scene, out);
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "make_scene: %s\n", e.what());
    return 1;
  }
  return 0;
}
