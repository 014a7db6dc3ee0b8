// The per-iteration statistics as text: one list of scalars makes the CSV and the ROS message.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "gail_vr/core/stats_log.h"

using namespace gail_vr;

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

}  // namespace

TEST(StatsLog, CsvHeaderAndRowHaveOneColumnPerScalarThenTheHistogram) {
  IterationStats s;
  s.iteration = 12;
  s.env_steps = 24576;
  s.d_loss = 1.25;
  s.ppo.explained_variance = -0.5;
  s.bc.validation_nll = 3;
  s.reward_histogram = {4, 0, 7};
  const std::vector<std::string> header = split(csvHeader(3)), row = split(csvRow(s));
  const std::vector<std::string> names = iterationScalarNames();
  ASSERT_EQ(header.size(), names.size() + 3);
  ASSERT_EQ(row.size(), header.size());
  for (size_t i = 0; i < names.size(); ++i) EXPECT_EQ(header[i], names[i]);
  EXPECT_EQ(header[names.size()], "hist_0");
  auto value = [&](const std::string& name) {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return row[i];
    return std::string("(no column)");
  };
  EXPECT_EQ(value("iteration"), "12");
  EXPECT_EQ(value("env_steps"), "24576");
  EXPECT_EQ(value("d_loss"), "1.25");
  EXPECT_EQ(value("explained_variance"), "-0.5");
  EXPECT_EQ(value("bc_validation_nll"), "3");
  EXPECT_EQ(value("hist_2"), "7");
}

// msg/TrainingStats.msg carries every scalar under the same name, in the same order (the trainer
// fills it from the list, so a field missing from the message would not compile; this catches a
// message field the list lacks).
TEST(StatsLog, TrainingStatsMessageHasTheListsScalarsInOrder) {
  std::ifstream msg(std::string(GAIL_VR_SOURCE_DIR) + "/msg/TrainingStats.msg");
  ASSERT_TRUE(msg.good());
  std::vector<std::string> scalars;
  for (std::string line; std::getline(msg, line);) {
    std::stringstream words(line.substr(0, line.find('#')));
    std::string type, name;
    if (!(words >> type >> name)) continue;
    if (type == "float64" || type == "int64" || type == "int32") scalars.push_back(name);
  }
  EXPECT_EQ(scalars, iterationScalarNames());
}

TEST(StatsLog, ProgressLineShowsProgressReturnAndTheDiscriminator) {
  IterationStats s;
  s.iteration = 12;
  s.env_steps = 25000;
  s.true_return = 312.4;
  s.d_loss = 0.5;
  s.advantage_variance = 2.5;
  const std::string line = progressLine(s, 100000, 5000, "gail_vr");
  EXPECT_NE(line.find("iter   12 |     25000/100000 steps ( 25.0%) |   5000 steps/s | ETA   0m15s"), std::string::npos)
      << line;
  EXPECT_NE(line.find("return    312.40 | d_loss  0.5000 | adv var       2.5"), std::string::npos) << line;
  // What each other kind of algorithm learns from, instead of a discriminator it does not have.
  s.bc.train_nll = -1.25;
  s.ppo.value_loss = 0.75;
  s.off.q1 = 10, s.off.q2 = 12, s.off.critic_loss = 0.5;
  EXPECT_NE(progressLine(s, 100000, 5000, "bc").find("return    312.40 | bc nll  -1.2500"), std::string::npos);
  EXPECT_NE(progressLine(s, 100000, 5000, "dagger").find("| bc nll  -1.2500"), std::string::npos);
  EXPECT_NE(progressLine(s, 100000, 5000, "ppo").find("| value loss     0.75 | adv var       2.5"), std::string::npos);
  EXPECT_NE(progressLine(s, 100000, 5000, "sac").find("| q    11.00 | critic loss      0.5"), std::string::npos);
  s.model_loss = 0.0025;
  EXPECT_NE(progressLine(s, 100000, 5000, "mgail_replay").find("| d_loss  0.5000 | model loss   0.0025"),
            std::string::npos);
}
