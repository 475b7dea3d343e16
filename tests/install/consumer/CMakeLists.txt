# A project of a user's: finds the installed library by its package config.
cmake_minimum_required(VERSION 3.16)
project(ictl_consumer LANGUAGES CXX)
find_package(ictl 0.1 CONFIG REQUIRED)
add_executable(app main.cpp)
target_link_libraries(app PRIVATE ictl::ictl)
# The package says where the installed models are.
target_compile_definitions(app PRIVATE ICTL_MJCF_DIR="${ictl_MJCF_DIR}")
