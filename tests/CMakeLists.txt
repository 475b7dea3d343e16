find_package(GTest REQUIRED)
include(GoogleTest)

# Counts every heap allocation of the process; for the real-time safety tests and the benchmarks.
add_library(ictl_allocation_counter STATIC support/allocation_counter.cpp)
target_include_directories(ictl_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ictl_allocation_counter PUBLIC Eigen3::Eigen PRIVATE ictl_warnings)
if(ICTL_SANITIZE)
  # The sanitizers own malloc: count the C++ operators only (see allocation_counter.cpp).
  target_compile_definitions(ictl_allocation_counter PUBLIC ICTL_COUNT_NEW_ONLY)
endif()

function(ictl_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ictl::ictl ictl_warnings GTest::gtest_main)
  if(ICTL_SANITIZE)
    target_compile_definitions(${name} PRIVATE ICTL_UNDER_SANITIZER)  # support/run_length.hpp
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

ictl_test(test_linalg)
ictl_test(test_two_link_arm)
ictl_test(test_adaptive_impedance)
ictl_test(test_lyapunov)
ictl_test(test_rk4)
ictl_test(test_environment)
ictl_test(test_forward_dynamics)
ictl_test(test_impedance_scenarios)

if(TARGET ictl_reproduce)
  ictl_test(test_output_contract)
  target_compile_definitions(test_output_contract PRIVATE ICTL_REPRODUCE_EXE="$<TARGET_FILE:ictl_reproduce>"
                             ICTL_REPRODUCE_SOURCE="${PROJECT_SOURCE_DIR}/examples/reproduce.cpp")
  add_dependencies(test_output_contract ictl_reproduce)
endif()

# Packaging, not memory: left out of the sanitizer build.
if(NOT ICTL_SANITIZE)
  add_test(NAME install_and_consume
           COMMAND ${CMAKE_COMMAND} -DICTL_BUILD=${CMAKE_BINARY_DIR} -DICTL_SOURCE=${PROJECT_SOURCE_DIR}
                   -DICTL_VERSION=${PROJECT_VERSION} -DICTL_TOOLS=${ICTL_BUILD_TOOLS}
                   "-DICTL_PYTHON=$<$<BOOL:${ICTL_HAVE_PYTHON}>:${Python3_EXECUTABLE}>"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run.cmake)
endif()
ictl_test(test_saturation)
ictl_test(test_stiffness_models)
ictl_test(test_saturating_stiffness)
ictl_test(test_stiffness_scenarios)

ictl_test(test_no_allocation)
target_link_libraries(test_no_allocation PRIVATE ictl_allocation_counter)
ictl_test(test_fixed_period)
ictl_test(test_real_time_inputs)

# Agreement with Orocos KDL, when Debian's liborocos-kdl-dev is installed.
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  ictl_test(test_kdl)
  target_include_directories(test_kdl PRIVATE ${PROJECT_SOURCE_DIR}/bench ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(test_kdl PRIVATE ${orocos_kdl_LIBRARIES})
else()
  message(STATUS "ictl: Orocos KDL not found, test_kdl skipped (apt-get install liborocos-kdl-dev)")
endif()

# MuJoCo models and runs against the closed forms and the built-in plant (ictl::mujoco).
if(TARGET ictl_mujoco)
  ictl_test(test_mujoco)
  target_include_directories(test_mujoco PRIVATE ${PROJECT_SOURCE_DIR}/bench)
  target_link_libraries(test_mujoco PRIVATE ictl::mujoco)
  target_compile_definitions(test_mujoco PRIVATE ICTL_MJCF_DIR="${PROJECT_SOURCE_DIR}/models/mjcf")
else()
  message(STATUS "ictl: MuJoCo not found, test_mujoco skipped (apt-get install libmujoco-dev libqhull-dev)")
endif()
ictl_test(test_reliability)
ictl_test(test_model_check)
ictl_test(test_measurement_model)
ictl_test(test_chain)
ictl_test(test_chain_scenarios)

# Chains from URDF (ictl::urdf), against Orocos KDL built from the same files when kdl_parser is
# there (Debian's libkdl-parser-dev).
if(TARGET ictl_urdf)
  ictl_test(test_redundant_stiffness)
  target_link_libraries(test_redundant_stiffness PRIVATE ictl::urdf)
  target_compile_definitions(test_redundant_stiffness PRIVATE ICTL_MODEL_DIR="${PROJECT_SOURCE_DIR}/models")
  ictl_test(test_redundant_impedance)
  target_link_libraries(test_redundant_impedance PRIVATE ictl::urdf)
  target_compile_definitions(test_redundant_impedance PRIVATE ICTL_MODEL_DIR="${PROJECT_SOURCE_DIR}/models")
  # The baselines, the robot interface and the comparison's scenes and metrics.
  ictl_test(test_baselines)
  target_link_libraries(test_baselines PRIVATE ictl::urdf ictl_allocation_counter)
  target_compile_definitions(test_baselines PRIVATE ICTL_MODEL_DIR="${PROJECT_SOURCE_DIR}/models")
  # The Panda scenarios' claims: whole runs of 6-30 s, left out of the sanitizer build (its code is
  # covered there by the redundant-arm and chain suites).
  if(NOT ICTL_SANITIZE)
    ictl_test(test_panda_scenarios)
    target_link_libraries(test_panda_scenarios PRIVATE ictl::urdf)
    target_compile_definitions(test_panda_scenarios PRIVATE ICTL_MODEL_DIR="${PROJECT_SOURCE_DIR}/models")
    if(TARGET ictl_mujoco)
      target_link_libraries(test_panda_scenarios PRIVATE ictl::mujoco)
      target_compile_definitions(test_panda_scenarios PRIVATE ICTL_HAVE_MUJOCO)
    endif()
  endif()
  ictl_test(test_chain_urdf)
  target_link_libraries(test_chain_urdf PRIVATE ictl::urdf)
  target_compile_definitions(test_chain_urdf PRIVATE ICTL_MODEL_DIR="${PROJECT_SOURCE_DIR}/models")
  # Debian's kdl_parser CMake package needs ROS 2's ament: the library and header are found directly.
  find_library(ICTL_KDL_PARSER_LIBRARY kdl_parser)
  find_path(ICTL_KDL_PARSER_INCLUDE kdl_parser/kdl_parser.hpp)
  if(ICTL_KDL_PARSER_LIBRARY AND ICTL_KDL_PARSER_INCLUDE AND orocos_kdl_FOUND)
    target_compile_definitions(test_chain_urdf PRIVATE ICTL_HAVE_KDL_PARSER)
    target_include_directories(test_chain_urdf PRIVATE ${ICTL_KDL_PARSER_INCLUDE} ${orocos_kdl_INCLUDE_DIRS})
    target_link_libraries(test_chain_urdf PRIVATE ${ICTL_KDL_PARSER_LIBRARY} ${orocos_kdl_LIBRARIES})
  else()
    message(STATUS "ictl: kdl_parser not found, the KDL comparison of test_chain_urdf is left out (apt-get install libkdl-parser-dev)")
  endif()
else()
  message(STATUS "ictl: urdfdom not found, test_chain_urdf skipped (apt-get install liburdfdom-dev)")
endif()

# Chains from MJCF (ictl::mujoco), against MuJoCo on the same files and the URDF loads.
if(TARGET ictl_mujoco)
  ictl_test(test_chain_mjcf)
  target_link_libraries(test_chain_mjcf PRIVATE ictl::mujoco)
  target_compile_definitions(test_chain_mjcf PRIVATE ICTL_MODEL_DIR="${PROJECT_SOURCE_DIR}/models")
  if(TARGET ictl_urdf)
    target_link_libraries(test_chain_mjcf PRIVATE ictl::urdf)
    target_compile_definitions(test_chain_mjcf PRIVATE ICTL_HAVE_URDF)
  endif()
endif()
