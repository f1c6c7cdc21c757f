# The bad-input corpus (docs/bad-input.md): every bad input, through hashire's command line, must
# print exactly one line `hashire: error: …` naming the file:line:column (or the file and field, or
# the option), exit with code 2, print nothing on stdout and write nothing. The commands run from
# this folder so that paths in messages are short and stable (bad/…). One defect per file in bad/,
# named for the defect; cases are grouped by subcommand and input kind, and named GROUP.CASE.
find_program(IINFO iinfo REQUIRED)
find_program(FFMPEG ffmpeg)
set(cli_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(out_root ${CMAKE_CURRENT_BINARY_DIR}/out)

# cli_error(NAME EXPECT ARGS...): in ARGS (and EXPECT), @DIR@ is an empty folder of the case's own
# and @OUT@ a file in it (image.exr); after the run the folder must still be empty (hidden files too).
# Each case becomes a record of corpus.txt (read by corpus_runner.cpp, which runs a whole group in
# one process: a hashire process costs 0.5 s of dynamic linking, 2 s under the sanitizers). The
# first case of each group also runs through the real executable (cli.process.NAME).
set(corpus_manifest ${CMAKE_CURRENT_BINARY_DIR}/corpus.txt)
file(WRITE ${corpus_manifest} "")
function(cli_error name expect)
  set_property(GLOBAL APPEND PROPERTY hashire_cli_error_cases ${name})
  set(dir ${out_root}/${name})
  string(REPLACE "@OUT@" "${dir}/image.exr" args "${ARGN}")
  string(REPLACE "@DIR@" "${dir}" args "${args}")
  string(REPLACE "@DIR@" "${dir}" expect "${expect}")
  set(record "case ${name}\nfolder ${dir}\nexpect ${expect}\n")
  foreach(arg IN LISTS args)
    string(APPEND record "arg ${arg}\n")
  endforeach()
  file(APPEND ${corpus_manifest} "${record}end\n")
  string(REGEX REPLACE "\\..*" "" group "${name}")
  get_property(groups GLOBAL PROPERTY hashire_cli_error_groups)
  if(NOT group IN_LIST groups)
    set_property(GLOBAL APPEND PROPERTY hashire_cli_error_groups ${group})
    add_test(NAME cli.process.${name}
             COMMAND ${CMAKE_COMMAND} -DHASHIRE=$<TARGET_FILE:hashire> "-DARGS=${args}" "-DEXPECT=${expect}"
                     -DOUTPUT=${dir}/image.exr -DWORKDIR=${cli_dir} -P ${cli_dir}/expect_error.cmake)
  endif()
endfunction()

function(cli_success name files)
  add_test(NAME cli.ok.${name}
           COMMAND ${CMAKE_COMMAND} -DHASHIRE=$<TARGET_FILE:hashire> "-DARGS=${ARGN}" "-DFILES=${files}"
                   -DIINFO=${IINFO} -DWORKDIR=${cli_dir} -P ${cli_dir}/expect_success.cmake)
endfunction()

# A command script is read the same way by render, plan and export: each bad script is one case per
# subcommand, with the same message.
function(script_error name expect)
  cli_error(plan.${name} "${expect}" plan ${ARGN} --json)
  cli_error(render.${name} "${expect}" render ${ARGN} -o "@DIR@/frame.####.exr")
  cli_error(export.${name} "${expect}" export ${ARGN} --bvh @DIR@/motion.bvh)
  cli_error(analyze.${name} "${expect}" analyze ${ARGN} --plot @DIR@)
endfunction()

set(pose ${PROJECT_SOURCE_DIR}/scenes/bench/pose.json)
set(stop ${PROJECT_SOURCE_DIR}/scenes/commands/stop.txt)  # 6 s at 24 fps: frames 0-144
set(demo ${PROJECT_SOURCE_DIR}/scenes/demo.txt)
set(cmu ${PROJECT_SOURCE_DIR}/motion/mocap/cmu)
set(small --width 64 --height 36 --spp 2)
set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
file(MAKE_DIRECTORY ${scratch})

# ---- command scripts: render, plan, export ----------------------------------------------------------
script_error(script_missing_file "hashire: error: no/such.txt: cannot open file" no/such.txt)
script_error(script_empty "hashire: error: bad/script_empty.txt:1:1: the script has no commands: give at least one, as a time and a command (0 走れ, or 0 停止 to stand)"
             bad/script_empty.txt)
script_error(script_only_comments "hashire: error: bad/script_only_comments.txt:3:1: the script has no commands: give at least one, as a time and a command (0 走れ, or 0 停止 to stand)"
             bad/script_only_comments.txt)
script_error(script_unknown_command "hashire: error: bad/script_unknown_command.txt:2:3: unknown command '泳げ' (did you mean 走れ, 停止 or 右折?)"
             bad/script_unknown_command.txt)
script_error(script_malformed_time "hashire: error: bad/script_malformed_time.txt:2:1: expected a time in seconds (2.5) or after the previous command (+1.5), or a setting 'name = value'; found '1,5'"
             bad/script_malformed_time.txt)
# Times must increase strictly (docs/commands.md): going back and standing still are both refused.
script_error(script_time_backwards "hashire: error: bad/script_time_backwards.txt:3:1: time 1 is not after the previous command's 2"
             bad/script_time_backwards.txt)
script_error(script_same_time "hashire: error: bad/script_same_time.txt:3:1: time 2 is not after the previous command's 2"
             bad/script_same_time.txt)
script_error(script_relative_zero "hashire: error: bad/script_relative_zero.txt:2:1: a relative time must be more than 0 (got +0)"
             bad/script_relative_zero.txt)
script_error(script_relative_first "hashire: error: bad/script_relative_first.txt:1:1: a relative time (+…) needs a command before it"
             bad/script_relative_first.txt)
script_error(script_negative_time "hashire: error: bad/script_negative_time.txt:1:1: time -1 is negative" bad/script_negative_time.txt)
script_error(script_time_beyond_hour "hashire: error: bad/script_time_beyond_hour.txt:2:1: time 3601 is beyond the longest script (3600 s)"
             bad/script_time_beyond_hour.txt)
script_error(script_time_without_command "hashire: error: bad/script_time_without_command.txt:2:2: a time needs a command after it"
             bad/script_time_without_command.txt)
script_error(script_after_duration "hashire: error: bad/script_after_duration.txt:3:1: command at 3 s is after the end of the script (duration = 2)"
             bad/script_after_duration.txt)
script_error(script_angle_four_digits "hashire: error: bad/script_angle_four_digits.txt:2:3: '1000右折': the angle before 右折 must be three digits, 000 to 999 (did you mean 100右折, 000右折 or 100左折?)"
             bad/script_angle_four_digits.txt)
script_error(script_angle_two_digits "hashire: error: bad/script_angle_two_digits.txt:2:3: '45右折': the angle before 右折 must be three digits, 000 to 999 (did you mean 045右折, 045左折 or 右折?)"
             bad/script_angle_two_digits.txt)
script_error(script_angle_not_digits "hashire: error: bad/script_angle_not_digits.txt:2:3: unknown command '04a右折' (did you mean 045右折, 004右折 or 045左折?)"
             bad/script_angle_not_digits.txt)
script_error(script_jump_zero "hashire: error: bad/script_jump_zero.txt:2:3: '0.0跳躍': a jump is more than 0 and at most 10 m (got 0.0 m)"
             bad/script_jump_zero.txt)
script_error(script_jump_negative "hashire: error: bad/script_jump_negative.txt:2:3: '-1.0跳躍': a jump is more than 0 and at most 10 m (got -1.0 m)"
             bad/script_jump_negative.txt)
script_error(script_jump_feet "hashire: error: bad/script_jump_feet.txt:2:3: unknown command 'jump 150 feet' (did you mean jump 150 cm, jump 2 m or turn left?)"
             bad/script_jump_feet.txt)
script_error(script_jump_centimetres_too_far "hashire: error: bad/script_jump_centimetres_too_far.txt:2:3: 'jump 1500 cm': 1500 cm is out of range: a jump is more than 0 and at most 10 m"
             bad/script_jump_centimetres_too_far.txt)
script_error(script_stop_all_out "hashire: error: bad/script_stop_all_out.txt:2:3: unknown command '思い切り止まれ' (did you mean 思い切り跳べ, 走れ or 停止?)"
             bad/script_stop_all_out.txt)
script_error(script_camera_target_tracking "hashire: error: bad/script_camera_target_tracking.txt:1:1: camera_target is for camera = fixed (the tracking camera looks at the runner)"
             bad/script_camera_target_tracking.txt)
script_error(script_camera_target_malformed "hashire: error: bad/script_camera_target_malformed.txt:2:17: camera_target: expected x, z: two numbers of metres from -100000 to 100000, e.g. 5, -2 (got '1; 2')"
             bad/script_camera_target_malformed.txt)
script_error(script_unknown_setting "hashire: error: bad/script_unknown_setting.txt:2:1: unknown setting 'gravity' (known: body_height, camera, camera_azimuth, camera_elevation, camera_follow, camera_runner, camera_target, camera_view_height, colour, duration, fps, jump_distance, lane_width, model, seed, speed, start, start_heading)"
             bad/script_unknown_setting.txt)
# Races (docs/races.md): blocks, names and the settings only a race or only the film has.
script_error(script_race_film_setting_in_block "hashire: error: bad/script_race_film_setting_in_block.txt:2:1: 'fps' is the film's, not runner a's: set it above the first 'runner NAME:' line"
             bad/script_race_film_setting_in_block.txt)
script_error(script_race_commands_before_blocks "hashire: error: bad/script_race_commands_before_blocks.txt:1:1: this command belongs to no runner: in a race (a 'runner NAME:' block begins on line 2) every command stands in a runner's block"
             bad/script_race_commands_before_blocks.txt)
script_error(script_race_runner_twice "hashire: error: bad/script_race_runner_twice.txt:3:8: runner a already has a block, on line 1" bad/script_race_runner_twice.txt)
script_error(script_race_runner_without_commands "hashire: error: bad/script_race_runner_without_commands.txt:3:1: runner b has no commands: give at least one below 'runner b:' (0 走れ, or 0 停止 to stand)"
             bad/script_race_runner_without_commands.txt)
script_error(script_race_head_without_colon "hashire: error: bad/script_race_head_without_colon.txt:1:1: a runner's block begins with a line of its own, 'runner NAME:' (a name, then a colon, then nothing but a comment)"
             bad/script_race_head_without_colon.txt)
script_error(script_race_name_with_slash "hashire: error: bad/script_race_name_with_slash.txt:1:8: a runner's name is a letter or digit, then letters, digits, '_', '-' or '.' (no blanks) (got 'a/b')"
             bad/script_race_name_with_slash.txt)
script_error(script_race_camera_runner_unknown "hashire: error: bad/script_race_camera_runner_unknown.txt:1:1: camera_runner = c names no runner of the race"
             bad/script_race_camera_runner_unknown.txt)
script_error(script_lane_width_without_race "hashire: error: bad/script_lane_width_without_race.txt:1:1: lane_width is for a race, a script of 'runner NAME:' blocks"
             bad/script_lane_width_without_race.txt)
script_error(script_colour_out_of_range "hashire: error: bad/script_colour_out_of_range.txt:1:10: colour: expected a linear albedo r, g, b of three numbers from 0 to 1 (0.2, 0.4, 0.8) or an sRGB #RRGGBB (got '1.2, 0, 0')"
             bad/script_colour_out_of_range.txt)
script_error(script_colour_hex_five_digits "hashire: error: bad/script_colour_hex_five_digits.txt:1:10: colour: expected a linear albedo r, g, b of three numbers from 0 to 1 (0.2, 0.4, 0.8) or an sRGB #RRGGBB (got '#12345')"
             bad/script_colour_hex_five_digits.txt)
script_error(script_start_one_number "hashire: error: bad/script_start_one_number.txt:1:9: start: expected x, z: two numbers of metres from -10000 to 10000, e.g. 0, 2.44 (got '3')"
             bad/script_start_one_number.txt)
script_error(script_setting_twice "hashire: error: bad/script_setting_twice.txt:3:1: 'fps' is already set on line 1" bad/script_setting_twice.txt)
script_error(script_setting_no_value "hashire: error: bad/script_setting_no_value.txt:1:7: 'speed' needs a value" bad/script_setting_no_value.txt)
script_error(script_fps_zero "hashire: error: bad/script_fps_zero.txt:1:7: fps: expected a number from 1 to 240 frames per second (got '0')"
             bad/script_fps_zero.txt)
script_error(script_fps_1000 "hashire: error: bad/script_fps_1000.txt:1:7: fps: expected a number from 1 to 240 frames per second (got '1000')"
             bad/script_fps_1000.txt)
script_error(script_fps_not_a_number "hashire: error: bad/script_fps_not_a_number.txt:1:7: fps: expected a number from 1 to 240 frames per second (got 'fast')"
             bad/script_fps_not_a_number.txt)
script_error(script_speed_nan "hashire: error: bad/script_speed_nan.txt:1:9: speed: expected a number from 1 to 40 km/h (got 'NaN')"
             bad/script_speed_nan.txt)
script_error(script_body_height_negative "hashire: error: bad/script_body_height_negative.txt:1:15: body_height: expected a number from 0.5 to 2.5 m (got '-1.7')"
             bad/script_body_height_negative.txt)
script_error(script_duration_zero "hashire: error: bad/script_duration_zero.txt:1:12: duration: expected seconds, more than 0 and at most 3600 (got '0')"
             bad/script_duration_zero.txt)
script_error(script_camera_elevation_90 "hashire: error: bad/script_camera_elevation_90.txt:1:20: camera_elevation: expected a number from -89 to 89 degrees (got '90')"
             bad/script_camera_elevation_90.txt)
script_error(script_unknown_camera "hashire: error: bad/script_unknown_camera.txt:1:10: camera: expected tracking or fixed (got 'orbit')"
             bad/script_unknown_camera.txt)
script_error(script_unknown_model "hashire: error: bad/script_unknown_model.txt:1:9: model: expected default or sine or fourier (got 'cubic')"
             bad/script_unknown_model.txt)
script_error(script_seed_negative "hashire: error: bad/script_seed_negative.txt:1:8: seed: expected a whole number >= 0 (got '-1')"
             bad/script_seed_negative.txt)
script_error(script_binary_file "hashire: error: bad/binary.png: not a text file (it has NUL bytes): a script is UTF-8 text"
             bad/binary.png)

# ---- render: options ----------------------------------------------------------------------------------
set(seq render ${stop} -o "@DIR@/frame.####.exr")
cli_error(render.no_output "hashire: error: --output is required" render ${stop})
cli_error(render.no_script "hashire: error: script is required" render -o "@DIR@/frame.####.exr")
cli_error(render.unknown_option "hashire: error: render has no option '--fast' (hashire render --help lists them)" ${seq} --fast)
# render-geometry's --frame (one image's noise) is not a sequence's: its near miss is --frames.
cli_error(render.frame_is_not_frames "hashire: error: render has no option '--frame' (did you mean '--frames'?)" ${seq} --frame 10)
cli_error(render.chunk_index_too_big "hashire: error: --chunk: expected I/N with 0 <= I < N <= 100000 (got '4/4')" ${seq} --chunk 4/4)
cli_error(render.chunk_of_zero "hashire: error: --chunk: expected I/N with 0 <= I < N <= 100000 (got '1/0')" ${seq} --chunk 1/0)
cli_error(render.chunk_not_a_fraction "hashire: error: --chunk: expected I/N with 0 <= I < N <= 100000 (got 'x')" ${seq} --chunk x)
cli_error(render.chunk_too_many "hashire: error: --chunk: expected I/N with 0 <= I < N <= 100000 (got '0/100001')" ${seq} --chunk 0/100001)
cli_error(render.seed_option "hashire: error: render has no option '--seed': a film's seed is its script's setting (seed = N)" ${seq} --seed 7)
cli_error(render.frames_backwards "hashire: error: --frames: expected A-B with 0 <= A <= B (got '5-2')" ${seq} --frames 5-2)
cli_error(render.frames_not_a_range "hashire: error: --frames: expected A-B with 0 <= A <= B (got 'x')" ${seq} --frames x)
cli_error(render.frames_beyond_script "hashire: error: --frames: the script has frames 0-144 (got '0-9999')" ${seq} --frames 0-9999)
cli_error(render.shutter_400 "hashire: error: --shutter: must be from 0 to 360 degrees (got 400)" ${seq} --shutter 400)
cli_error(render.shutter_nan "hashire: error: --shutter: must be from 0 to 360 degrees (got nan)" ${seq} --shutter nan)
cli_error(render.shutter_negative "hashire: error: --shutter: must be from 0 to 360 degrees (got -1)" ${seq} --shutter -1)
cli_error(render.spp_70000 "hashire: error: spp: must be in [1, 65536] (got 70000)" ${seq} --spp 70000)
cli_error(render.width_100000 "hashire: error: width: must be in [1, 16384] (got 100000)" ${seq} --width 100000)
cli_error(render.threads_5000 "hashire: error: threads: must be in [0, 1024] (got 5000)" ${seq} --threads 5000)
cli_error(render.bounces_65 "hashire: error: bounces: must be in [0, 64] (got 65)" ${seq} --bounces 65)
cli_error(render.noise_threshold_one "hashire: error: noise-threshold: must be 0 (off) or a relative error in (0, 1) (got 1)" ${seq} --noise-threshold 1)
cli_error(render.exposure_inf "hashire: error: exposure: must be a finite number of stops in [-20, 20] (got inf)" ${seq} --exposure inf)
cli_error(render.exr_codec_unknown "hashire: error: exr-compression: unknown EXR codec 'lzma' (none, rle, zip, zips, piz, pxr24, b44, b44a, dwaa, dwab)"
          ${seq} --exr-compression lzma)
cli_error(render.exr_codec_level_zero "hashire: error: exr-compression: the zlib level of 'zip' must be a whole number from 1 to 9 (got '0')"
          ${seq} --exr-compression zip:0)
cli_error(render.exr_codec_level_word "hashire: error: exr-compression: the zlib level of 'zips' must be a whole number from 1 to 9 (got 'fast')"
          ${seq} --exr-compression zips:fast)
cli_error(render.exr_codec_no_level "hashire: error: exr-compression: the EXR codec 'piz' takes no level (got 'piz:3')" ${seq} --exr-compression piz:3)
cli_error(render.exr_codec_dwa_nan "hashire: error: exr-compression: the quality of 'dwaa' must be a number in (0, 1000] (got 'nan')"
          ${seq} --exr-compression dwaa:nan)
cli_error(render.image_memory "hashire: error: resolution: 16000x16000 needs about 24.6 GB of image memory; the limit is 4.0 GB"
          ${seq} --width 16000 --height 16000)
cli_error(render.frame_samples "hashire: error: spp: 3840x2160 at 16384 spp is 1.4e+11 samples per frame, about 5 hours on 2 cores; the limit is 1e+11"
          ${seq} --width 3840 --height 2160 --spp 16384)
cli_error(render.sequence_samples "hashire: error: sequence: 864001 frames at 1280x720 and 1024 spp is 8.2e+14 samples, about 1348 days on 2 cores and 6.4 TB of files; the limit is 1e+14 samples: lower --spp or the size, or render a --frames range"
          render bad/script_hour_at_240fps.txt -o "@DIR@/frame.####.exr" --spp 1024)
cli_error(render.resume_and_no_overwrite "hashire: error: --resume excludes --no-overwrite" ${seq} --resume --no-overwrite)
cli_error(render.movie_from_exr_only "hashire: error: --movie: encodes PNG frames: give a .png pattern, or --png beside the EXR one"
          ${seq} --movie @DIR@/run.mp4)
cli_error(render.movie_with_chunk "hashire: error: --movie: needs the whole sequence in one process, not a --chunk"
          render ${stop} -o "@DIR@/frame.####.png" --movie @DIR@/run.mp4 --chunk 0/2)
if(FFMPEG)  # the movie's path is checked after ffmpeg is found
  cli_error(render.movie_avi "hashire: error: --movie: 'no-such-folder/run.avi' is not a .mp4, .mov or .mkv file"
            render ${stop} -o "@DIR@/frame.####.png" --movie no-such-folder/run.avi)
  cli_error(render.movie_folder_is_a_file "hashire: error: --movie: 'bad/empty.json' is a file, not a folder"
            render ${stop} -o "@DIR@/frame.####.png" --movie bad/empty.json/run.mp4)
  cli_error(render.movie_unwritable_folder "hashire: error: --movie: output folder '/proc/sys' is not writable: Permission denied"
            render ${stop} -o "@DIR@/frame.####.png" --movie /proc/sys/run.mp4)
endif()
cli_error(render.burn_in_font_missing "hashire: error: no/such.ttf: burn-in font not found" ${seq} --burn-in --burn-in-font no/such.ttf)
cli_error(render.models_missing "hashire: error: nowhere/running_fourier.json: cannot open file" ${seq} --models nowhere)
# Output patterns and folders.
cli_error(render.pattern_without_frame "hashire: error: @DIR@/no-frame.exr: the output pattern needs exactly one frame number field, like run.####.exr or run.%04d.exr"
          render ${stop} -o @DIR@/no-frame.exr)
cli_error(render.pattern_two_frames "hashire: error: @DIR@/a.####.%04d.exr: the output pattern needs exactly one frame number field, like run.####.exr or run.%04d.exr"
          render ${stop} -o "@DIR@/a.####.%04d.exr")
cli_error(render.pattern_unknown_extension "hashire: error: @DIR@/frame.0000.xyz: no image format writes '.xyz' files"
          render ${stop} -o "@DIR@/frame.####.xyz")
# A missing output folder is made (cli.ok.output_folders_are_created); one that cannot be is refused.
cli_error(render.output_folder_is_a_file "hashire: error: bad/empty.json/new/frame.0000.exr: 'bad/empty.json' is a file, not a folder"
          render ${stop} -o "bad/empty.json/new/frame.####.exr")
cli_error(render.output_folder_uncreatable "hashire: error: /proc/sys/new/frame.0000.exr: cannot create output folder '/proc/sys/new': No such file or directory"
          render ${stop} -o "/proc/sys/new/frame.####.exr")
cli_error(render.output_folder_unwritable "hashire: error: /proc/sys/frame.0000.exr: output folder '/proc/sys' is not writable: Permission denied"
          render ${stop} -o "/proc/sys/frame.####.exr")

# ---- plan: options -------------------------------------------------------------------------------------
# /proc passes access(W_OK) as root, but no file can be created in it: the folder is probed.
cli_error(render.output_folder_proc "hashire: error: /proc/f.0000.exr: output folder '/proc' is not writable: No such file or directory"
          render ${stop} -o "/proc/f.####.exr")
cli_error(plan.neither "hashire: error: give a SCRIPT or --command TEXT" plan --json)
cli_error(plan.both "hashire: error: script excludes --command" plan ${stop} --command 走れ)
cli_error(plan.command_unknown "hashire: error: --command: unknown command '泳げ' (did you mean 走れ, 停止 or 右折?)" plan --command 泳げ --json)
cli_error(plan.command_blank "hashire: error: --command: empty command" plan --command "   " --json)  # CMake drops empty arguments
cli_error(plan.command_angle_on_speed "hashire: error: --command: '045加速': an angle goes with 右折 or 左折, not 加速 (did you mean 045右折, 045左折 or 加速?)"
          plan --command 045加速 --json)
cli_error(plan.command_four_digit_angle "hashire: error: --command: '1000右折': the angle before 右折 must be three digits, 000 to 999 (did you mean 100右折, 000右折 or 100左折?)"
          plan --command 1000右折 --json)
cli_error(plan.command_big_turn "hashire: error: --command: '大きく右折': 大きく goes with 加速 or 減速 (did you mean 大きく加速, 大きく減速 or 右折?)"
          plan --command 大きく右折 --json)
cli_error(plan.models_missing "hashire: error: nowhere/running_fourier.json: cannot open file" plan ${stop} --models nowhere --json)

# ---- export: options -----------------------------------------------------------------------------------
cli_error(export.no_output "hashire: error: give --geometry OUT.json, --bvh OUT.bvh or both" export ${demo})
cli_error(export.race_bvh_without_runner "hashire: error: bad/race_two_runners.txt:2:1: a race of 2 runners: choose one with --runner NAME (a, b)"
          export bad/race_two_runners.txt --bvh @DIR@/motion.bvh)
cli_error(export.race_bvh_unknown_runner "hashire: error: --runner: no runner c in bad/race_two_runners.txt (its runners: a, b)"
          export bad/race_two_runners.txt --bvh @DIR@/motion.bvh --runner c)
cli_error(export.runner_without_race "hashire: error: --runner: ${stop} is not a race: it has one runner, no 'runner NAME:' blocks"
          export ${stop} --bvh @DIR@/motion.bvh --runner a)
cli_error(export.runner_for_geometry "hashire: error: --runner: applies only to --bvh (a scene holds every runner)"
          export bad/race_two_runners.txt --geometry @DIR@/race.json --runner a)
cli_error(analyze.race_without_runner "hashire: error: bad/race_two_runners.txt:2:1: a race of 2 runners: choose one with --runner NAME (a, b)"
          analyze bad/race_two_runners.txt)
cli_error(analyze.runner_for_a_bvh "hashire: error: --runner: applies only to a script (a BVH file holds one skeleton)"
          analyze bad/analyze_no_legs.bvh --runner a)
cli_error(export.bvh_folder_is_a_file "hashire: error: bad/empty.json/x.bvh: 'bad/empty.json' is a file, not a folder"
          export ${demo} --bvh bad/empty.json/x.bvh)
cli_error(export.bvh_unwritable_folder "hashire: error: /proc/sys/x.bvh: output folder '/proc/sys' is not writable: Permission denied" export ${demo} --bvh /proc/sys/x.bvh)
cli_error(export.bvh_is_a_folder "hashire: error: @DIR@/: is a folder: give a file name" export ${demo} --bvh @DIR@/)
cli_error(export.bvh_with_time "hashire: error: --time: applies only to --geometry (a BVH holds every frame)"
          export ${demo} --bvh @DIR@/motion.bvh --time 2)
cli_error(export.time_negative "hashire: error: --time: must be a time in seconds >= 0 (got -1)" export ${stop} --geometry @DIR@/pose.json --time -1)
cli_error(export.time_nan "hashire: error: --time: must be a time in seconds >= 0 (got nan)" export ${stop} --geometry @DIR@/pose.json --time nan)
cli_error(export.time_beyond_script "hashire: error: --time: the script ends at 6.000 s (got 99)" export ${stop} --geometry @DIR@/pose.json --time 99)
# Two outputs, the second unwritable: neither is written.
cli_error(export.geometry_ok_bvh_not "hashire: error: /proc/sys/new/x.bvh: cannot create output folder '/proc/sys/new': No such file or directory"
          export ${demo} --geometry @DIR@/pose.json --bvh /proc/sys/new/x.bvh)
cli_error(export.models_missing "hashire: error: nowhere/running_fourier.json: cannot open file" export ${stop} --bvh @DIR@/motion.bvh --models nowhere)

# ---- render-geometry: scene JSON (docs/geometry.md) ---------------------------------------------------
function(geometry_error name expect file)
  cli_error(render_geometry.${name} "hashire: error: ${file}${expect}" render-geometry ${file} -o @OUT@ ${small})
endfunction()
geometry_error(missing_file ": cannot open file" no/such.json)
geometry_error(empty_file ":1:1: invalid JSON: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal" bad/empty.json)
geometry_error(binary_file ":1:1: invalid JSON: syntax error while parsing value - invalid literal" bad/binary.png)
geometry_error(syntax ":3:23: invalid JSON: syntax error while parsing object - unexpected string literal; expected '}'" bad/syntax.json)
geometry_error(two_documents ":4:1: invalid JSON: syntax error while parsing value - unexpected '{'; expected end of input" bad/two_documents.json)
geometry_error(invalid_utf8 ":2:26: invalid JSON: syntax error while parsing value - invalid string: ill-formed UTF-8 byte" bad/invalid_utf8.json)
geometry_error(nan_radius ":3:48: invalid JSON: syntax error while parsing value - invalid literal" bad/nan_radius.json)
geometry_error(huge_coordinate ":2:30: invalid JSON: number 1e400 is out of range" bad/huge_coordinate.json)
geometry_error(top_level_array ":1:1: (top level): expected an object, found an array" bad/top_level_array.json)
geometry_error(unknown_field ":2:52: spheres[0].colour: unknown field (expected one of: name, center, radius, material, group)" bad/unknown_field.json)
geometry_error(capsules_not_array ":2:15: capsules: expected an array, found an object" bad/capsules_not_array.json)
geometry_error(capsule_not_object ":2:16: capsules[0]: expected an object, found a string" bad/capsule_not_object.json)
geometry_error(missing_radius ":2:16: capsules[0].radius: missing required field" bad/missing_radius.json)
geometry_error(missing_center ":2:15: spheres[0].center: missing required field" bad/missing_center.json)
geometry_error(radius_is_string ":2:59: capsules[0].radius: expected a number, found a string" bad/radius_is_string.json)
geometry_error(coordinate_is_string ":2:26: capsules[0].a[1]: expected a number, found a string" bad/coordinate_is_string.json)
geometry_error(point_of_two ":2:22: capsules[0].a: expected an array of 3 elements" bad/point_of_two.json)
geometry_error(enabled_is_number ":2:25: ground.enabled: expected true or false, found a number" bad/enabled_is_number.json)
geometry_error(negative_radius ":4:48: capsules[1].radius: must be a finite number > 0 (got -0.05)" bad/negative_radius.json)
geometry_error(unknown_material ":2:64: spheres[0].material: unknown material 'chrome' (known: body, hair, shirt, shoe, shorts, skin, white)"
               bad/unknown_material.json)
geometry_error(material_albedo_two ":2:36: materials.skin.albedo: expected an array of 3 elements" bad/material_albedo_two.json)
geometry_error(albedo_above_one ":2:24: ground.albedo: each channel must be a finite number in [0, 1] (got [0.5, 1.5, 0.5])" bad/albedo_above_one.json)
geometry_error(units_feet ":2:12: units: only \"m\" (metres) is supported" bad/units_feet.json)
geometry_error(camera_perspective ":2:28: camera.projection: unsupported projection 'perspective' (supported: oblique_orthographic)"
               bad/camera_perspective.json)
geometry_error(camera_elevation_90 ":2:31: camera.elevation_deg: must be a finite number strictly between -90 and 90 (got 90)" bad/camera_elevation_90.json)
geometry_error(camera_elevation_below ":2:31: camera.elevation_deg: must be a finite number strictly between -90 and 90 (got -120)" bad/camera_elevation_below.json)
geometry_error(camera_view_height_zero ":2:29: camera.view_height: must be a finite number > 0 (got 0)" bad/camera_view_height_zero.json)
geometry_error(sun_zero_direction ":2:24: sun.direction: must not be the zero vector" bad/sun_zero_direction.json)
geometry_error(sun_angle_120 ":2:35: sun.angular_diameter_deg: must be a finite number in [0, 90] (got 120)" bad/sun_angle_120.json)
geometry_error(camera_azimuth_huge ":2:29: camera.azimuth_deg: must be a finite number in [-360, 360] (got 1e+300)" bad/camera_azimuth_huge.json)
geometry_error(duplicate_key ":3:41: spheres[0].radius: appears twice in the same object (JSON would keep the last silently)" bad/duplicate_key.json)
geometry_error(duplicate_top_key ":3:3: camera: appears twice in the same object (JSON would keep the last silently)" bad/duplicate_top_key.json)
geometry_error(duplicate_name ":5:14: capsules[2].name: 'thigh' is already the name of capsules[0]" bad/duplicate_name.json)
geometry_error(name_with_comma ":3:14: spheres[0].name: 'head,neck': a name cannot contain a comma" bad/name_with_comma.json)
geometry_error(sky_both ":2:10: sky: give either radiance (constant sky) or zenith and horizon (gradient), not both" bad/sky_both.json)

# ---- render-geometry: options ---------------------------------------------------------------------------
set(rg render-geometry ${pose} -o @OUT@)
cli_error(render_geometry.zero_width "hashire: error: width: must be in [1, 16384] (got 0)" ${rg} --width 0)
cli_error(render_geometry.zero_height "hashire: error: height: must be in [1, 16384] (got 0)" ${rg} --height 0)
cli_error(render_geometry.absurd_resolution "hashire: error: resolution: 16000x16000 needs about 24.6 GB of image memory; the limit is 4.0 GB"
          ${rg} --width 16000 --height 16000)
cli_error(render_geometry.zero_spp "hashire: error: spp: must be in [1, 65536] (got 0)" ${rg} --spp 0)
cli_error(render_geometry.spp_70000 "hashire: error: spp: must be in [1, 65536] (got 70000)" ${rg} --spp 70000)
cli_error(render_geometry.frame_samples "hashire: error: spp: 3840x2160 at 16384 spp is 1.4e+11 samples per frame, about 5 hours on 2 cores; the limit is 1e+11"
          ${rg} --width 3840 --height 2160 --spp 16384)
cli_error(render_geometry.negative_bounces "hashire: error: bounces: must be in [0, 64] (got -1)" ${rg} --bounces -1)
cli_error(render_geometry.threads_2000 "hashire: error: threads: must be in [0, 1024] (got 2000)" ${rg} --threads 2000)
cli_error(render_geometry.noise_threshold_nan "hashire: error: noise-threshold: must be 0 (off) or a relative error in (0, 1) (got nan)"
          ${rg} --noise-threshold nan)
cli_error(render_geometry.noise_threshold_negative "hashire: error: noise-threshold: must be 0 (off) or a relative error in (0, 1) (got -0.1)"
          ${rg} --noise-threshold -0.1)
cli_error(render_geometry.width_not_a_number "hashire: error: Could not convert: --width = abc" ${rg} --width abc)
cli_error(render_geometry.frame_negative "hashire: error: Could not convert: --frame = -1" ${rg} --frame -1)
cli_error(render_geometry.exr_codec_empty "hashire: error: --exr-compression: needs a value (got an empty one)"
          ${rg} --exr-compression "")
cli_error(render_geometry.exposure_nan "hashire: error: exposure: must be a finite number of stops in [-20, 20] (got nan)" ${rg} --exposure nan)
cli_error(render_geometry.exr_channels_rgb "hashire: error: --exr-channels: rgb not in {all,rgba}" ${rg} --exr-channels rgb)
cli_error(render_geometry.folder_is_a_file "hashire: error: bad/empty.json/x.exr: 'bad/empty.json' is a file, not a folder"
          render-geometry ${pose} -o bad/empty.json/x.exr)
cli_error(render_geometry.second_output_uncreatable "hashire: error: /proc/sys/new/x.png: cannot create output folder '/proc/sys/new': No such file or directory"
          ${rg} -o /proc/sys/new/x.png)
cli_error(render_geometry.unwritable_folder "hashire: error: /proc/sys/x.exr: output folder '/proc/sys' is not writable: Permission denied"
          render-geometry ${pose} -o /proc/sys/x.exr)
cli_error(render_geometry.output_folder_proc "hashire: error: /proc/x.exr: output folder '/proc' is not writable: No such file or directory"
          render-geometry ${pose} -o /proc/x.exr)
cli_error(render_geometry.unknown_extension "hashire: error: @DIR@/image.xyz: no image format writes '.xyz' files"
          render-geometry ${pose} -o @DIR@/image.xyz)
cli_error(render_geometry.no_extension "hashire: error: @DIR@/image: output needs a file name with an image extension (.exr, .png, .jpg, .tif)"
          render-geometry ${pose} -o @DIR@/image)
cli_error(render_geometry.output_is_folder "hashire: error: bad.exr: output path is a folder" render-geometry ${pose} -o bad.exr)
cli_error(render_geometry.no_output "hashire: error: --output is required" render-geometry ${pose})
cli_error(render_geometry.unknown_option "hashire: error: render-geometry has no option '--fast' (hashire render-geometry --help lists them)" ${rg} --fast)

# ---- fit: clips.json and BVH files -----------------------------------------------------------------------
# Errors in clips.json come before anything is written: OUT must stay empty.
function(manifest_error name expect)
  cli_error(fit.${name} "hashire: error: bad/mocap_${name}/clips.json${expect}" fit bad/mocap_${name} -o @DIR@)
endfunction()
manifest_error(no_manifest ": missing: the folder needs a clips.json listing its runs and jumps")
manifest_error(manifest_array ":1:1: (top level): expected an object, found an array")
manifest_error(manifest_unknown_field ":1:24: fps: unknown field (expected one of: metres_per_unit, skip_frames, clips)")
manifest_error(manifest_no_scale ":1:1: metres_per_unit: missing required field")
manifest_error(manifest_empty_clips ":1:33: clips: expected a non-empty array")
manifest_error(manifest_file_number ":1:43: clips[0].file: expected a string, found a number")
manifest_error(bad_kind ":1:60: clips[0].kind: expected \"run\", \"jump\", \"start\" or \"running_jump\", found \"sprint\"")
# Errors in a clip: the model files must not be written to OUT (the report goes to scratch).
function(bvh_error name expect)
  cli_error(fit.${name} "hashire: error: bad/mocap_${name}/${expect}" fit bad/mocap_${name} -o @DIR@ --report ${scratch}/fit-report)
endfunction()
bvh_error(missing_clip "absent.bvh: cannot open file")
bvh_error(bad_bvh "run.bvh:5:63: unknown channel 'Wrotation' (expected X/Y/Z position or rotation)")
bvh_error(channel_count "run.bvh:5:11: expected a channel count from 0 to 6, found '7'")
bvh_error(no_motion "run.bvh:11:1: unexpected end of file, expected 'MOTION'")
bvh_error(frames_negative "run.bvh:12:9: expected a frame count, found '-2'")
bvh_error(frame_time_zero "run.bvh:13:13: expected a frame time > 0 seconds, found '0'")
bvh_error(truncated_motion "run.bvh:16:1: the file declares 3 frames of 3 channels but ends in frame 3")
bvh_error(short_frame "run.bvh:15:1: frame 2 has 2 values; every frame needs 3 on one line")
bvh_error(extra_frame "run.bvh:16:1: more values than the 2 frames declared")
bvh_error(non_numeric "run.bvh:15:3: expected a channel value, found 'abc'")
bvh_error(long_frame "run.bvh:14:7: frame 1 has more than 3 values; every frame needs 3 on one line")
cli_error(fit.missing_folder "hashire: error: nowhere: not a folder" fit nowhere -o @DIR@)
cli_error(fit.output_uncreatable "hashire: error: /proc/sys/models: cannot create output folder '/proc/sys/models': No such file or directory" fit ${cmu} -o /proc/sys/models)
cli_error(fit.no_output "hashire: error: --output is required" fit ${cmu})

# ---- analyze ---------------------------------------------------------------------------------------------
cli_error(analyze.missing_bvh "hashire: error: nowhere.bvh: cannot open file" analyze nowhere.bvh)
cli_error(analyze.missing_script "hashire: error: nowhere.txt: cannot open file" analyze nowhere.txt)
cli_error(analyze.no_input "hashire: error: input is required" analyze)
cli_error(analyze.fps_zero "hashire: error: --fps: must be in (0, 1000] (got 0)" analyze ${stop} --fps 0)
cli_error(analyze.units_for_a_script "hashire: error: --metres-per-unit: applies only to a BVH file" analyze ${stop} --metres-per-unit 2)
cli_error(analyze.units_zero "hashire: error: --metres-per-unit: must be a number > 0 (got 0)" analyze bad/analyze_no_legs.bvh --metres-per-unit 0)
cli_error(analyze.frame_time_nan "hashire: error: --frame-time: must be a number of seconds > 0 (got nan)" analyze bad/analyze_no_legs.bvh --frame-time nan)
cli_error(analyze.skip_negative "hashire: error: --skip-frames: must be >= 0 (got -1)" analyze bad/analyze_no_legs.bvh --skip-frames -1)
cli_error(analyze.plot_not_a_folder "hashire: error: bad/empty.json: --plot: is a file, not a folder" analyze ${stop} --plot bad/empty.json)
cli_error(analyze.no_legs "hashire: error: bad/analyze_no_legs.bvh: missing joint 'RightUpLeg'" analyze bad/analyze_no_legs.bvh)
cli_error(analyze.bvh_nested_too_deep "hashire: error: bad/bvh_nested_too_deep.bvh:1026:1: joints nest deeper than 256 levels (a skeleton is a few dozen deep)"
          analyze bad/bvh_nested_too_deep.bvh)
cli_error(analyze.no_toe_tip "hashire: error: bad/analyze_no_toe_tip.bvh: joint 'RightToeBase' has no End Site (the toe tip)"
          analyze bad/analyze_no_toe_tip.bvh)

# ---- sample ----------------------------------------------------------------------------------------------
cli_error(sample.run_negative "hashire: error: --run: a speed cannot be negative (got -5)" sample --run -5)
cli_error(sample.jump_negative "hashire: error: --jump: a distance cannot be negative (got -1)" sample --jump -1)
# (Not a group's first case: that one also runs through a CMake list, which drops an empty argument.)
cli_error(sample.run_empty "hashire: error: --run: needs a value (got an empty one)" sample --run "")
cli_error(sample.both "hashire: error: --run excludes --jump" sample --run 13 --jump 1)
cli_error(sample.neither "hashire: error: give exactly one of --run KMH or --jump METRES" sample)
cli_error(sample.run_nan "hashire: error: --run: must be a finite number" sample --run NaN)
cli_error(sample.run_inf "hashire: error: --run: must be a finite number" sample --run inf)
cli_error(sample.jump_nan "hashire: error: --jump: must be a finite number" sample --jump nan)
cli_error(sample.run_not_a_number "hashire: error: Could not convert: --run = abc" sample --run abc)
cli_error(sample.zero_fps "hashire: error: --fps: must be in (0, 1000] (got 0)" sample --run 13 --fps 0)
cli_error(sample.fps_2000 "hashire: error: --fps: must be in (0, 1000] (got 2000)" sample --run 13 --fps 2000)
cli_error(sample.seconds_zero "hashire: error: --seconds: must be in (0, 3600] (got 0)" sample --run 13 --seconds 0)
cli_error(sample.seconds_huge "hashire: error: --seconds: must be in (0, 3600] (got 1000000000)" sample --run 13 --seconds 1e9)
cli_error(sample.unknown_form "hashire: error: --form: expected default, sine (the paper's model) or fourier, got 'cubic'" sample --run 13 --form cubic)
cli_error(sample.form_capitalised "hashire: error: --form: expected default, sine (the paper's model) or fourier, got 'Fourier'" sample --run 13 --form Fourier)
cli_error(sample.missing_models "hashire: error: nowhere/running_fourier.json: cannot open file" sample --run 13 --models nowhere)
cli_error(sample.body_height "hashire: error: body_height: must be between 0.5 and 2.5 m (got 3)" sample --jump 1 --body-height 3)
cli_error(sample.body_height_nan "hashire: error: body_height: must be between 0.5 and 2.5 m (got nan)" sample --jump 1 --body-height nan)

# ---- bench -----------------------------------------------------------------------------------------------
cli_error(bench.missing_scene "hashire: error: nothing.json: cannot open file" bench --scene nothing.json)
cli_error(bench.bad_scene "hashire: error: bad/syntax.json:3:23: invalid JSON: syntax error while parsing object - unexpected string literal; expected '}'"
          bench --scene bad/syntax.json)
cli_error(bench.repeat_zero "hashire: error: --repeat: Value 0 not in range 1 to 100" bench --repeat 0)
cli_error(bench.quality_threshold_two "hashire: error: noise-threshold: must be 0 (off) or a relative error in (0, 1) (got 2)"
          bench --quality --noise-thresholds 0.1,2)
cli_error(bench.threads_negative "hashire: error: --threads: Value -1 not in range 0 to 1024" bench --threads -1)
cli_error(bench.sequence_missing "hashire: error: nowhere.txt: cannot open file" bench --sequence nowhere.txt)
cli_error(bench.sequence_bad_script "hashire: error: bad/script_fps_zero.txt:1:7: fps: expected a number from 1 to 240 frames per second (got '0')"
          bench --sequence bad/script_fps_zero.txt)
cli_error(bench.sequence_frames_backwards "hashire: error: --frames: expected A-B with 0 <= A <= B (got '9-2')" bench --sequence ${stop} --frames 9-2)
cli_error(bench.sequence_too_few_frames "hashire: error: --frames: the bench compares neighbouring frames: give at least 4 (got '0-2')"
          bench --sequence ${stop} --frames 0-2)
cli_error(bench.sequence_bad_codec "hashire: error: exr-compression: unknown EXR codec 'lzma' (none, rle, zip, zips, piz, pxr24, b44, b44a, dwaa, dwab)"
          bench --sequence ${stop} --exr-compression zips:1,lzma)
cli_error(bench.timeline_before_the_end "hashire: error: --at: must be after the script's last command (3 s) and within the hour (got 2)"
          bench --timeline ${stop} --at 2)
cli_error(bench.timeline_bad_command "hashire: error: --command: unknown command '泳げ' (did you mean 走れ, 停止 or 右折?)" bench --timeline ${stop} --command 泳げ)

# ---- live ------------------------------------------------------------------------------------------------
cli_error(live.port_out_of_range "hashire: error: --port: Value 70000 not in range 0 to 65535" live --port 70000)
cli_error(live.width_zero "hashire: error: width: must be in [1, 16384] (got 0)" live --width 0)
cli_error(live.spp_above_still "hashire: error: --spp: must be from 1 to --still-spp (64) (got 100)" live --spp 100)
cli_error(live.bind_not_an_address "hashire: error: --bind: '999.1.1.1' is no address or host name this machine can resolve" live --bind 999.1.1.1 --port 0)
cli_error(live.missing_script "hashire: error: nowhere.txt: cannot open file" live nowhere.txt)
cli_error(live.race "hashire: error: bad/race_two_runners.txt:2:1: live drives one runner, and this is a race of 2: start it from one runner's script"
          live bad/race_two_runners.txt)
cli_error(live.record_under_a_file "hashire: error: bad/empty.json/session.txt: 'bad/empty.json' is a file, not a folder" live --record bad/empty.json/session.txt)
cli_error(live.at_without_script "hashire: error: --at: needs a SCRIPT to start into" live --at 5)
cli_error(live.at_not_seconds "hashire: error: --at: expected seconds or `end` (got \"2m\")" live ${stop} --at 2m)
cli_error(live.at_past_the_script "hashire: error: --at: must be from 0 to the script's last command, at 3 s (got 9)" live ${stop} --at 9)
cli_error(live.still_spp_too_many_samples "hashire: error: --still-spp: 3840x2160 at 65536 spp is 5.4e+11 samples per frame, about 22 hours on 2 cores; the limit is 1e+11" live --width 3840 --height 2160 --still-spp 65536)

# ---- sweep -----------------------------------------------------------------------------------------------
set(sw sweep ${stop} -o @DIR@/sweep)
cli_error(sweep.neither "hashire: error: sweep needs one of --speeds FIRST:LAST:STEP or --distances FIRST:LAST:STEP" ${sw})
cli_error(sweep.race_script "hashire: error: bad/race_two_runners.txt:2:1: sweep varies one runner's script, and this is a race: sweep one runner's commands (--race puts the variants side by side)"
          sweep bad/race_two_runners.txt -o @DIR@/sweep --speeds 10,12)
cli_error(sweep.both "hashire: error: --speeds excludes --distances" ${sw} --speeds 8 --distances 1)
cli_error(sweep.step_zero "hashire: error: --speeds: STEP must be more than 0 (got '8:20:0')" ${sw} --speeds 8:20:0)
cli_error(sweep.last_before_first "hashire: error: --speeds: LAST must not be less than FIRST (got '20:8:2')" ${sw} --speeds 20:8:2)
cli_error(sweep.too_many "hashire: error: --speeds: that is 1993 variants; the limit is 200 (got '8:2000:1')" ${sw} --speeds 8:2000:1)
cli_error(sweep.list_not_numbers "hashire: error: --speeds: expected FIRST:LAST:STEP, e.g. 8:20:2, or a list 9,12.5,16 (got '8,x')" ${sw} --speeds 8,x)
cli_error(sweep.nan_in_range "hashire: error: --speeds: expected FIRST:LAST:STEP, e.g. 8:20:2, or a list 9,12.5,16 (got '8:nan:1')" ${sw} --speeds 8:nan:1)
cli_error(sweep.distances_without_jump "hashire: error: ${stop}: --distances: the script never jumps (no 跳躍), so its distance changes nothing"
          ${sw} --distances 1)
cli_error(sweep.distances_fixed_by_a_jump "hashire: error: bad/sweep_jump_own_distance.txt:3: --distances: '1.5跳躍' gives its own distance, which the sweep would not change (write 跳躍 without one)"
          sweep bad/sweep_jump_own_distance.txt -o @DIR@/sweep --distances 1:2:0.5)
cli_error(sweep.speeds_fixed_by_a_command "hashire: error: bad/sweep_speed_set.txt:3: --speeds: 'run at 12 km/h' sets its own speed, which the sweep would not change (use the speed setting)"
          sweep bad/sweep_speed_set.txt -o @DIR@/sweep --speeds 10,14)
cli_error(sweep.duplicate_value "hashire: error: --speeds: lists 10 twice: each variant is one film (got '10,12,10')" ${sw} --speeds 10,12,10)
cli_error(sweep.shutter_400 "hashire: error: --shutter: must be from 0 to 360 degrees (got 400)" ${sw} --speeds 10 --shutter 400)
cli_error(sweep.sheet_columns_zero "hashire: error: --sheet-columns: must be from 1 to 64 (got 0)" ${sw} --speeds 10 --sheet-columns 0)
cli_error(sweep.spp_70000 "hashire: error: spp: must be in [1, 65536] (got 70000)" ${sw} --speeds 10 --spp 70000)
cli_error(sweep.bad_script "hashire: error: bad/script_fps_zero.txt:1:7: fps: expected a number from 1 to 240 frames per second (got '0')"
          sweep bad/script_fps_zero.txt -o @DIR@/sweep --speeds 10)
cli_error(sweep.output_parent_is_a_file "hashire: error: bad/empty.json/sweep: 'bad/empty.json' is a file, not a folder"
          sweep ${stop} -o bad/empty.json/sweep --speeds 10)
cli_error(sweep.output_is_file "hashire: error: bad/empty.json: is a file, not a folder" sweep ${stop} -o bad/empty.json --speeds 10)
cli_error(sweep.output_unwritable "hashire: error: /proc/sys/sweep: cannot create output folder '/proc/sys/sweep': No such file or directory" sweep ${stop} -o /proc/sys/sweep --speeds 10)

# ---- the command line itself -----------------------------------------------------------------------------
cli_error(main.no_subcommand "hashire: error: A subcommand is required")
cli_error(main.unknown_option "hashire: error: unknown option '--frobnicate' (before a subcommand, only --help and --version; a subcommand's options come after it)" --frobnicate)
cli_error(main.option_before_subcommand "hashire: error: unknown option '--threads' (before a subcommand, only --help and --version; a subcommand's options come after it)"
          --threads=2 render ${stop} -o "@DIR@/f.####.exr")
cli_error(main.unknown_subcommand "hashire: error: unknown subcommand 'paint' (known: render-geometry, bench, fit, sample, plan, render, export, sweep, analyze, live)" paint)

# Files and folders in the wrong place.
script_error(script_is_folder "hashire: error: bad: is a folder, not a file" bad)
script_error(script_invalid_utf8 "hashire: error: bad/script_invalid_utf8.txt:2:6: invalid UTF-8 (byte 0xFF)" bad/script_invalid_utf8.txt)
cli_error(render_geometry.scene_is_folder "hashire: error: bad: is a folder, not a file" render-geometry bad -o @OUT@)
cli_error(bench.scene_is_folder "hashire: error: bad: is a folder, not a file" bench --scene bad)
cli_error(fit.clip_is_folder "hashire: error: bad/mocap_clip_is_folder/sub: is a folder, not a file" fit bad/mocap_clip_is_folder -o @DIR@)
cli_error(fit.manifest_syntax "hashire: error: bad/mocap_manifest_syntax/clips.json:2:47: invalid JSON: syntax error while parsing value - unexpected ']'; expected '[', '{', or a literal"
          fit bad/mocap_manifest_syntax -o @DIR@)
cli_error(fit.manifest_empty "hashire: error: bad/mocap_manifest_empty/clips.json:1:1: invalid JSON: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal"
          fit bad/mocap_manifest_empty -o @DIR@)
cli_error(fit.output_is_file "hashire: error: bad/empty.json: is a file, not a folder" fit ${PROJECT_SOURCE_DIR}/motion/mocap/cmu -o bad/empty.json)
cli_error(render.output_folder_is_file "hashire: error: bad/empty.json/f.0000.exr: 'bad/empty.json' is a file, not a folder"
          render ${stop} -o "bad/empty.json/f.####.exr")
cli_error(export.geometry_is_folder "hashire: error: bad: is a folder: give a file name" export ${stop} --geometry bad)
cli_error(render.pattern_without_extension "hashire: error: @DIR@/f.####: the pattern needs an image extension after the frame number, like run.####.exr"
          render ${stop} -o "@DIR@/f.####")
cli_error(render.burn_in_font_without_burn_in "hashire: error: --burn-in-font requires --burn-in" render ${stop} -o "@DIR@/f.####.exr" --burn-in-font no/such.ttf)
cli_error(sweep.frames_backwards "hashire: error: --frames: expected A-B with 0 <= A <= B (got '5-2')" sweep ${stop} -o @DIR@/sweep --speeds 10 --frames 5-2)
cli_error(sample.seconds_nan "hashire: error: --seconds: must be in (0, 3600] (got nan)" sample --run 13 --seconds nan)
cli_error(render_geometry.seed_negative "hashire: error: --seed: must be a whole number >= 0" render-geometry ${pose} -o @OUT@ --seed -1)

# The corpus, one test per group (plan, render, export, ...), each group in one process.
add_executable(corpus_runner corpus_runner.cpp)
target_link_libraries(corpus_runner PRIVATE hashire_cli hashire_warnings)
get_property(groups GLOBAL PROPERTY hashire_cli_error_groups)
foreach(group IN LISTS groups)
  add_test(NAME cli.corpus.${group} COMMAND corpus_runner ${corpus_manifest} ${group} WORKING_DIRECTORY ${cli_dir})
endforeach()

# Every case is in docs/bad-input.md's tables.
get_property(cases GLOBAL PROPERTY hashire_cli_error_cases)
add_test(NAME cli.corpus_is_documented
         COMMAND ${CMAKE_COMMAND} "-DCASES=${cases}" -DDOC=${PROJECT_SOURCE_DIR}/docs/bad-input.md -P ${cli_dir}/expect_documented.cmake)

# ---- success cases ---------------------------------------------------------------------------------------
set(ok_dir ${CMAKE_CURRENT_BINARY_DIR}/ok)
file(MAKE_DIRECTORY ${ok_dir})
cli_success(render_geometry_exr_png "${ok_dir}/pose.exr;${ok_dir}/pose.png"
            render-geometry ${pose} -o ${ok_dir}/pose.exr -o ${ok_dir}/pose.png ${small})
cli_success(render_geometry_jpg_tif "${ok_dir}/pose.jpg;${ok_dir}/pose.tif"
            render-geometry ${pose} -o ${ok_dir}/pose.jpg -o ${ok_dir}/pose.tif ${small} --float)
# One frame of a script, EXR with PNG beside it, and the resolved settings beside the sequence.
cli_success(render_one_frame "${ok_dir}/run.0072.exr;${ok_dir}/run.0072.png"
            render ${stop} -o "${ok_dir}/run.####.exr" --png --frames 72-72 --width 32 --height 18 --spp 1 -q)
# The summary names the file of the pattern given (the EXR), not the PNG written beside it.
add_test(NAME cli.ok.render_summary_names_the_pattern_given
         COMMAND $<TARGET_FILE:hashire> render ${stop} -o "${ok_dir}/summary.####.exr" --png --frames 3-3 --width 32 --height 18 --spp 1)
set_tests_properties(cli.ok.render_summary_names_the_pattern_given PROPERTIES PASS_REGULAR_EXPRESSION "rendered 1 of frames 3-3 [^\n]*: [^\n]*/summary\.0003\.exr\n$")
# More chunks than frames: an empty chunk is not an error.
add_test(NAME cli.ok.render_empty_chunk
         COMMAND $<TARGET_FILE:hashire> render ${stop} -o "${ok_dir}/chunk.####.png" --frames 0-2 --chunk 0/4 --width 32 --height 18 --spp 1)
set_tests_properties(cli.ok.render_empty_chunk PROPERTIES PASS_REGULAR_EXPRESSION "^chunk 0/4 has no frames\n$")

# Output folders that do not exist are made, with the folders above them, by every command that
# writes (as Blender does): render (frames, sidecar and movie), render-geometry, export, sweep, fit.
add_test(NAME cli.ok.output_folders_are_created
         COMMAND ${CMAKE_COMMAND} -DHASHIRE=$<TARGET_FILE:hashire> -DROOT=${CMAKE_CURRENT_BINARY_DIR}/created -DSTOP=${stop} -DPOSE=${pose}
                 -DCMU=${cmu} -DFFMPEG=${FFMPEG} -P ${cli_dir}/expect_created.cmake)

# sample's CSV: a header, the requested frames, and clamping with a warning.
add_test(NAME cli.ok.sample_csv COMMAND $<TARGET_FILE:hashire> sample --run 13 --seconds 1 --fps 10 --csv)
set_tests_properties(cli.ok.sample_csv PROPERTIES PASS_REGULAR_EXPRESSION
  "^t,head,neck,trunk,upper_arm,forearm,thigh,shank,foot,root_x,root_y\n0\\.0000,.*\n0\\.9000,[^\n]*\n1\\.0000,[^\n]*\n$")
add_test(NAME cli.ok.sample_clamps_with_warning COMMAND $<TARGET_FILE:hashire> sample --run 40 --seconds 0.1)
set_tests_properties(cli.ok.sample_clamps_with_warning PROPERTIES PASS_REGULAR_EXPRESSION
  "hashire: warning: speed 40 km/h is outside the model's valid range \\[[0-9.]+, [0-9.]+\\]; using [0-9.]+")

add_test(NAME cli.ok.plan_command_json COMMAND $<TARGET_FILE:hashire> plan --command 045右折 --json)
set_tests_properties(cli.ok.plan_command_json PROPERTIES PASS_REGULAR_EXPRESSION
  "^{\"input\":\"045右折\",\"events\":\\[{\"line\":0,\"time_s\":0.0,\"input\":\"045右折\",\"command\":\"turn\",\"degrees\":-45.0,\"canonical\":\"045右折\"}\\]}\n$")
add_test(NAME cli.ok.plan_script_json COMMAND $<TARGET_FILE:hashire> plan ${PROJECT_SOURCE_DIR}/scenes/commands/jump.txt --json)
set_tests_properties(cli.ok.plan_script_json PROPERTIES PASS_REGULAR_EXPRESSION
  "^{\"fps\":24.0,\"duration_s\":[0-9.]+,\"events\":\\[{\"line\":3,\"time_s\":0.0,\"input\":\"跳躍\",\"command\":\"jump\",\"canonical\":\"跳躍\"},.*\"warnings\":\\[.*\\],\"frames\":\\[{\"frame\":0,\"time_s\":0.0,\"state\":\"jumping\",\"speed_kmh\":0.0,\"heading_deg\":0.0,\"root\":\\[.*\\],\"angles_deg\":{\"head\":.*,\"foot\":[-0-9.e]+}}.*\\]}\n$")
