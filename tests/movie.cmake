# render --movie: the PNG frames become an H.264 movie with the script's fps and every frame, odd
# sizes padded to even ones; without ffmpeg on PATH, one clear line, exit 2, and no frame traced.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/ok" "${WORK}/none")
set(args ${SCRIPT} --width 65 --height 37 --spp 2 --frames 0-9 -q)
execute_process(COMMAND ${HASHIRE} render ${args} -o "${WORK}/ok/f.####.png" --movie ${WORK}/ok/f.mp4 RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "render --movie failed (${code}): ${err}")
endif()
execute_process(COMMAND ${FFPROBE} -v error -count_frames -select_streams v:0
                        -show_entries stream=codec_name,width,height,r_frame_rate,nb_read_frames -of csv=p=0 ${WORK}/ok/f.mp4
                OUTPUT_VARIABLE probe OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT probe STREQUAL "h264,66,38,24/1,10")
  message(FATAL_ERROR "ffprobe says '${probe}', expected 'h264,66,38,24/1,10'")
endif()
file(GLOB leftovers ${WORK}/ok/.*)
if(leftovers)
  message(FATAL_ERROR "temporaries left: ${leftovers}")
endif()

# No ffmpeg: refused before any frame is traced.
execute_process(COMMAND ${CMAKE_COMMAND} -E env PATH=/nonexistent ${HASHIRE} render ${args} -o "${WORK}/none/f.####.png"
                        --movie ${WORK}/none/f.mp4 RESULT_VARIABLE code ERROR_VARIABLE err)
set(expected "hashire: error: --movie: ffmpeg is not installed (on Debian: apt install ffmpeg), or not on PATH\n")
if(NOT code EQUAL 2 OR NOT err STREQUAL expected)
  message(FATAL_ERROR "without ffmpeg: exit ${code}, stderr '${err}'")
endif()
file(GLOB written ${WORK}/none/*)
if(written)
  message(FATAL_ERROR "without ffmpeg, files were written: ${written}")
endif()
