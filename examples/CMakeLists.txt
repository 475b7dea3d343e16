add_executable(ictl_reproduce reproduce.cpp)
target_link_libraries(ictl_reproduce PRIVATE ictl::ictl ictl_warnings)

add_executable(ictl_user_loop user_loop.cpp)
target_link_libraries(ictl_user_loop PRIVATE ictl::ictl ictl_warnings)

# Paper scenarios on MuJoCo, when Debian's libmujoco-dev (with libqhull-dev) is installed.
# Left out of sanitizer builds: no test runs it, and the suite there is about the tests.
if(TARGET ictl_mujoco AND NOT ICTL_SANITIZE)
  add_executable(ictl_reproduce_mujoco reproduce_mujoco.cpp)
  target_link_libraries(ictl_reproduce_mujoco PRIVATE ictl::mujoco ictl_warnings)
  target_compile_definitions(ictl_reproduce_mujoco PRIVATE ICTL_MJCF_DIR="${PROJECT_SOURCE_DIR}/models/mjcf")
else()
  message(STATUS "ictl: MuJoCo not found, ictl_reproduce_mujoco skipped (apt-get install libmujoco-dev libqhull-dev)")
endif()

# The worked example of docs/bring_your_own_robot.md; run as a test so the tutorial cannot rot.
add_executable(ictl_bring_your_own_robot bring_your_own_robot.cpp)
target_link_libraries(ictl_bring_your_own_robot PRIVATE ictl::ictl ictl_warnings)
add_executable(ictl_bring_your_own_arm bring_your_own_arm.cpp)
target_link_libraries(ictl_bring_your_own_arm PRIVATE ictl::ictl ictl_warnings)
if(ICTL_BUILD_TESTS)
  add_test(NAME bring_your_own_robot COMMAND ictl_bring_your_own_robot)
  add_test(NAME bring_your_own_arm COMMAND ictl_bring_your_own_arm)
  add_test(NAME user_loop COMMAND ictl_user_loop)
  add_test(NAME diverging_run_fails_cleanly
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:ictl_reproduce>
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/diverging_run
                   -P ${PROJECT_SOURCE_DIR}/tests/cli/diverging_run.cmake)
endif()

# Both laws on an arm given by its URDF, in the simulator and on MuJoCo (ictl::urdf, ictl::mujoco).
if(TARGET ictl_urdf AND TARGET ictl_mujoco AND NOT ICTL_SANITIZE)
  add_executable(ictl_urdf_arm urdf_arm.cpp)
  target_link_libraries(ictl_urdf_arm PRIVATE ictl::urdf ictl::mujoco ictl_warnings)
  target_compile_definitions(ictl_urdf_arm PRIVATE ICTL_URDF_DIR="${PROJECT_SOURCE_DIR}/models/urdf"
                             ICTL_MJCF_DIR="${PROJECT_SOURCE_DIR}/models/mjcf")
  if(ICTL_BUILD_TESTS)
    add_test(NAME urdf_arm COMMAND ictl_urdf_arm)
  endif()
endif()

# The Franka Panda scenarios (URDF through ictl::urdf; on MuJoCo too when it is there). Left out of
# sanitizer builds like ictl_reproduce_mujoco: its claims are tested in tests/test_panda_scenarios.
if(TARGET ictl_urdf AND NOT ICTL_SANITIZE)
  add_executable(ictl_reproduce_panda reproduce_panda.cpp)
  target_link_libraries(ictl_reproduce_panda PRIVATE ictl::urdf ictl_warnings)
  target_compile_definitions(ictl_reproduce_panda PRIVATE
                             ICTL_URDF_DIR="${PROJECT_SOURCE_DIR}/models/urdf"
                             ICTL_MJCF_DIR="${PROJECT_SOURCE_DIR}/models/mjcf")
  if(TARGET ictl_mujoco)
    target_link_libraries(ictl_reproduce_panda PRIVATE ictl::mujoco)
    target_compile_definitions(ictl_reproduce_panda PRIVATE ICTL_HAVE_MUJOCO)
  endif()
endif()

# The comparison of controllers (docs/comparison.md): the baselines and both laws on the Panda's
# scenes behind the robot interface, on the library's plant and on MuJoCo; run by reproduce.sh.
if(TARGET ictl_urdf AND NOT ICTL_SANITIZE)
  find_package(Threads REQUIRED)
  add_executable(ictl_arena arena.cpp)
  target_link_libraries(ictl_arena PRIVATE ictl::urdf ictl_warnings Threads::Threads)
  target_compile_definitions(ictl_arena PRIVATE ICTL_URDF_DIR="${PROJECT_SOURCE_DIR}/models/urdf"
                             ICTL_MJCF_DIR="${PROJECT_SOURCE_DIR}/models/mjcf")
  if(TARGET ictl_mujoco)
    target_link_libraries(ictl_arena PRIVATE ictl::mujoco)
    target_compile_definitions(ictl_arena PRIVATE ICTL_HAVE_MUJOCO)
  endif()
endif()
