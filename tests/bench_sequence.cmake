# `hashire bench --sequence` runs end to end and reports sane numbers: one codec, a pair of passes
# writing every other frame (8 frames at the bench settings, about 17 s). Not a timing test: only
# that what it measures exists (the writer did work, the frames took time) and that the overhead is
# a ratio, not garbage.
# -DHASHIRE=exe -DSCRIPT=scenes/commands/stop.txt
execute_process(COMMAND ${HASHIRE} bench --sequence ${SCRIPT} --frames 0-3 --repeat 1 --json --exr-compression rle
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bench --sequence failed (${rc}): ${err}")
endif()
string(JSON variants LENGTH "${out}" writing)
if(NOT variants EQUAL 1)
  message(FATAL_ERROR "expected one result per codec, got ${variants}:\n${out}")
endif()
foreach(i 0)
  string(JSON codec GET "${out}" writing ${i} exr_compression)
  string(JSON cpu GET "${out}" writing ${i} median_writer_cpu_s)
  string(JSON overhead GET "${out}" writing ${i} median_overhead)
  string(JSON with GET "${out}" writing ${i} median_frame_with_files_s)
  string(JSON without GET "${out}" writing ${i} median_frame_without_files_s)
  string(JSON tracing GET "${out}" writing ${i} median_tracing_s)
  foreach(name cpu with without tracing)
    if(NOT "${${name}}" MATCHES "^[0-9]+\\.[0-9]+(e-?[0-9]+)?$" OR "${${name}}" MATCHES "^0\\.0+$")
      message(FATAL_ERROR "${codec}: ${name} is not a positive number: '${${name}}'\n${out}")
    endif()
  endforeach()
  if(NOT "${overhead}" MATCHES "^-?0\\.[0-9]+(e-?[0-9]+)?$")
    message(FATAL_ERROR "${codec}: the overhead '${overhead}' is not a ratio below 1 in magnitude\n${out}")
  endif()
endforeach()
if(NOT codec STREQUAL "rle")
  message(FATAL_ERROR "the codec asked for is not the one reported: ${codec}")
endif()
