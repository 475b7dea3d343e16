# A run that diverges (RK4 at h = 5 ms is unstable for [AI] Test 1, whose Gamma_d1 = 2000) must exit
# non-zero, say when and what diverged, and leave no CSV behind, complete-looking or partial.
# -DPROGRAM=<ictl_reproduce> -DOUT=<empty directory>
file(REMOVE_RECURSE "${OUT}")
execute_process(
  COMMAND "${PROGRAM}" --out "${OUT}" --step 0.005 --duration 1 impedance_t1_lissajous
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "a diverging run exited 0:\n${out}${err}")
endif()
if(NOT err MATCHES "diverged at t = [0-9.e-]+ s: [^ ]+ \\(component [0-9]+\\)")
  message(FATAL_ERROR "the error does not name the time and the variable:\n${err}")
endif()
file(GLOB left "${OUT}/*.csv" "${OUT}/*.part")
if(left)
  message(FATAL_ERROR "a failed run left files behind: ${left}")
endif()
message(STATUS "exit code ${rc}: ${err}")
