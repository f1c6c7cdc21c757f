# `hashire export SCRIPT --bvh` writes a BVH file (HIERARCHY first, one frame per rendered frame of
# the script), alone and together with --geometry. What is in it is tested in
# tests/motion/bvh_export_test.cpp; this checks the command writes it.
# -DHASHIRE=exe -DSCRIPT=scenes/demo.txt -DWORK=dir
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND ${HASHIRE} export ${SCRIPT} --bvh ${WORK}/demo.bvh RESULT_VARIABLE a ERROR_VARIABLE err_a)
execute_process(COMMAND ${HASHIRE} export ${SCRIPT} --geometry ${WORK}/t1.json --time 1 --bvh ${WORK}/both.bvh
                RESULT_VARIABLE b ERROR_VARIABLE err_b)
if(NOT a EQUAL 0 OR NOT b EQUAL 0)
  message(FATAL_ERROR "export failed (${a}, ${b}): ${err_a}${err_b}")
endif()
foreach(f demo.bvh both.bvh t1.json)
  if(NOT EXISTS "${WORK}/${f}")
    message(FATAL_ERROR "export did not write ${f}")
  endif()
endforeach()
file(READ "${WORK}/demo.bvh" text)
string(FIND "${text}" "HIERARCHY\nROOT Hips\n" at)
if(NOT at EQUAL 0)
  string(SUBSTRING "${text}" 0 80 start)
  message(FATAL_ERROR "demo.bvh does not start with HIERARCHY and the root:\n${start}")
endif()
# demo.txt: 24 fps, and the script ends at 13.5 s (the last command, 停止 at 10.5 s, + 3 s): 325 frames.
string(FIND "${text}" "\nMOTION\nFrames: 325\nFrame Time: 0.041666666666666664\n" motion)
if(motion LESS 0)
  message(FATAL_ERROR "demo.bvh has not the MOTION header of 325 frames at 24 fps")
endif()
file(READ "${WORK}/both.bvh" both)
if(NOT both STREQUAL text)
  message(FATAL_ERROR "--bvh writes a different file when --geometry is given too")
endif()
