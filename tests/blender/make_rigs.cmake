# CTest's setup of the rig zoo (fixture rigify_rigs): runs make_rigs.py in Blender into OUT_DIR.
#   cmake -DSCRIPT=make_rigs.py -DOUT_DIR=DIR -P make_rigs.cmake
# Blender is looked for when the test runs, as the C++ tests look for it: without it, says so
# and succeeds, and the tests that read the zoo skip with the same message.
find_program(BLENDER blender)
if(NOT BLENDER)
  message("Blender is not installed: the Rigify rigs are not made (apt-get install blender)")
  return()
endif()
file(REMOVE_RECURSE "${OUT_DIR}")
string(TIMESTAMP start "%s")
# PYTHONHASHSEED: Blender's FBX exporter makes its object ids with Python's hash() of names,
# salted per process unless the seed is fixed. With it, two runs differ only in the FBX's
# creation time stamp.
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env PYTHONHASHSEED=0
          ${BLENDER} -b --factory-startup --python-exit-code 1 -P ${SCRIPT} -- ${OUT_DIR}
  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
string(TIMESTAMP end "%s")
math(EXPR seconds "${end} - ${start}")
string(REGEX MATCHALL "make_rigs: [^\n]*" lines "${output}")
list(JOIN lines "\n" summary)
if(NOT result EQUAL 0 OR NOT output MATCHES "make_rigs: ok")
  message(FATAL_ERROR "make_rigs.py failed (exit ${result}) after ${seconds} s:\n${output}")
endif()
message("${summary}\nBlender made the rigs in ${OUT_DIR} in ${seconds} s")
