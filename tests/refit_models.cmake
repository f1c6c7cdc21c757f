# Refits the models from motion/mocap/cmu into a scratch folder and compares them byte for byte with
# motion/models/*.json. After an intended change: hashire fit motion/mocap/cmu -o motion/models
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND ${HASHIRE} fit ${SOURCE_DIR}/motion/mocap/cmu -o ${WORK} -q RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "hashire fit failed (${code}): ${err}")
endif()
foreach(name running_sine.json running_fourier.json jumping.json report/rmse.md)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/${name}" "${SOURCE_DIR}/motion/models/${name}" RESULT_VARIABLE differ)
  if(differ)
    message(SEND_ERROR "${name} differs from the committed one: refit with `hashire fit motion/mocap/cmu -o motion/models` and review")
  endif()
endforeach()
