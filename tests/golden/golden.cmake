# One golden-image case: render FRAME of SCRIPT at 160x90, then either compare it with the committed
# golden PNG (REGENERATE off) or replace the golden (REGENERATE on).
# Comparison (OIIO's idiff): a pixel fails when any channel differs by more than 2/255; the case
# fails when more than 0.5 % of pixels fail. On failure, OUT/NAME/ gets baseline.png, rendered.png
# and diff.png (absolute difference × 20).
set(out ${OUT}/${NAME})
file(REMOVE_RECURSE "${out}")
file(MAKE_DIRECTORY "${out}")
execute_process(COMMAND ${HASHIRE} render ${SCRIPT} -o "${out}/frame.####.png" --width 160 --height 90 --spp 16
                        --frames ${FRAME}-${FRAME} --shutter ${SHUTTER} -q RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "render failed: ${err}")
endif()
file(GLOB rendered "${out}/frame.*.png")
file(RENAME "${rendered}" "${out}/rendered.png")
set(golden ${GOLDEN_DIR}/${NAME}.png)
if(REGENERATE)
  file(COPY_FILE "${out}/rendered.png" "${golden}")
  message(STATUS "regenerated ${golden}: look at it before committing")
  return()
endif()
if(NOT EXISTS "${golden}")
  message(FATAL_ERROR "no golden ${golden}: run scripts/regenerate-goldens.sh and review the images")
endif()
execute_process(COMMAND ${IDIFF} -fail 0.008 -failpercent 0.5 -warn 0.004 -warnpercent 100 "${golden}" "${out}/rendered.png"
                RESULT_VARIABLE differ OUTPUT_VARIABLE report)
if(differ GREATER 1)  # idiff: 0 pass, 1 warning, 2 failure, >2 error
  file(COPY_FILE "${golden}" "${out}/baseline.png")
  execute_process(COMMAND ${IDIFF} -o "${out}/diff.png" -abs -scale 20 "${golden}" "${out}/rendered.png" OUTPUT_QUIET)
  message(FATAL_ERROR "${NAME} differs from its golden (see ${out}/):\n${report}")
endif()
