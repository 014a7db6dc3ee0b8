cmake_minimum_required(VERSION 3.16)
project(gail_vr CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Off by default: a -march=native binary can crash on an older CPU and round differently on
# another. scripts/setup.sh turns both on (its build is this machine's, and the studies' numbers
# were made with it).
option(GAIL_VR_NATIVE "Tune for this machine's CPU (-march=native)" OFF)
option(GAIL_VR_BENCHMARKS "Build the benchmarks of bench/ (not tests)" OFF)
add_compile_options(-Wall -Wextra -Wno-maybe-uninitialized)
if(GAIL_VR_NATIVE)
  add_compile_options(-march=native)
endif()

set(ROS_DEPS roscpp rosbag std_msgs std_srvs sensor_msgs geometry_msgs visualization_msgs diagnostic_msgs tf2
    tf2_ros roslib rosgraph_msgs)
find_package(catkin REQUIRED COMPONENTS ${ROS_DEPS} message_generation)
find_package(Eigen3 REQUIRED)
find_package(mujoco REQUIRED)
find_package(urdfdom REQUIRED)

# The study runner's Python package (setup.py), into the devel space's Python path.
catkin_python_setup()

add_message_files(FILES ActionBatch.msg DemonstrationInfo.msg DemonstrationSet.msg RewardStats.msg StepBatch.msg TrainingStats.msg
  Transition.msg)
add_service_files(FILES GetActions.srv GetDemonstrations.srv GetTaskInfo.srv Reset.srv)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES gail_vr_core gail_vr_sim gail_vr_ros gail_vr_demo
  CATKIN_DEPENDS ${ROS_DEPS} message_runtime
  DEPENDS EIGEN3)

# --- gail_vr_core: Eigen and std only (no ROS header) -----------------------------------------
# One file per algorithm recipe, and their registry (include/gail_vr/core/algorithm.h).
file(GLOB GAIL_VR_ALGORITHMS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/core/algorithms/*.cpp)
add_library(gail_vr_core
  src/core/absorbing.cpp
  src/core/airl.cpp
  src/core/bc.cpp
  src/core/checkpoint.cpp
  src/core/demonstrations.cpp
  src/core/discriminator.cpp
  src/core/gaussian_policy.cpp
  src/core/mgail.cpp
  src/core/mlp.cpp
  src/core/off_policy_trainer.cpp
  src/core/normalizer.cpp
  src/core/optimizer.cpp
  src/core/policy_io.cpp
  src/core/ppo.cpp
  src/core/rng.cpp
  src/core/rollout.cpp
  src/core/sac.cpp
  src/core/session.cpp
  src/core/squashed_gaussian.cpp
  src/core/stats_log.cpp
  src/core/policy_updater.cpp
  src/core/replay_buffer.cpp
  src/core/reward_model.cpp
  src/core/td3.cpp
  src/core/trainer.cpp
  src/core/trainer_config.cpp
  src/core/training_loop.cpp
  src/core/twin_critic.cpp
  src/core/variance_regularizer.cpp
  src/core/vec_env.cpp
  ${GAIL_VR_ALGORITHMS})
target_include_directories(gail_vr_core PUBLIC include)
target_link_libraries(gail_vr_core PUBLIC Eigen3::Eigen)

# --- gail_vr_sim: MuJoCo and urdfdom (no ROS header) -----------------------------------------
add_library(gail_vr_sim
  src/sim/lqr.cpp
  src/sim/mujoco_env.cpp
  src/sim/mujoco_vec_env.cpp
  src/sim/tasks.cpp
  src/sim/thread_pool.cpp
  src/sim/urdf_task.cpp)
target_include_directories(gail_vr_sim PUBLIC include ${urdfdom_INCLUDE_DIRS})
target_link_libraries(gail_vr_sim PUBLIC gail_vr_core mujoco::mujoco ${urdfdom_LIBRARIES} pthread)

# --- tools (ROS-free command-line programs) -----------------------------------------------------
foreach(tool train_expert lqr_expert)
  add_executable(${tool} src/tools/${tool}.cpp)
  target_link_libraries(${tool} gail_vr_sim)
  target_compile_definitions(${tool} PRIVATE GAIL_VR_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()

# --- tests ------------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  set(GAIL_VR_CORE_TESTS
    test/core/test_mlp.cpp
    test/core/test_optim.cpp
    test/core/test_policy.cpp
    test/core/test_rollout.cpp
    test/core/test_ppo.cpp
    test/core/test_discriminator.cpp
    test/core/test_airl.cpp
    test/core/test_mgail.cpp
    test/core/test_checkpoint.cpp
    test/core/test_checkpoint_fuzz.cpp
    test/core/test_replay_buffer.cpp
    test/core/test_off_policy_trainer.cpp
    test/core/test_dac.cpp
    test/core/test_sac.cpp
    test/core/test_td3.cpp
    test/core/test_squashed_gaussian.cpp
    test/core/test_session.cpp
    test/core/test_stats_log.cpp
    test/core/test_trainer.cpp)
  catkin_add_gtest(test_core ${GAIL_VR_CORE_TESTS})
  target_link_libraries(test_core gail_vr_core gtest_main)
  target_include_directories(test_core PRIVATE test)
  target_compile_definitions(test_core PRIVATE GAIL_VR_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  catkin_add_gtest(test_sim test/test_models.cpp test/sim/test_tasks.cpp test/sim/test_vec_env.cpp test/sim/test_lqr.cpp)
  target_link_libraries(test_sim gail_vr_sim gtest_main)
  target_compile_definitions(test_sim PRIVATE GAIL_VR_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models"
                                              GAIL_VR_URDF_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models/urdf"
                                              GAIL_VR_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test"
                                              GAIL_VR_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()

# --- benchmarks (not tests; GAIL_VR_BENCHMARKS) --------------------------------------------------
if(GAIL_VR_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_core bench/bench_core.cpp)
  target_link_libraries(bench_core gail_vr_core benchmark::benchmark)
  add_executable(bench_offpolicy bench/bench_offpolicy.cpp)
  target_link_libraries(bench_offpolicy gail_vr_core benchmark::benchmark)
  add_executable(bench_vec_env bench/bench_vec_env.cpp)
  target_link_libraries(bench_vec_env gail_vr_sim)
endif()

# --- gail_vr_demo: demonstration bags (see cmake/demo.cmake) ---
include(cmake/demo.cmake)

# --- gail_vr_ros and nodes ---
# gail_vr_ros: the ROS wrappers (docs/ARCHITECTURE.md §2); only these targets see the catkin include dirs.
add_library(gail_vr_ros
  src/ros/demo_ros.cpp
  src/ros/get_loggers.cpp
  src/ros/param_table.cpp
  src/ros/params.cpp
  src/ros/ros_expert.cpp
  src/ros/ros_vec_env.cpp
  src/ros/sim_conversions.cpp
  src/ros/sim_params.cpp
  src/ros/sim_robot_ros.cpp
  src/ros/sim_visualizer.cpp
  src/ros/simulator_ros.cpp
  src/ros/trainer_params.cpp
  src/ros/trainer_ros.cpp)
target_include_directories(gail_vr_ros PUBLIC include ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION})
target_include_directories(gail_vr_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(gail_vr_ros PUBLIC gail_vr_sim gail_vr_demo ${catkin_LIBRARIES})
add_dependencies(gail_vr_ros ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})

add_executable(sim_node src/nodes/sim_node.cpp)
target_link_libraries(sim_node gail_vr_ros)
add_executable(trainer_node src/nodes/trainer_node.cpp)
target_link_libraries(trainer_node gail_vr_ros)
add_executable(demo_node src/nodes/demo_node.cpp)
target_link_libraries(demo_node gail_vr_ros)
add_executable(controller_node src/nodes/controller_node.cpp src/ros/controller_ros.cpp)
target_link_libraries(controller_node gail_vr_ros)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # The node under test, a twin node with /clock, and the client (test/ros/sim_node.test).
  add_rostest_gtest(test_sim_node test/ros/sim_node.test test/ros/test_sim_node.cpp)
  target_link_libraries(test_sim_node gail_vr_ros)
  target_include_directories(test_sim_node PRIVATE test)
  target_compile_definitions(test_sim_node PRIVATE GAIL_VR_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models"
                                                   GAIL_VR_SIM_NODE="$<TARGET_FILE:sim_node>")
  add_dependencies(test_sim_node sim_node)
  # Conversions and markers, no master needed.
  catkin_add_gtest(test_ros_sim test/ros/test_sim_conversions.cpp)
  target_link_libraries(test_ros_sim gail_vr_ros gtest_main)
  target_compile_definitions(test_ros_sim PRIVATE GAIL_VR_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")
endif()

# Lock-step through sim_node vs. in-process (bench/run_sim_bench.sh); not a test.
if(GAIL_VR_BENCHMARKS)
  add_executable(bench_sim_node bench/bench_sim_node.cpp)
  target_link_libraries(bench_sim_node gail_vr_ros)
  target_compile_definitions(bench_sim_node PRIVATE GAIL_VR_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models"
                                                    GAIL_VR_SIM_NODE="$<TARGET_FILE:sim_node>")
  add_dependencies(bench_sim_node sim_node)
endif()

# --- node tests (see the files) ---
include(cmake/demo_node_tests.cmake)
include(cmake/trainer_tests.cmake)

# --- install space (catkin_make install): the nodes and tools, the libraries and headers, the
# user-facing scripts and everything they and the launch files read from the package directory
# (share/gail_vr; the tools find models/ and data/ there, beside lib/gail_vr). The study runner's
# Python package is installed by catkin_python_setup(); messages by generate_messages().
install(TARGETS gail_vr_core gail_vr_sim gail_vr_demo gail_vr_ros
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS sim_node trainer_node demo_node policy_node controller_node train_expert lqr_expert inspect_demonstrations
                record_demonstrations evaluate_policy export_policy
        RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# scripts/setup.sh's package directory holds one symlink per entry of the repository, and install()
# keeps a symlink a symlink: everything is installed from its real path, and catkin's own link to
# package.xml is replaced by a copy.
get_filename_component(GAIL_VR_REPOSITORY ${CMAKE_CURRENT_SOURCE_DIR}/package.xml REALPATH)
get_filename_component(GAIL_VR_REPOSITORY ${GAIL_VR_REPOSITORY} DIRECTORY)
install(DIRECTORY ${GAIL_VR_REPOSITORY}/include/gail_vr/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY ${GAIL_VR_REPOSITORY}/launch ${GAIL_VR_REPOSITORY}/config ${GAIL_VR_REPOSITORY}/models
                  ${GAIL_VR_REPOSITORY}/data DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# In share/gail_vr/scripts, where the launch files and each other find them (as in the source tree).
install(PROGRAMS scripts/train scripts/study scripts/live_plot scripts/compare_bags scripts/plot_run.sh
        DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/scripts)
install(CODE "file(REMOVE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}/package.xml\")")
install(FILES ${GAIL_VR_REPOSITORY}/LICENSE ${GAIL_VR_REPOSITORY}/package.xml ${GAIL_VR_REPOSITORY}/rosdep.yaml
        DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
