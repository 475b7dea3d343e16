# Google Benchmark suite: the library against dynamic-size Eigen, Orocos KDL and MuJoCo peers, all in
# one binary. KDL and MuJoCo are optional: their benchmarks are left out when the package is absent.
add_executable(ictl_bench bench_ictl.cpp)
target_include_directories(ictl_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(ictl_bench PRIVATE ictl::ictl ictl_warnings benchmark::benchmark)
if(TARGET ictl_allocation_counter)
  target_link_libraries(ictl_bench PRIVATE ictl_allocation_counter)
else()
  target_sources(ictl_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp)
endif()

find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  target_compile_definitions(ictl_bench PRIVATE ICTL_BENCH_HAVE_KDL)
  target_include_directories(ictl_bench PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(ictl_bench PRIVATE ${orocos_kdl_LIBRARIES})
else()
  message(STATUS "ictl: Orocos KDL not found, its benchmarks are left out (apt-get install liborocos-kdl-dev)")
endif()

if(TARGET ictl_mujoco)
  target_compile_definitions(ictl_bench PRIVATE ICTL_BENCH_HAVE_MUJOCO)
  target_link_libraries(ictl_bench PRIVATE ictl::mujoco)
else()
  message(STATUS "ictl: MuJoCo not found, its benchmark is left out (apt-get install libmujoco-dev libqhull-dev)")
endif()

# The generic chain on the Panda (bench_chain.cpp), when the URDF component is there; KDL reads
# the same URDF through kdl_parser (found directly: its CMake package needs ROS 2's ament).
if(TARGET ictl_urdf)
  target_sources(ictl_bench PRIVATE bench_chain.cpp)
  target_compile_definitions(ictl_bench PRIVATE ICTL_BENCH_HAVE_CHAIN
                             ICTL_MODEL_DIR="${PROJECT_SOURCE_DIR}/models")
  target_link_libraries(ictl_bench PRIVATE ictl::urdf)
  find_library(ICTL_BENCH_KDL_PARSER kdl_parser)
  find_path(ICTL_BENCH_KDL_PARSER_INCLUDE kdl_parser/kdl_parser.hpp)
  if(ICTL_BENCH_KDL_PARSER AND ICTL_BENCH_KDL_PARSER_INCLUDE AND orocos_kdl_FOUND)
    target_compile_definitions(ictl_bench PRIVATE ICTL_BENCH_HAVE_KDL_PARSER)
    target_include_directories(ictl_bench PRIVATE ${ICTL_BENCH_KDL_PARSER_INCLUDE})
    target_link_libraries(ictl_bench PRIVATE ${ICTL_BENCH_KDL_PARSER})
  endif()
else()
  message(STATUS "ictl: urdfdom not found, the chain benchmarks are left out (apt-get install liburdfdom-dev)")
endif()
