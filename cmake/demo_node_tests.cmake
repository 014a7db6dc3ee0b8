# rostests of demo_node, record/replay launch files (filled by the demonstrations-node work)
#
# policy_node: a policy checkpoint driving a sim_node, published as a demonstration stream
# (include/gail_vr/ros/policy_ros.h); launch/record_demos.launch records it with `rosbag record`.
add_executable(policy_node src/nodes/policy_node.cpp src/ros/policy_ros.cpp)
target_link_libraries(policy_node gail_vr_ros)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  set(GAIL_VR_DEMO_NODE_TEST_DEFS
    GAIL_VR_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    GAIL_VR_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models"
    GAIL_VR_DEMO_NODE="$<TARGET_FILE:demo_node>"
    GAIL_VR_POLICY_NODE="$<TARGET_FILE:policy_node>"
    GAIL_VR_RECORD_TOOL="$<TARGET_FILE:record_demonstrations>")

  # demo_node in file and live mode and on every kind of bad input (test/demo_node/demo_node.test).
  add_rostest_gtest(test_demo_node test/demo_node/demo_node.test test/demo_node/test_demo_node.cpp)
  target_link_libraries(test_demo_node gail_vr_ros)
  target_include_directories(test_demo_node PRIVATE test)
  target_compile_definitions(test_demo_node PRIVATE ${GAIL_VR_DEMO_NODE_TEST_DEFS})
  add_dependencies(test_demo_node demo_node sim_node)

  # policy_node, the shipped expert's return and record_demos.launch end to end
  # (test/demo_node/policy_node.test).
  add_rostest_gtest(test_policy_node test/demo_node/policy_node.test test/demo_node/test_policy_node.cpp)
  target_link_libraries(test_policy_node gail_vr_ros)
  target_include_directories(test_policy_node PRIVATE test)
  target_compile_definitions(test_policy_node PRIVATE ${GAIL_VR_DEMO_NODE_TEST_DEFS})
  add_dependencies(test_policy_node policy_node sim_node demo_node record_demonstrations)
endif()
