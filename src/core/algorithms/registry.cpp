// The registry: every algorithm the trainer knows, one line each. A recipe is defined in its own
// file beside this one.
#include <stdexcept>

#include "gail_vr/core/algorithm.h"

namespace gail_vr {

AlgorithmRecipe ppoRecipe(), gailVrRecipe(), gailRecipe(), gailGpRecipe(), wgailRecipe(), bcRecipe(), airlRecipe(),
    daggerRecipe(), mgailRecipe(), sacRecipe(), td3Recipe(), dacRecipe(), mgailReplayRecipe();

const std::vector<AlgorithmRecipe>& algorithms() {
  static const std::vector<AlgorithmRecipe> all{
      ppoRecipe(),          // ppo.cpp
      gailVrRecipe(),       // gail.cpp
      gailRecipe(),         // gail.cpp
      gailGpRecipe(),       // gail.cpp
      wgailRecipe(),        // gail.cpp
      bcRecipe(),           // bc.cpp
      airlRecipe(),         // airl.cpp
      daggerRecipe(),       // dagger.cpp
      mgailRecipe(),        // mgail.cpp
      sacRecipe(),          // sac.cpp
      td3Recipe(),          // td3.cpp
      dacRecipe(),          // dac.cpp
      mgailReplayRecipe(),  // mgail_replay.cpp
  };
  return all;
}

std::string algorithmList() {
  std::string out;
  const auto& all = algorithms();
  for (size_t i = 0; i < all.size(); ++i) out += (i == 0 ? "" : i + 1 == all.size() ? " or " : ", ") + all[i].name;
  return out;
}

const AlgorithmRecipe& findAlgorithm(const std::string& name) {
  for (const AlgorithmRecipe& r : algorithms())
    if (r.name == name) return r;
  throw std::invalid_argument("unknown algorithm '" + name + "' (expected " + algorithmList() + ")");
}

TrainerConfig defaultConfig(const std::string& algorithm) {
  TrainerConfig c;
  c.algorithm = algorithm;
  findAlgorithm(algorithm).defaults(c);
  return c;
}

}  // namespace gail_vr
