// inspect_demonstrations: reads demonstration bags with every check of readDemonstrations and
// prints their summary, or the first problem found (exit code 1).
//   rosrun gail_vr inspect_demonstrations expert.bag
//   rosrun gail_vr inspect_demonstrations --format joint_state --bag robot.bag --episode-gap 2
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "gail_vr/demo/bag_reader.h"
#include "gail_vr/demo/summary.h"
#include "gail_vr/tools/cli.h"

using namespace gail_vr;

namespace {

// Cli takes "--name value" pairs only: bag paths given as positional arguments (anything that is
// neither an option nor an option's value) are taken out here and the rest is left to Cli.
std::vector<char*> takePositionals(int argc, char** argv, std::vector<std::string>& positionals) {
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) == 0 && arg != "--help") {
      rest.push_back(argv[i]);
      if (i + 1 < argc) rest.push_back(argv[++i]);
    } else if (arg == "--help" || arg == "-h" || arg.rfind("-", 0) == 0) {
      rest.push_back(argv[i]);  // Cli prints the usage or names the unknown argument
    } else {
      positionals.push_back(arg);
    }
  }
  return rest;
}

double number(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end || !std::isfinite(v))
    throw std::invalid_argument("option --" + option + " needs a number, got '" + text + "'");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  Cli cli("inspect_demonstrations", "Checks demonstration bags and prints their summary.",
          "FILE.bag [FILE.bag ...] [options]");
  const BagReadOptions defaults;
  const std::string& bag = cli.option("bag", "", "a bag file (or give bags as positional arguments)");
  const std::string& format = cli.option("format", "native", "native | joint_state");
  const std::string& transition =
      cli.option("transition-topic", defaults.topics.transition, "native: Transition topic");
  const std::string& info = cli.option("info-topic", defaults.topics.info, "DemonstrationInfo topic");
  const std::string& joints = cli.option("joint-state-topic", defaults.topics.joint_states, "joint_state: states");
  const std::string& action = cli.option("action-topic", defaults.topics.action, "joint_state: actions");
  const std::string& tolerance = cli.option("pair-tolerance", "0.001", "joint_state: pairing tolerance [s]");
  const std::string& gap = cli.option("episode-gap", "0.5", "joint_state: a longer time gap splits episodes [s]");
  const int64_t& obs_dim = cli.integer("obs-dim", 0, 0, 1 << 20, "expected observation size (0: from the data)");
  const int64_t& act_dim = cli.integer("act-dim", 0, 0, 1 << 20, "expected action size (0: from the data)");
  std::vector<std::string> bags;
  std::vector<char*> rest = takePositionals(argc, argv, bags);
  if (!cli.parse(int(rest.size()), rest.data())) return cli.exitCode();
  BagReadOptions options;
  try {
    if (!bag.empty()) bags.insert(bags.begin(), bag);
    if (bags.empty()) throw std::invalid_argument("no bag given: pass FILE.bag or --bag FILE.bag");
    options.bags = bags;
    options.format = parseBagFormat(format);
    options.topics.transition = transition;
    options.topics.info = info;
    options.topics.joint_states = joints;
    options.topics.action = action;
    options.pair_tolerance = number("pair-tolerance", tolerance);
    options.episode_gap = number("episode-gap", gap);
    options.obs_dim = int(obs_dim);
    options.act_dim = int(act_dim);
    options.validate();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "inspect_demonstrations: %s\n", e.what());
    return 2;
  }
  try {
    const LoadedDemonstrations demos = readDemonstrations(options);
    std::fputs(formatSummary(demos.summary).c_str(), stdout);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "inspect_demonstrations: %s\n", e.what());
    return 1;
  }
  return 0;
}
