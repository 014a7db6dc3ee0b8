cmake_minimum_required(VERSION 3.16)
project(gail_vr CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
option(GAIL_VR_NATIVE "Tune for this machine's CPU (-march=native)" ON)
add_compile_options(-Wall -Wextra -Wno-maybe-uninitialized)
if(GAIL_VR_NATIVE)
  add_compile_options(-march=native)
endif()

set(ROS_DEPS roscpp rosbag std_msgs std_srvs sensor_msgs geometry_msgs visualization_msgs diagnostic_msgs tf2
    tf2_ros)
find_package(catkin REQUIRED COMPONENTS ${ROS_DEPS} message_generation)
find_package(Eigen3 REQUIRED)
find_package(mujoco REQUIRED)
find_package(urdfdom REQUIRED)

add_message_files(FILES ActionBatch.msg StepBatch.msg TrainingStats.msg)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES gail_vr_core
  CATKIN_DEPENDS ${ROS_DEPS} message_runtime
  DEPENDS EIGEN3)

# --- gail_vr_core: Eigen and std only (no ROS header) -----------------------------------------
add_library(gail_vr_core
  src/core/bc.cpp
  src/core/checkpoint.cpp
  src/core/demonstrations.cpp
  src/core/discriminator.cpp
  src/core/gaussian_policy.cpp
  src/core/mlp.cpp
  src/core/normalizer.cpp
  src/core/optimizer.cpp
  src/core/ppo.cpp
  src/core/rng.cpp
  src/core/rollout.cpp
  src/core/trainer.cpp)
target_include_directories(gail_vr_core PUBLIC include)
target_link_libraries(gail_vr_core PUBLIC Eigen3::Eigen)

# --- tests ------------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  set(GAIL_VR_CORE_TESTS
    test/core/test_mlp.cpp
    test/core/test_optim.cpp
    test/core/test_policy.cpp
    test/core/test_rollout.cpp
    test/core/test_ppo.cpp
    test/core/test_discriminator.cpp
    test/core/test_checkpoint.cpp
    test/core/test_trainer.cpp)
  catkin_add_gtest(test_core ${GAIL_VR_CORE_TESTS})
  target_link_libraries(test_core gail_vr_core gtest_main)
  target_include_directories(test_core PRIVATE test)

  catkin_add_gtest(test_models test/test_models.cpp)
  target_link_libraries(test_models mujoco::mujoco gtest_main)
  target_compile_definitions(test_models PRIVATE GAIL_VR_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")
endif()

# --- benchmarks (not tests) -------------------------------------------------------------------
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_core bench/bench_core.cpp)
  target_link_libraries(bench_core gail_vr_core benchmark::benchmark)
endif()
