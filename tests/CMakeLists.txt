find_package(GTest REQUIRED)
include(GoogleTest)

function(ictl_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ictl::ictl ictl_warnings GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

ictl_test(test_two_link_arm)
ictl_test(test_adaptive_impedance)
ictl_test(test_lyapunov)
ictl_test(test_rk4)
ictl_test(test_environment)
ictl_test(test_forward_dynamics)
ictl_test(test_impedance_scenarios)

if(TARGET ictl_reproduce)
  ictl_test(test_output_contract)
  target_compile_definitions(test_output_contract PRIVATE ICTL_REPRODUCE_EXE="$<TARGET_FILE:ictl_reproduce>")
  add_dependencies(test_output_contract ictl_reproduce)
endif()

add_test(NAME install_and_consume
         COMMAND ${CMAKE_COMMAND} -DICTL_BUILD=${CMAKE_BINARY_DIR} -DICTL_SOURCE=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run.cmake)
ictl_test(test_saturation)
ictl_test(test_stiffness_models)
ictl_test(test_saturating_stiffness)
ictl_test(test_stiffness_scenarios)
