# rostests of trainer_node and the training launch files (test/trainer/), and the end-to-end
# benchmark (bench/bench_e2e.cpp, bench/run_e2e_bench.sh).
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  set(GAIL_VR_TRAINER_TEST_DEFS GAIL_VR_TRAINER_NODE="$<TARGET_FILE:trainer_node>"
                                GAIL_VR_SIM_NODE="$<TARGET_FILE:sim_node>"
                                GAIL_VR_DEMO_NODE="$<TARGET_FILE:demo_node>"
                                GAIL_VR_POLICY_NODE="$<TARGET_FILE:policy_node>"
                                GAIL_VR_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  # a, c, d: a launched ros-mode session, its in-process twin, simulator loss.
  add_rostest_gtest(test_train_session test/trainer/train_session.test test/trainer/test_train_session.cpp)
  # b, e: resume equivalence (in_process), bad configurations.
  add_rostest_gtest(test_trainer_config test/trainer/trainer_config.test test/trainer/test_trainer_config.cpp)
  # f: launch/train_distributed.launch with two simulator nodes.
  add_rostest_gtest(test_train_distributed test/trainer/train_distributed.test test/trainer/test_train_distributed.cpp)
  # g: train.launch rviz:=true draws the session in rviz (Xvfb, xwd).
  add_rostest_gtest(test_rviz test/trainer/rviz.test test/trainer/test_rviz.cpp)
  # Every peer stopped (SIGSTOP) in turn: the trainer stops at the stalled call's deadline.
  add_rostest_gtest(test_stalled_peers test/trainer/stalled_peers.test test/trainer/test_stalled_peers.cpp)
  foreach(t test_train_session test_trainer_config test_train_distributed test_rviz test_stalled_peers)
    target_link_libraries(${t} gail_vr_ros)
    target_include_directories(${t} PRIVATE test)
    target_compile_definitions(${t} PRIVATE ${GAIL_VR_TRAINER_TEST_DEFS})
    add_dependencies(${t} trainer_node sim_node demo_node)
  endforeach()
  add_dependencies(test_stalled_peers policy_node)
endif()

# End-to-end env-steps/s of a GAIL-VR session: in-process, one sim node, two sim nodes, beside a
# bare env loop (bench/run_e2e_bench.sh); not a test.
if(GAIL_VR_BENCHMARKS)
  add_executable(bench_e2e bench/bench_e2e.cpp)
  target_link_libraries(bench_e2e gail_vr_ros)
  target_compile_definitions(bench_e2e PRIVATE GAIL_VR_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models"
                                               GAIL_VR_SIM_NODE="$<TARGET_FILE:sim_node>"
                                               GAIL_VR_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(bench_e2e sim_node)
endif()

# Python tests (test/python/): the study runner's statistics and a tiny real study through
# train.launch, and the workspace's rosrun.
if(CATKIN_ENABLE_TESTING)
  set(_python_xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-test_python.xml)
  catkin_run_tests_target("pytest" test_python "pytest-test_python.xml"
    COMMAND "/usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test/python --junitxml=${_python_xml}"
    DEPENDENCIES trainer_node demo_node inspect_demonstrations)
endif()
