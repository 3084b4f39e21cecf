cmake_minimum_required(VERSION 3.16)
project(hydroleg VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Debian's Simbody 3.7 is built without NDEBUG, and some of its classes (StateImpl's cache
# entries) change layout with NDEBUG: defining it here makes Simbody crash in realizeTopology.
# So Release is -O2 without -DNDEBUG; Eigen's own asserts are switched off separately.
set(CMAKE_CXX_FLAGS_RELEASE "-O2" CACHE STRING "Release flags (no NDEBUG, see above)" FORCE)
add_compile_definitions(EIGEN_NO_DEBUG)

find_package(Simbody REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)

# The library holds everything but main, so tests link the same code the CLI runs.
add_library(hydroleg_core STATIC
  src/hydraulic_actuator.cpp
  src/joint_controller.cpp
  src/lqr.cpp
  src/leg_ik.cpp
  src/motion.cpp
  src/yaml_check.cpp
  src/robot_model.cpp
  src/scenario.cpp
  src/humanoid.cpp
  src/actuator_force.cpp
  src/controller_handler.cpp
  src/simulation.cpp
  src/csv_writer.cpp
  src/summary.cpp
  src/joint_report.cpp
  src/tune.cpp
  src/zmp.cpp
  src/gain_scheduler.cpp
  src/ground_contact.cpp
  src/contact_force.cpp
  src/scene.cpp
  src/image.cpp
  src/offscreen_renderer.cpp
  src/robot_scene.cpp
  src/frame_recorder.cpp
  src/external_tool.cpp
  src/csv_table.cpp
  src/plot.cpp
  src/frequency_response.cpp
  src/bode.cpp
  src/servo_analysis.cpp
  src/sweep.cpp
  src/zmp_pendulum.cpp
  src/zmp_motion.cpp
  src/zmp_identify.cpp
)
target_include_directories(hydroleg_core PUBLIC include ${Simbody_INCLUDE_DIR})
target_link_libraries(hydroleg_core PUBLIC ${Simbody_LIBRARIES} Eigen3::Eigen
  yaml-cpp nlohmann_json::nlohmann_json PkgConfig::URDFDOM PkgConfig::OSMESA PNG::PNG Threads::Threads)
target_compile_options(hydroleg_core PRIVATE -Wall -Wextra)

add_executable(hydroleg src/main.cpp)
target_link_libraries(hydroleg PRIVATE hydroleg_core)
target_compile_definitions(hydroleg PRIVATE HYDROLEG_VERSION="${PROJECT_VERSION}")

enable_testing()
add_subdirectory(tests)
