# Installs the library from ICTL_BUILD into a fresh prefix, then configures, builds and runs the
# consumer project against it. Fails on any step.
set(work "${ICTL_BUILD}/install_test")
file(REMOVE_RECURSE "${work}")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed: ${ARGN}\n${out}\n${err}")
  endif()
  message("${out}")
endfunction()
run(${CMAKE_COMMAND} --install "${ICTL_BUILD}" --prefix "${work}/prefix")
if(NOT EXISTS "${work}/prefix/include/ictl/ictl.hpp")
  message(FATAL_ERROR "headers not installed")
endif()
run(${CMAKE_COMMAND} -S "${ICTL_SOURCE}/tests/install/consumer" -B "${work}/consumer"
    -DCMAKE_PREFIX_PATH=${work}/prefix -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build "${work}/consumer")
run("${work}/consumer/app")
