# The code is formatted by .clang-format: fails naming the first file that is not.
# -DSOURCE_DIR=... -DCLANG_FORMAT=clang-format-14
execute_process(COMMAND git ls-files "*.cpp" "*.h" "*.inl" WORKING_DIRECTORY "${SOURCE_DIR}" OUTPUT_VARIABLE files RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  # Not a git checkout (an unpacked tarball): every source file under the libraries and tests.
  file(GLOB_RECURSE files RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/base/*.h" "${SOURCE_DIR}/geometry/*.[ch]*" "${SOURCE_DIR}/motion/*.[ch]*"
       "${SOURCE_DIR}/renderer/*.[ch]*" "${SOURCE_DIR}/sequence/*.[ch]*" "${SOURCE_DIR}/tools/*.[ch]*" "${SOURCE_DIR}/tests/*.[ch]*")
else()
  string(REPLACE "\n" ";" files "${files}")
endif()
list(FILTER files EXCLUDE REGEX "^$")
# One process for every file (a process each took 13 s).
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${files} WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE differ
                OUTPUT_QUIET ERROR_VARIABLE report)
if(NOT differ EQUAL 0)
  string(REGEX MATCH "[^\n]*" first "${report}")
  message(FATAL_ERROR "not formatted by .clang-format (clang-format-14 -i FILE formats it); the first place: ${first}")
endif()
