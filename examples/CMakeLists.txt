add_executable(ictl_reproduce reproduce.cpp)
target_link_libraries(ictl_reproduce PRIVATE ictl::ictl ictl_warnings)

add_executable(ictl_user_loop user_loop.cpp)
target_link_libraries(ictl_user_loop PRIVATE ictl::ictl ictl_warnings)
