// rostest client of launch/train_distributed.launch (test/trainer/train_distributed.test): two
// simulator nodes /sim_0 and /sim_1, the trainer steps both (~sim_namespaces), trains on the sum
// of their environments and finishes the session with the usual outputs.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <gail_vr/GetTaskInfo.h>

#include "trainer_test_util.h"

using namespace gail_vr;

TEST(TrainDistributed, TrainerStepsBothSimulatorsAndFinishes) {
  std::string dir;
  ASSERT_TRUE(ros::param::get("/trainer/output_dir", dir));
  ASSERT_TRUE(test::waitUntil([&] { return test::fileExists(dir + "/result.txt"); }, 100))
      << "the session did not finish (no " << dir << "/result.txt)";

  std::vector<std::string> namespaces;
  ASSERT_TRUE(ros::param::get("/trainer/sim_namespaces", namespaces));
  ASSERT_EQ(namespaces, (std::vector<std::string>{"/sim_0", "/sim_1"}));
  int total_envs = 0;
  std::vector<int> seeds;
  for (const std::string& ns : namespaces) {
    ASSERT_TRUE(ros::service::waitForService(ns + "/get_task_info", ros::Duration(10))) << ns;
    gail_vr::GetTaskInfo info;
    ASSERT_TRUE(ros::service::call(ns + "/get_task_info", info)) << ns;
    EXPECT_EQ(info.response.task, "hopper") << ns;
    EXPECT_EQ(info.response.num_envs, 2u) << ns;
    total_envs += int(info.response.num_envs);
    int seed = -1;
    EXPECT_TRUE(ros::param::get(ns + "/seed", seed));
    seeds.push_back(seed);
  }
  EXPECT_EQ(total_envs, 4);
  EXPECT_EQ(seeds, (std::vector<int>{11, 1011})) << "each simulator has its own seed";

  int num_steps = 0, total_steps = 0;
  ASSERT_TRUE(ros::param::get("/trainer/num_steps", num_steps));
  ASSERT_TRUE(ros::param::get("/trainer/total_env_steps", total_steps));
  const int64_t per_iteration = int64_t(total_envs) * num_steps;
  ASSERT_EQ(total_steps % per_iteration, 0);
  const int64_t iterations = total_steps / per_iteration;
  EXPECT_EQ(iterations, 8);

  // The trainer saw the sum of both simulators' environments.
  Checkpoint ck;
  ASSERT_NO_THROW(ck = Checkpoint::read(dir + "/checkpoint.ck"));
  EXPECT_EQ(ck.getInt("num_envs"), total_envs);
  EXPECT_EQ(ck.getInt("iteration"), iterations);
  EXPECT_EQ(ck.getInt("env_steps"), total_steps);
  EXPECT_EQ(ck.getBytes("task"), "hopper");
  EXPECT_EQ(ck.get("episode_return", -1).size(), total_envs);

  const test::Csv csv = test::readCsv(dir + "/progress.csv");
  ASSERT_EQ(int64_t(csv.rows.size()), iterations);
  for (size_t k = 0; k < csv.rows.size(); ++k) {
    EXPECT_EQ(csv.value(k, "iteration"), double(k + 1));
    EXPECT_EQ(csv.value(k, "env_steps"), double(int64_t(k + 1) * per_iteration));
    EXPECT_TRUE(std::isfinite(csv.value(k, "d_loss")));
    EXPECT_TRUE(std::isfinite(csv.value(k, "advantage_variance")));
  }
  const std::string result = test::readText(dir + "/result.txt");
  EXPECT_NE(result.find("task hopper, algorithm gail_vr, seed 11, " + std::to_string(total_steps) + " env steps, " +
                        std::to_string(iterations) + " iterations"),
            std::string::npos)
      << result;
  if (!HasFailure()) {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_train_distributed");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
