cmake_minimum_required(VERSION 3.16)
project(hydroleg VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Simbody comes from scripts/build-simbody.sh (make build runs it): Debian's 3.7 source built
# with NDEBUG as static libraries into .deps/simbody/, 1.9x faster than Debian's libsimbody,
# which is built without NDEBUG (docs/performance.md). Some Simbody classes (StateImpl's cache entries) change layout
# with NDEBUG, so hydroleg must define it exactly when its Simbody did: with our build, always;
# with -DHYDROLEG_SYSTEM_SIMBODY=ON (Debian's libsimbody-dev), never — defining it there makes
# Simbody crash in realizeTopology. hydroleg's Release is -O2 (-O3 bought it 0.8 %; our Simbody is -O3);
# Eigen's asserts are off separately.
set(CMAKE_CXX_FLAGS_RELEASE "-O2" CACHE STRING "Release flags (NDEBUG follows Simbody, see above)" FORCE)
option(HYDROLEG_SYSTEM_SIMBODY "use the system's Simbody (Debian's, built without NDEBUG)" OFF)
set(HYDROLEG_SIMBODY_PREFIX "${CMAKE_SOURCE_DIR}/.deps/simbody" CACHE PATH "where build-simbody.sh installed Simbody")
add_compile_definitions(EIGEN_NO_DEBUG)
# One build for the CLI, the tests and the Python module (a shared object): everything is
# position-independent, against the one position-independent Simbody that build-simbody.sh
# builds, with no semantic interposition, so calls inside hydroleg_core and Simbody stay direct
# and inlinable as in an executable (docs/performance.md measures the CLI no slower).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)
# Unity builds: each target's files compiled in batches of 8, so the headers' templates (Eigen,
# Simbody, yaml-cpp, nlohmann/json) are parsed and instantiated once per batch, not per file: a
# whole build takes 0.58 of the time (docs/testing.md). -DCMAKE_UNITY_BUILD=OFF builds file by file.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()
# ... but the files whose time is Eigen's code generation, not parsing (20-28 s each at -O2, three
# minutes in one batch under the sanitizers): alone, they compile beside the batches.
set_source_files_properties(src/control/lqr.cpp src/control/output_feedback.cpp src/control/zmp_pendulum.cpp
  src/control/preview_control.cpp src/design/mimo_design.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# make test-sanitize: hydroleg_core, the CLI and the tests under AddressSanitizer and
# UndefinedBehaviorSanitizer, in their own build folder (Simbody itself is not instrumented).
option(HYDROLEG_SANITIZE "build with -fsanitize=address,undefined" OFF)

# Link-time optimisation (GCC; `make build LTO=1`, docs/performance.md): hydroleg's objects,
# like the Simbody that HYDROLEG_LTO=1 build-simbody.sh builds, carry GCC's intermediate code
# beside their machine code, and the CLI and the Python module are linked through it, inlining
# across hydroleg and Simbody: 10-11 % fewer instructions for the three benchmark trials, every
# trial byte-identical (the same IEEE operations in the same order). The tests link the machine
# code, so a change relinks them in seconds; the CLI's link takes about a minute. Off by default:
# that Simbody takes 25 minutes to build instead of 14.
option(HYDROLEG_LTO "link the CLI and the Python module with link-time optimisation" OFF)
# GCC's linker plugin optimises fat objects at link time even without -flto, so the tests' and
# the MuJoCo peer's links say -fno-lto and take their machine code: the tests relink in 7 s, not 50.
set(HYDROLEG_LTO_LINK "")
set(HYDROLEG_LTO_COMPILE "")
set(HYDROLEG_NO_LTO_LINK "")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(HYDROLEG_NO_LTO_LINK -fno-lto)
  if(HYDROLEG_LTO AND NOT HYDROLEG_SANITIZE)
    set(HYDROLEG_LTO_COMPILE -flto=auto -ffat-lto-objects)  # hydroleg_control, hydroleg_core, the CLI, the module
    # -Wno-odr: the link sees Simbody's bundled IPOPT declare LAPACK's routines with other types
    # than Simbody's own header, and two IPOPT classes of the same name; hydroleg never calls
    # Simbody's optimizers
    set(HYDROLEG_LTO_LINK -flto=auto -Wno-odr)
  endif()
endif()
if(HYDROLEG_SANITIZE)
  # -O1, as AddressSanitizer's own docs advise (after the Release -O2, so it wins): the build took
  # 479 s instead of 652 s on 2 cores, its suite 263 s instead of about 250 (docs/testing.md)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

# make fuzz: hydroleg_core instrumented for libFuzzer (clang only) with ASan + UBSan, and the
# loader fuzzers of fuzz/ — nothing else is built in that folder.
option(HYDROLEG_FUZZ "build the libFuzzer harnesses of fuzz/ (CMAKE_CXX_COMPILER=clang++)" OFF)
if(HYDROLEG_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HYDROLEG_FUZZ needs clang++ (libFuzzer): cmake -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g
    -fsanitize-ignorelist=${CMAKE_SOURCE_DIR}/scripts/ubsan-ignorelist.txt)  # Simbody's headers: the file says why
  add_link_options(-fsanitize=address,undefined)
endif()

if(HYDROLEG_SYSTEM_SIMBODY)
  find_package(Simbody REQUIRED)
else()
  unset(Simbody_DIR CACHE)  # never a Simbody found by an earlier configure elsewhere
  find_package(Simbody REQUIRED PATHS "${HYDROLEG_SIMBODY_PREFIX}" NO_DEFAULT_PATH)
  set(Simbody_LIBRARIES ${Simbody_STATIC_LIBRARIES})  # build-simbody.sh builds only these
  add_compile_definitions(NDEBUG)
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# output.format: hdf5 (Debian: libhdf5-dev): its header at build time, the library opened on first
# use (src/io/hdf5_file.cpp), by the real path of the one pkg-config names
pkg_check_modules(HDF5 REQUIRED hdf5)
find_library(HYDROLEG_HDF5_SO NAMES hdf5 hdf5_serial HINTS ${HDF5_LIBRARY_DIRS} REQUIRED)
get_filename_component(HYDROLEG_HDF5_SO_REAL "${HYDROLEG_HDF5_SO}" REALPATH)
pkg_check_modules(ZLIB REQUIRED IMPORTED_TARGET zlib)  # its chunks deflated (Debian: zlib1g-dev)
find_package(PNG REQUIRED)

# Two libraries hold everything but the CLI, so tests link the same code the CLI runs. One line
# per subsystem, in dependency order: a folder includes only from the folders above it
# (tests/test_layout.cpp checks this; README "Layout" says what each holds).
#
# hydroleg_control is everything below sim/: the math, the models, the sensors and the control
# stack (stack/control_stack.h) that a robot would run. It is compiled without Simbody's headers
# on its include path, so a Simbody include anywhere in it fails the build.
add_library(hydroleg_control STATIC
  src/util/interrupt.cpp
  src/io/background_rows.cpp src/io/csv_table.cpp src/io/csv_writer.cpp src/io/external_tool.cpp src/io/file_write.cpp src/io/number_format.cpp src/io/output_lock.cpp src/io/yaml_check.cpp src/io/yaml_override.cpp
  src/actuation/hydraulic_actuator.cpp src/actuation/joint_stop.cpp
  src/sensors/sensor_models.cpp src/sensors/sensor_settings.cpp src/sensors/sensor_suite.cpp
  src/contact/contact_laws.cpp src/contact/hunt_crossley.cpp src/contact/kelvin_voigt.cpp src/contact/ground_contact.cpp src/contact/sole_pad.cpp src/contact/terrain.cpp src/contact/terrain_settings.cpp src/contact/zmp.cpp
  src/disturbance/disturbance_settings.cpp src/disturbance/push.cpp src/disturbance/sensor_fault.cpp src/disturbance/valve_fault.cpp
  src/model/control_config.cpp src/model/gain_table.cpp src/model/plant_scaling.cpp src/model/robot_model.cpp src/model/tree_kinematics.cpp src/model/tree_dynamics.cpp src/model/tree_joints.cpp
  src/control/controller_registry.cpp src/control/controller_settings.cpp src/control/eq5_controller.cpp src/control/mimo_lqr_controller.cpp src/control/gain_scheduler.cpp src/control/joint_controller.cpp src/control/local_joint_loop.cpp src/control/delay_predictor.cpp src/control/lqr.cpp src/control/output_feedback.cpp src/control/pid_controller.cpp src/control/preview_control.cpp src/control/qp_solver.cpp src/control/walking_stabilizer.cpp src/control/zmp_pendulum.cpp
  src/motion/adaptive_walking.cpp src/motion/ground_walking.cpp src/motion/leg_ik.cpp src/motion/swing_path.cpp src/motion/walk_plan.cpp src/motion/step_adjustment.cpp src/motion/lateral_push_bound.cpp src/motion/motion.cpp src/motion/motion_registry.cpp src/motion/motion_settings.cpp src/motion/walking_pattern.cpp src/motion/zmp_motion.cpp
  src/estimation/base_estimator.cpp
  src/stack/believed_state.cpp src/stack/control_stack.cpp src/stack/tree_nominal_dynamics.cpp
)
target_include_directories(hydroleg_control PUBLIC include)
target_link_libraries(hydroleg_control PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json PkgConfig::URDFDOM
  Threads::Threads)
target_compile_options(hydroleg_control PRIVATE -Wall -Wextra ${HYDROLEG_LTO_COMPILE})
# Precompiled headers: parsing Eigen, yaml-cpp, nlohmann/json and Simbody, done once per target
# (summary.cpp alone 8.7 → 6.8 s; docs/testing.md, "How long CI takes"). Each file still
# includes what it uses.
set(HYDROLEG_PCH <algorithm> <functional> <map> <memory> <string> <vector>
    <Eigen/Dense> <yaml-cpp/yaml.h> <nlohmann/json.hpp>)
target_precompile_headers(hydroleg_control PRIVATE ${HYDROLEG_PCH})

# hydroleg_core: the plant in Simbody (sim/) and all that runs, records, analyses and shows it.
add_library(hydroleg_core STATIC
  src/io/hdf5_file.cpp src/io/run_files.cpp
  src/sim/actuator_force.cpp src/sim/contact_force.cpp src/sim/controller_handler.cpp src/sim/humanoid.cpp src/sim/linearize.cpp src/sim/motion_factory.cpp src/sim/push_force.cpp src/sim/scenario.cpp src/sim/simbody_dynamics.cpp
  src/design/controller_factory.cpp src/design/mimo_design.cpp
  src/render/frame_recorder.cpp src/render/replay_recorder.cpp src/render/image.cpp src/render/offscreen_renderer.cpp src/render/robot_scene.cpp src/render/scene.cpp
  src/run/heun_stepper.cpp src/run/run_observers.cpp src/run/simulation.cpp src/run/smoothness.cpp src/run/summary.cpp src/run/trajectory_columns.cpp src/run/walking_metrics.cpp
  src/analysis/bode.cpp src/analysis/frequency_response.cpp src/analysis/joint_report.cpp src/analysis/monte_carlo.cpp src/analysis/push_recovery.cpp src/analysis/ringdown.cpp src/analysis/servo_analysis.cpp src/analysis/sweep.cpp src/analysis/sweep_plan.cpp src/analysis/tune.cpp src/analysis/zmp_identify.cpp
  src/plot/gnuplot.cpp src/plot/plot.cpp src/plot/sweep_plot.cpp
  src/view/replay_page.cpp src/view/sweep_index.cpp
)
target_include_directories(hydroleg_core PUBLIC include ${Simbody_INCLUDE_DIR})
target_link_libraries(hydroleg_core PUBLIC hydroleg_control ${Simbody_LIBRARIES} PkgConfig::ZLIB Eigen3::Eigen
  yaml-cpp nlohmann_json::nlohmann_json PkgConfig::URDFDOM PNG::PNG Threads::Threads ${CMAKE_DL_LIBS})
# OSMesa's headers only: the renderer opens libOSMesa (and the LLVM it links) on first use, so
# a run without frames does not pay ~60 ms of library start-up (src/render/offscreen_renderer.cpp).
target_include_directories(hydroleg_core PRIVATE ${OSMESA_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
set_source_files_properties(src/io/hdf5_file.cpp PROPERTIES
  COMPILE_DEFINITIONS "HYDROLEG_HDF5_LIBRARY=\"${HYDROLEG_HDF5_SO_REAL}\"")
target_compile_options(hydroleg_core PRIVATE -Wall -Wextra ${HYDROLEG_LTO_COMPILE})
target_precompile_headers(hydroleg_core PRIVATE ${HYDROLEG_PCH} <Simbody.h>)

if(HYDROLEG_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

# `pip install .` (setup.py, scikit-build): the Python module only, installed into the package
if(SKBUILD)
  set(HYDROLEG_PYTHON ON)
endif()

if(NOT SKBUILD)
# The command line: main.cpp dispatches to one file per subcommand (src/cli/commands.h).
add_executable(hydroleg
  src/cli/bode.cpp src/cli/linearize.cpp src/cli/main.cpp src/cli/plot.cpp src/cli/push_recovery.cpp src/cli/report.cpp src/cli/run.cpp src/cli/sweep.cpp src/cli/tune.cpp src/cli/view.cpp src/cli/zmp_identify.cpp)
target_link_libraries(hydroleg PRIVATE hydroleg_core)
target_precompile_headers(hydroleg PRIVATE ${HYDROLEG_PCH} <Simbody.h> <CLI/CLI.hpp>)
target_compile_definitions(hydroleg PRIVATE HYDROLEG_VERSION="${PROJECT_VERSION}")
target_compile_options(hydroleg PRIVATE ${HYDROLEG_LTO_COMPILE})
target_link_options(hydroleg PRIVATE ${HYDROLEG_LTO_LINK})

# make bench's MuJoCo peer (bench/mujoco_peer.cpp): the same robot from our model files in
# Debian's libmujoco-dev, built only where that is installed (install-deps.sh bench).
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  add_executable(hydroleg_mujoco_peer bench/mujoco_peer.cpp)
  target_include_directories(hydroleg_mujoco_peer PRIVATE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(hydroleg_mujoco_peer PRIVATE hydroleg_core ${MUJOCO_LIBRARY})
  target_link_options(hydroleg_mujoco_peer PRIVATE ${HYDROLEG_NO_LTO_LINK})
endif()

enable_testing()
add_subdirectory(tests)
endif()

# make python: the Python module hydroleg (pybind11 and Debian's python3), built in its own folder
# against a position-independent Simbody (PIC=1 scripts/build-simbody.sh), since a module is a
# shared object; the package lands in build/python/hydroleg/ (docs/python.md).
option(HYDROLEG_PYTHON "build the Python module (make python)" OFF)
if(HYDROLEG_PYTHON)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG REQUIRED)
  if(SKBUILD)  # pip's build folder, not make python's build/python
    set(HYDROLEG_PYTHON_OUT "${CMAKE_BINARY_DIR}/package" CACHE PATH "where the hydroleg package is written")
  else()
    set(HYDROLEG_PYTHON_OUT "${CMAKE_SOURCE_DIR}/build/python" CACHE PATH "where the hydroleg package is written")
  endif()
  pybind11_add_module(hydroleg_python MODULE python/module.cpp)
  set_target_properties(hydroleg_python PROPERTIES OUTPUT_NAME _hydroleg
                        LIBRARY_OUTPUT_DIRECTORY "${HYDROLEG_PYTHON_OUT}/hydroleg")
  target_link_libraries(hydroleg_python PRIVATE hydroleg_core)
  target_link_options(hydroleg_python PRIVATE -Wl,--exclude-libs,ALL)  # export only the module's init
  target_compile_options(hydroleg_python PRIVATE ${HYDROLEG_LTO_COMPILE})
  target_link_options(hydroleg_python PRIVATE ${HYDROLEG_LTO_LINK})
  set(HYDROLEG_SOURCE_DIR "${CMAKE_SOURCE_DIR}")
  configure_file(python/hydroleg/_paths.py.in "${HYDROLEG_PYTHON_OUT}/hydroleg/_paths.py" @ONLY)
  foreach(f __init__.py __init__.pyi py.typed controllers.py env.py)
    configure_file(python/hydroleg/${f} "${HYDROLEG_PYTHON_OUT}/hydroleg/${f}" COPYONLY)
  endforeach()
  if(SKBUILD)  # scikit-build lays the module and the source tree's path beside python/hydroleg/'s files
    install(TARGETS hydroleg_python LIBRARY DESTINATION hydroleg)
    install(FILES "${HYDROLEG_PYTHON_OUT}/hydroleg/_paths.py" DESTINATION hydroleg)
  endif()
endif()
