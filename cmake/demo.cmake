# --- gail_vr_demo: demonstration bags (docs/ARCHITECTURE.md §2: core + rosbag; no roscpp node machinery) -------
# Links rosbag_storage (rosbag::Bag, rosbag::View) and the message runtime only, not roscpp, so
# the layer rule is enforced by the linker: a call into the node API does not link.
find_package(rosbag_storage REQUIRED)
find_package(roscpp_serialization REQUIRED)
find_package(rostime REQUIRED)
find_package(cpp_common REQUIRED)
find_package(roslib REQUIRED)  # ros::package::getPath for package:// mesh URIs (rospack, not the node API)

add_library(gail_vr_demo
  src/demo/bag_format.cpp
  src/demo/bag_reader.cpp
  src/demo/bag_writer.cpp
  src/demo/conversions.cpp
  src/demo/episode_assembler.cpp
  src/demo/serialized_lengths.cpp
  src/demo/summary.cpp)
target_include_directories(gail_vr_demo PUBLIC include ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION})
target_include_directories(gail_vr_demo SYSTEM PUBLIC
  ${rosbag_storage_INCLUDE_DIRS} ${roscpp_serialization_INCLUDE_DIRS} ${rostime_INCLUDE_DIRS} ${cpp_common_INCLUDE_DIRS})
target_link_libraries(gail_vr_demo PUBLIC gail_vr_core ${rosbag_storage_LIBRARIES} ${roscpp_serialization_LIBRARIES}
                                          ${rostime_LIBRARIES} ${cpp_common_LIBRARIES})
add_dependencies(gail_vr_demo ${PROJECT_NAME}_generate_messages_cpp)

# --- tools ---------------------------------------------------------------------------------------
add_executable(inspect_demonstrations src/tools/inspect_demonstrations.cpp)
target_link_libraries(inspect_demonstrations gail_vr_demo)
foreach(tool record_demonstrations evaluate_policy export_policy)
  add_executable(${tool} src/tools/${tool}.cpp)
  target_link_libraries(${tool} gail_vr_demo gail_vr_sim ${roslib_LIBRARIES})
  target_include_directories(${tool} SYSTEM PRIVATE ${roslib_INCLUDE_DIRS})
endforeach()
foreach(tool inspect_demonstrations record_demonstrations evaluate_policy export_policy)
  target_compile_definitions(${tool} PRIVATE GAIL_VR_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()

# --- tests (no ROS master: bag files need none) ---------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_demo
    test/demo/test_round_trip.cpp
    test/demo/test_bad_input.cpp
    test/demo/test_tools.cpp)
  target_link_libraries(test_demo gail_vr_demo gail_vr_sim gtest_main)
  target_compile_definitions(test_demo PRIVATE
    GAIL_VR_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models"
    GAIL_VR_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    GAIL_VR_INSPECT_TOOL="$<TARGET_FILE:inspect_demonstrations>"
    GAIL_VR_RECORD_TOOL="$<TARGET_FILE:record_demonstrations>"
    GAIL_VR_EVALUATE_TOOL="$<TARGET_FILE:evaluate_policy>"
    GAIL_VR_TRAIN_EXPERT_TOOL="$<TARGET_FILE:train_expert>"
    GAIL_VR_LQR_TOOL="$<TARGET_FILE:lqr_expert>")
  add_dependencies(test_demo inspect_demonstrations record_demonstrations evaluate_policy train_expert lqr_expert)
endif()
