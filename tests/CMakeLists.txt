find_package(GTest REQUIRED)
find_program(IDIFF idiff REQUIRED)
include(GoogleTest)

# hashire_gtests(TARGET): one CTest test per case, so a failure names its case and ctest spreads
# them over the cores. In the sanitizer build a process took about a second to start (ASan maps
# its shadow memory; until issue 15, 260 shared libraries loaded too), which made start-up most of that suite's
# time; there each binary runs as two GoogleTest shards instead, whose output names the failure.
set(HASHIRE_SANITIZE_GTEST_SHARDS 2)
function(hashire_gtests target)
  if(HASHIRE_SANITIZE)
    math(EXPR last "${HASHIRE_SANITIZE_GTEST_SHARDS} - 1")
    foreach(shard RANGE ${last})
      add_test(NAME ${target}.shard${shard} COMMAND ${target})
      set_tests_properties(${target}.shard${shard} PROPERTIES
        ENVIRONMENT "GTEST_TOTAL_SHARDS=${HASHIRE_SANITIZE_GTEST_SHARDS};GTEST_SHARD_INDEX=${shard}")
    endforeach()
  else()
    gtest_discover_tests(${target})
  endif()
endfunction()

# Unit and analytic tests, one binary per library as in pbrt-v4.
add_executable(base_tests base/check_test.cpp base/json_document_test.cpp)
target_link_libraries(base_tests PRIVATE hashire_base GTest::gtest_main hashire_warnings)
hashire_gtests(base_tests)

add_executable(geometry_tests geometry/scene_json_test.cpp)
target_link_libraries(geometry_tests PRIVATE hashire_geometry GTest::gtest_main hashire_warnings)
target_compile_definitions(geometry_tests PRIVATE HASHIRE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hashire_gtests(geometry_tests)

add_executable(renderer_tests
  renderer/adaptive_sampling_test.cpp
  renderer/burn_in_test.cpp
  renderer/bare_trace_test.cpp
  renderer/camera_silhouette_test.cpp
  renderer/camera_test.cpp
  renderer/determinism_test.cpp
  renderer/embree_device_test.cpp
  renderer/end_caps_test.cpp
  renderer/exr_pixels_test.cpp
  renderer/furnace_test.cpp
  renderer/image_check_test.cpp
  renderer/image_output_test.cpp
  renderer/motion_blur_test.cpp
  renderer/packet_trace_test.cpp
  renderer/quality_benchmark_test.cpp
  renderer/sampler_test.cpp
  renderer/settings_test.cpp
  renderer/silhouette_test.cpp
  renderer/instanced_bodies_test.cpp
  renderer/traceable_scene_test.cpp)
target_link_libraries(renderer_tests PRIVATE hashire_renderer OpenImageIO::OpenImageIO GTest::gtest_main hashire_warnings)
target_compile_definitions(renderer_tests PRIVATE HASHIRE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hashire_gtests(renderer_tests)

# The architecture as a test: motion/ and geometry/ never see Embree or OIIO; renderer/ never sees motion/.
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering.cmake)
# The AVX2 packet kernel shares no code with the rest and fuses no multiply-add (renderer/packet/).
find_program(NM NAMES nm REQUIRED)
find_program(OBJDUMP NAMES objdump REQUIRED)
add_test(NAME packet_kernel_isa COMMAND ${CMAKE_COMMAND} "-DOBJECTS=$<TARGET_OBJECTS:hashire_renderer>" -DNM=${NM} -DOBJDUMP=${OBJDUMP}
                                        -P ${CMAKE_CURRENT_SOURCE_DIR}/packet_isa.cmake)
# Process start: hashire maps no OIIO until its first image (renderer/image_library.h).
add_test(NAME start_maps_no_oiio COMMAND ${CMAKE_COMMAND} -DHASHIRE=$<TARGET_FILE:hashire> -P ${CMAKE_CURRENT_SOURCE_DIR}/start_libraries.cmake)
# The code as .clang-format formats it.
find_program(CLANG_FORMAT NAMES clang-format-14 clang-format REQUIRED)
add_test(NAME format COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${CLANG_FORMAT} -P ${CMAKE_CURRENT_SOURCE_DIR}/format.cmake)

# tools/: the live server over real HTTP.
add_executable(tools_tests tools/live_server_test.cpp)
target_link_libraries(tools_tests PRIVATE hashire_cli GTest::gtest_main hashire_warnings)
hashire_gtests(tools_tests)

# The live page in a real browser (Debian's chromium, headless, through its DevTools protocol, with
# Debian's python3 and python3-websocket); skipped (77) without them.
find_program(DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(DEBIAN_PYTHON3)
  add_test(NAME live.browser COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/live/browser_test.py $<TARGET_FILE:hashire>
                                     ${CMAKE_CURRENT_BINARY_DIR}/live/browser)
  set_tests_properties(live.browser PROPERTIES SKIP_RETURN_CODE 77 LABELS browser TIMEOUT 180)
endif()

add_subdirectory(cli)
# Unit tests of sequence/: frame selection, frame claims, sequence limits, frame patterns and the
# resolved settings. The whole-program behaviour is tests/cli's; faults during a sequence below.
add_executable(sequence_tests
  sequence/contact_sheet_test.cpp
  sequence/frame_claim_test.cpp
  sequence/frame_pattern_test.cpp
  sequence/frame_scene_test.cpp
  sequence/race_film_test.cpp
  sequence/frame_selection_test.cpp
  sequence/live_session_test.cpp
  sequence/render_sequence_test.cpp
  sequence/resolved_settings_test.cpp
  sequence/sequence_limits_test.cpp)
target_link_libraries(sequence_tests PRIVATE hashire_sequence nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO GTest::gtest_main hashire_warnings)
hashire_gtests(sequence_tests)

add_executable(motion_tests
  motion/bvh_export_test.cpp
  motion/bvh_test.cpp
  motion/bvh_writer_test.cpp
  motion/euler_angles_test.cpp
  motion/body_test.cpp
  motion/capture_test.cpp
  motion/fit_round_trip_test.cpp
  motion/gait_metrics_test.cpp
  motion/leg_ik_test.cpp
  motion/model_files_test.cpp
  motion/natural_language_test.cpp
  motion/paper_commands_test.cpp
  motion/race_test.cpp
  motion/script_test.cpp
  motion/shared_series_test.cpp
  motion/timeline_resume_test.cpp
  motion/timeline_test.cpp)
target_link_libraries(motion_tests PRIVATE hashire_motion hashire_motion_fit GTest::gtest_main hashire_warnings)
target_compile_definitions(motion_tests PRIVATE HASHIRE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hashire_gtests(motion_tests)

# The committed models are exactly what `hashire fit` makes of the vendored clips.
add_test(NAME committed_models_are_reproducible
         COMMAND ${CMAKE_COMMAND} -DHASHIRE=$<TARGET_FILE:hashire> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/refit -P ${CMAKE_CURRENT_SOURCE_DIR}/refit_models.cmake)

add_test(NAME analyze_measures_captures_and_scripts
         COMMAND ${CMAKE_COMMAND} -DHASHIRE=$<TARGET_FILE:hashire> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/analyze -P ${CMAKE_CURRENT_SOURCE_DIR}/analyze.cmake)

add_test(NAME render_frame_ranges_are_bit_identical
         COMMAND ${CMAKE_COMMAND} -DHASHIRE=$<TARGET_FILE:hashire> -DSCRIPT=${PROJECT_SOURCE_DIR}/scenes/commands/stop.txt
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/chunks -P ${CMAKE_CURRENT_SOURCE_DIR}/render_chunks.cmake)

# Faults during a sequence (tests/sequence/*.sh): kill -9 and resume, SIGINT/SIGTERM, two workers
# sharing a folder, a disk filling up. Each compares, byte for byte, with one clean render of the
# whole sequence (the sequence.reference fixture).
set(sequence_reference ${CMAKE_CURRENT_BINARY_DIR}/sequence/reference)
add_test(NAME sequence.reference
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sequence/reference.sh $<TARGET_FILE:hashire> ${PROJECT_SOURCE_DIR} ${sequence_reference})
set_tests_properties(sequence.reference PROPERTIES FIXTURES_SETUP sequence_reference)
foreach(case kill_and_resume signals shared_folder_workers disk_full)
  add_test(NAME sequence.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sequence/${case}.sh $<TARGET_FILE:hashire> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/sequence/${case} ${sequence_reference})
  set_tests_properties(sequence.${case} PROPERTIES SKIP_RETURN_CODE 77 FIXTURES_REQUIRED sequence_reference)
endforeach()

add_test(NAME sweep_speeds_reports_and_matches_plain_renders
         COMMAND ${CMAKE_COMMAND} -DHASHIRE=$<TARGET_FILE:hashire> -DIDIFF=${IDIFF} -DSCRIPT=${PROJECT_SOURCE_DIR}/scenes/commands/run.txt
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/sweep -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep.cmake)

add_test(NAME sweep_race_is_the_race_script_of_its_values
         COMMAND ${CMAKE_COMMAND} -DHASHIRE=$<TARGET_FILE:hashire> -DIDIFF=${IDIFF} -DSCRIPT=${PROJECT_SOURCE_DIR}/scenes/commands/run.txt
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/sweep_race -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_race.cmake)

find_program(FFPROBE ffprobe REQUIRED)  # ffmpeg, from scripts/install-deps.sh
add_test(NAME render_movie_encodes_every_frame
         COMMAND ${CMAKE_COMMAND} -DHASHIRE=$<TARGET_FILE:hashire> -DFFPROBE=${FFPROBE} -DSCRIPT=${PROJECT_SOURCE_DIR}/scenes/commands/stop.txt
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/movie -P ${CMAKE_CURRENT_SOURCE_DIR}/movie.cmake)
find_program(OIIOTOOL oiiotool REQUIRED)
find_program(IINFO_TOOL iinfo REQUIRED)
add_test(NAME render_burn_in_stays_in_its_band
         COMMAND ${CMAKE_COMMAND} -DHASHIRE=$<TARGET_FILE:hashire> -DIDIFF=${IDIFF} -DOIIOTOOL=${OIIOTOOL} -DIINFO=${IINFO_TOOL}
                 -DSCRIPT=${PROJECT_SOURCE_DIR}/scenes/commands/turn_right.txt
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/burn_in -P ${CMAKE_CURRENT_SOURCE_DIR}/burn_in_render.cmake)

add_test(NAME export_geometry_reproduces_the_frame
         COMMAND ${CMAKE_COMMAND} -DHASHIRE=$<TARGET_FILE:hashire> -DIDIFF=${IDIFF} -DSCRIPT=${PROJECT_SOURCE_DIR}/scenes/demo.txt
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/export -P ${CMAKE_CURRENT_SOURCE_DIR}/export_geometry.cmake)
add_test(NAME export_bvh_writes_the_motion
         COMMAND ${CMAKE_COMMAND} -DHASHIRE=$<TARGET_FILE:hashire> -DSCRIPT=${PROJECT_SOURCE_DIR}/scenes/demo.txt
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/export_bvh -P ${CMAKE_CURRENT_SOURCE_DIR}/export_bvh.cmake)
if(NOT HASHIRE_SANITIZE)  # 8 frames at the bench settings: minutes under ASan, for nothing the unit tests miss
  add_test(NAME bench_sequence_reports_the_overhead
           COMMAND ${CMAKE_COMMAND} -DHASHIRE=$<TARGET_FILE:hashire> -DSCRIPT=${PROJECT_SOURCE_DIR}/scenes/commands/stop.txt
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_sequence.cmake)
endif()
add_subdirectory(golden)

# A real single-node Slurm cluster on localhost (munged, slurmctld, slurmd in a temporary folder,
# ports 16817-16818) renders a sequence as a job array through tools/slurm/render-array.sbatch,
# bit-identical to one process; 20-45 s. Skipped (77) without root, munge or slurm-wlm; off with
# -DHASHIRE_SLURM_TEST=OFF. `ctest -L slurm` runs it alone.
option(HASHIRE_SLURM_TEST "run the single-node Slurm cluster test (tests/slurm)" ON)
if(HASHIRE_SLURM_TEST)
  add_test(NAME slurm.cluster_array_render
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_cluster_test.sh $<TARGET_FILE:hashire> ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm.cluster_array_render PROPERTIES
                       LABELS slurm SKIP_RETURN_CODE 77 RESOURCE_LOCK hashire_slurm_cluster TIMEOUT 300)
endif()
