# The Python module `ictl`: the C++ extension _ictl (pybind11) and the pure-Python package around
# it (sweeps, the ictl-sweep command), assembled under <build>/python so the tests run against the
# build tree, and installed into the interpreter's site-packages by `cmake --install`.
pybind11_add_module(_ictl MODULE NO_EXTRAS
  src/module.cpp src/models.cpp src/controllers.cpp src/arm.cpp src/arm_pose.cpp
  src/scenarios_impedance.cpp
  src/scenarios_stiffness.cpp src/panda.cpp src/arena.cpp)
target_link_libraries(_ictl PRIVATE ictl ictl_warnings)
target_compile_definitions(_ictl PRIVATE ICTL_VERSION_INFO="${PROJECT_VERSION}")
if(TARGET ictl_urdf)
  target_link_libraries(_ictl PRIVATE ictl_urdf)
  target_compile_definitions(_ictl PRIVATE ICTL_HAVE_URDF)
endif()
if(TARGET ictl_mujoco)
  target_sources(_ictl PRIVATE src/mujoco.cpp)
  target_link_libraries(_ictl PRIVATE ictl_mujoco)
  target_compile_definitions(_ictl PRIVATE ICTL_HAVE_MUJOCO)
endif()

set(_pkg "${CMAKE_CURRENT_BINARY_DIR}/ictl")
set_target_properties(_ictl PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${_pkg}")
file(GLOB _ictl_py CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ictl/*.py")
# The package's Python files next to the extension.
set(_copies)
foreach(f IN LISTS _ictl_py)
  get_filename_component(n "${f}" NAME)
  add_custom_command(OUTPUT "${_pkg}/${n}" COMMAND ${CMAKE_COMMAND} -E copy "${f}" "${_pkg}/${n}"
                     DEPENDS "${f}" VERBATIM)
  list(APPEND _copies "${_pkg}/${n}")
endforeach()
# Where `cmake --install` puts the package: relative to the prefix, where the interpreter looks
# for a prefix's packages (lib/python3.X/dist-packages on Debian: /usr/local is on its path).
get_filename_component(_site_kind "${Python3_SITEARCH}" NAME)  # dist-packages or site-packages
set(ICTL_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${_site_kind}" CACHE PATH
    "Where `cmake --install` puts the Python package ictl (relative: under the prefix)")
# The package finds the robot models relative to itself: the source tree from the build tree,
# <prefix>/share/ictl from an install.
set(ICTL_PY_MODEL_DIR "${PROJECT_SOURCE_DIR}/models")
configure_file(paths.py.in "${_pkg}/_paths.py" @ONLY)
if(IS_ABSOLUTE "${ICTL_PYTHON_INSTALL_DIR}")
  set(ICTL_PY_MODEL_DIR "${CMAKE_INSTALL_PREFIX}/${ICTL_MODEL_DIR}")
else()
  file(RELATIVE_PATH ICTL_PY_MODEL_DIR "/prefix/${ICTL_PYTHON_INSTALL_DIR}/ictl"
       "/prefix/${ICTL_MODEL_DIR}")
endif()
configure_file(paths.py.in "${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py" @ONLY)
add_custom_target(ictl_python ALL DEPENDS ${_copies} _ictl)

install(TARGETS _ictl LIBRARY DESTINATION "${ICTL_PYTHON_INSTALL_DIR}/ictl" COMPONENT python)
install(FILES ${_ictl_py} "${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py"
        DESTINATION "${ICTL_PYTHON_INSTALL_DIR}/ictl" COMPONENT python)
configure_file(ictl-sweep.in "${CMAKE_CURRENT_BINARY_DIR}/ictl-sweep" @ONLY)
install(PROGRAMS "${CMAKE_CURRENT_BINARY_DIR}/ictl-sweep" DESTINATION ${CMAKE_INSTALL_BINDIR}
        COMPONENT python)

if(ICTL_BUILD_TESTS)
  add_test(NAME python_tests
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  set(_env "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" "PYTHONDONTWRITEBYTECODE=1")
  if(TARGET ictl_reproduce)
    list(APPEND _env "ICTL_REPRODUCE=$<TARGET_FILE:ictl_reproduce>")
  endif()
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 900)
endif()
