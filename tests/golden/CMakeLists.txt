# Golden images: one frame per command family plus a motion-blurred one, and two races, rendered small.
# Regenerate after an intended change: scripts/regenerate-goldens.sh (then look at every image).
option(HASHIRE_REGENERATE_GOLDENS "golden tests overwrite tests/golden/*.png instead of comparing" OFF)
set(scenes ${PROJECT_SOURCE_DIR}/scenes)
#   name            script                            frame  shutter
set(cases
    "run_stride     commands/run.txt                  36     0"
    "turn_right     commands/turn_right.txt           54     0"
    "jump_flight    commands/jump.txt                 34     0"
    "stop_standing  commands/stop.txt                 125    0"
    "accelerate     commands/accelerate.txt           130    0"
    "run_blurred    commands/run.txt                  36     180"
    "demo_jump      demo.txt                          130    180"
    "race_lanes     races/three_lanes.txt             100    0"
    "race_follow    races/follow_the_leader.txt       72     180")
foreach(row IN LISTS cases)
  string(REGEX REPLACE " +" ";" fields "${row}")
  list(GET fields 0 name)
  list(GET fields 1 script)
  list(GET fields 2 frame)
  list(GET fields 3 shutter)
  add_test(NAME golden.${name}
           COMMAND ${CMAKE_COMMAND} -DHASHIRE=$<TARGET_FILE:hashire> -DIDIFF=${IDIFF} -DNAME=${name}
                   -DSCRIPT=${scenes}/${script} -DFRAME=${frame} -DSHUTTER=${shutter}
                   -DGOLDEN_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out
                   -DREGENERATE=${HASHIRE_REGENERATE_GOLDENS} -P ${CMAKE_CURRENT_SOURCE_DIR}/golden.cmake)
endforeach()
