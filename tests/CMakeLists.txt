find_package(GTest REQUIRED)
include(GoogleTest)

function(ictl_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ictl::ictl ictl_warnings GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
