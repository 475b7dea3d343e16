add_executable(ictl_reproduce reproduce.cpp)
target_link_libraries(ictl_reproduce PRIVATE ictl::ictl ictl_warnings)
