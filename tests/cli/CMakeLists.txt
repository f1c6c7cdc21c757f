# CLI tests on exact messages (ozz style): each bad input must print one exact line, exit 2 and leave
# no output. The commands run from this folder so that paths in messages are short and stable.
find_program(IINFO iinfo REQUIRED)
set(cli_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(out_root ${CMAKE_CURRENT_BINARY_DIR}/out)

function(cli_error name expect)
  set(out ${out_root}/${name}/image.exr)
  string(REPLACE "@OUT@" "${out}" args "${ARGN}")
  add_test(NAME cli.error.${name}
           COMMAND ${CMAKE_COMMAND} -DHASHIRE=$<TARGET_FILE:hashire> "-DARGS=${args}" "-DEXPECT=${expect}"
                   -DOUTPUT=${out} -DWORKDIR=${cli_dir} -P ${cli_dir}/expect_error.cmake)
endfunction()

function(cli_success name files)
  add_test(NAME cli.ok.${name}
           COMMAND ${CMAKE_COMMAND} -DHASHIRE=$<TARGET_FILE:hashire> "-DARGS=${ARGN}" "-DFILES=${files}"
                   -DIINFO=${IINFO} -DWORKDIR=${cli_dir} -P ${cli_dir}/expect_success.cmake)
endfunction()

set(pose ${PROJECT_SOURCE_DIR}/scenes/bench/pose.json)
set(small --width 64 --height 36 --spp 2)

cli_error(missing_file "hashire: error: no/such.json: cannot open file" render-geometry no/such.json -o @OUT@)
cli_error(empty_file "hashire: error: bad/empty.json:1:1: invalid JSON: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal"
          render-geometry bad/empty.json -o @OUT@)
cli_error(syntax "hashire: error: bad/syntax.json:3:23: invalid JSON: syntax error while parsing object - unexpected string literal; expected '}'"
          render-geometry bad/syntax.json -o @OUT@)
cli_error(nan_radius "hashire: error: bad/nan_radius.json:3:48: invalid JSON: syntax error while parsing value - invalid literal"
          render-geometry bad/nan_radius.json -o @OUT@)
cli_error(huge_coordinate "hashire: error: bad/huge_coordinate.json:2:30: invalid JSON: number 1e400 is out of range"
          render-geometry bad/huge_coordinate.json -o @OUT@)
cli_error(negative_radius "hashire: error: bad/negative_radius.json: capsules[1].radius: must be a finite number > 0 (got -0.05)"
          render-geometry bad/negative_radius.json -o @OUT@)
cli_error(unknown_field "hashire: error: bad/unknown_field.json: spheres[0].colour: unknown field (expected one of: name, center, radius, material)"
          render-geometry bad/unknown_field.json -o @OUT@)
cli_error(unknown_material "hashire: error: bad/unknown_material.json: spheres[0].material: unknown material 'chrome' (known: body, hair, shirt, shoe, shorts, skin, white)"
          render-geometry bad/unknown_material.json -o @OUT@)
cli_error(zero_width "hashire: error: width: must be in [1, 16384] (got 0)" render-geometry ${pose} -o @OUT@ --width 0)
cli_error(absurd_resolution "hashire: error: resolution: 16000x16000 needs about 24.6 GB of image memory; the limit is 4.0 GB"
          render-geometry ${pose} -o @OUT@ --width 16000 --height 16000)
cli_error(zero_spp "hashire: error: spp: must be in [1, 65536] (got 0)" render-geometry ${pose} -o @OUT@ --spp 0)
cli_error(negative_bounces "hashire: error: bounces: must be in [0, 64] (got -1)" render-geometry ${pose} -o @OUT@ --bounces -1)
cli_error(width_not_a_number "hashire: error: Could not convert: --width = abc" render-geometry ${pose} -o @OUT@ --width abc)
cli_error(exposure_nan "hashire: error: exposure: must be a finite number of stops in [-20, 20] (got nan)" render-geometry ${pose} -o @OUT@ --exposure nan)
cli_error(missing_folder "hashire: error: no-such-folder/x.exr: output folder 'no-such-folder' does not exist"
          render-geometry ${pose} -o no-such-folder/x.exr)
cli_error(unknown_extension "hashire: error: image.xyz: no image format writes '.xyz' files" render-geometry ${pose} -o image.xyz)
cli_error(no_extension "hashire: error: image: output needs a file name with an image extension (.exr, .png, .jpg, .tif)"
          render-geometry ${pose} -o image)
cli_error(output_is_folder "hashire: error: bad.exr: output path is a folder" render-geometry ${pose} -o bad.exr)
cli_error(no_output "hashire: error: --output is required" render-geometry ${pose})
cli_error(unknown_option "hashire: error: The following argument was not expected: --fast" render-geometry ${pose} -o @OUT@ --fast)
cli_error(no_subcommand "hashire: error: A subcommand is required")
cli_error(bench_missing_scene "hashire: error: nothing.json: cannot open file" bench --scene nothing.json)

set(ok_dir ${CMAKE_CURRENT_BINARY_DIR}/ok)
file(MAKE_DIRECTORY ${ok_dir})
cli_success(render_geometry_exr_png "${ok_dir}/pose.exr;${ok_dir}/pose.png"
            render-geometry ${pose} -o ${ok_dir}/pose.exr -o ${ok_dir}/pose.png ${small})
cli_success(render_geometry_jpg_tif "${ok_dir}/pose.jpg;${ok_dir}/pose.tif"
            render-geometry ${pose} -o ${ok_dir}/pose.jpg -o ${ok_dir}/pose.tif ${small} --float)

# fit and sample
set(scratch ${CMAKE_CURRENT_BINARY_DIR})
cli_error(fit_no_manifest "hashire: error: bad/mocap_no_manifest/clips.json: missing: the folder needs a clips.json listing its runs and jumps"
          fit bad/mocap_no_manifest -o ${scratch})
cli_error(fit_bad_kind "hashire: error: bad/mocap_bad_kind/clips.json: clips[0].kind: expected \"run\" or \"jump\", found \"sprint\""
          fit bad/mocap_bad_kind -o ${scratch})
cli_error(fit_malformed_bvh "hashire: error: bad/mocap_bad_bvh/run.bvh:5:63: unknown channel 'Wrotation' (expected X/Y/Z position or rotation)"
          fit bad/mocap_bad_bvh -o ${scratch})
cli_error(fit_missing_folder "hashire: error: nowhere: not a folder" fit nowhere -o ${scratch})
cli_error(sample_both "hashire: error: --run excludes --jump" sample --run 13 --jump 1)
cli_error(sample_neither "hashire: error: give exactly one of --run KMH or --jump METRES" sample)
cli_error(sample_zero_fps "hashire: error: --fps: must be in (0, 1000] (got 0)" sample --run 13 --fps 0)
cli_error(sample_nan_speed "hashire: error: --run: must be a finite number" sample --run nan)
cli_error(sample_unknown_form "hashire: error: --form: expected sine (the paper's model) or fourier, got 'cubic'" sample --run 13 --form cubic)
cli_error(sample_missing_models "hashire: error: nowhere/running_sine.json: cannot open file" sample --run 13 --models nowhere)
cli_error(sample_body_height "hashire: error: body_height: must be between 0.5 and 2.5 m (got 3)" sample --jump 1 --body-height 3)

# sample's CSV: a header, the requested frames, and clamping with a warning.
add_test(NAME cli.ok.sample_csv COMMAND $<TARGET_FILE:hashire> sample --run 13 --seconds 1 --fps 10 --csv)
set_tests_properties(cli.ok.sample_csv PROPERTIES PASS_REGULAR_EXPRESSION
  "^t,head,neck,trunk,upper_arm,forearm,thigh,shank,foot,root_x,root_y\n0\\.0000,.*\n0\\.9000,[^\n]*\n1\\.0000,[^\n]*\n$")
add_test(NAME cli.ok.sample_clamps_with_warning COMMAND $<TARGET_FILE:hashire> sample --run 40 --seconds 0.1)
set_tests_properties(cli.ok.sample_clamps_with_warning PROPERTIES PASS_REGULAR_EXPRESSION
  "hashire: warning: speed 40 km/h is outside the model's valid range \\[[0-9.]+, [0-9.]+\\]; using [0-9.]+")

# plan
cli_error(plan_bad_setting "hashire: error: bad/script_bad_setting.txt:2:1: unknown setting 'colour' (known: body_height, camera, camera_azimuth, camera_elevation, camera_view_height, duration, fps, jump_distance, model, seed, speed)"
          plan bad/script_bad_setting.txt --json)
cli_error(plan_out_of_order "hashire: error: bad/script_out_of_order.txt:3:1: time 1 is not after the previous command's 2"
          plan bad/script_out_of_order.txt --json)
cli_error(plan_bad_command "hashire: error: --command: '045加速': an angle goes with 右折 or 左折, not 加速 (did you mean 045右折, 045左折 or 加速?)"
          plan --command 045加速 --json)
cli_error(plan_missing_script "hashire: error: nowhere.txt: cannot open file" plan nowhere.txt --json)

# export
set(demo ${PROJECT_SOURCE_DIR}/scenes/demo.txt)
cli_error(export_no_output "hashire: error: give --geometry OUT.json, --bvh OUT.bvh or both" export ${demo})
cli_error(export_bvh_missing_folder "hashire: error: no-such-folder/x.bvh: folder 'no-such-folder' does not exist"
          export ${demo} --bvh no-such-folder/x.bvh)
cli_error(export_bvh_missing_script "hashire: error: nowhere.txt: cannot open file" export nowhere.txt --bvh @OUT@)
cli_error(export_bvh_with_time "hashire: error: --time: applies only to --geometry (a BVH holds every frame)"
          export ${demo} --bvh @OUT@ --time 2)
# Two outputs, the second unwritable: neither is written.
cli_error(export_geometry_ok_bvh_not "hashire: error: no-such-folder/x.bvh: folder 'no-such-folder' does not exist"
          export ${demo} --geometry @OUT@ --bvh no-such-folder/x.bvh)
add_test(NAME cli.ok.plan_command_json COMMAND $<TARGET_FILE:hashire> plan --command 045右折 --json)
set_tests_properties(cli.ok.plan_command_json PROPERTIES PASS_REGULAR_EXPRESSION
  "^{\"input\":\"045右折\",\"events\":\\[{\"line\":0,\"time_s\":0.0,\"input\":\"045右折\",\"command\":\"turn\",\"degrees\":-45.0,\"canonical\":\"045右折\"}\\]}\n$")
add_test(NAME cli.ok.plan_script_json COMMAND $<TARGET_FILE:hashire> plan ${PROJECT_SOURCE_DIR}/scenes/commands/jump.txt --json)
set_tests_properties(cli.ok.plan_script_json PROPERTIES PASS_REGULAR_EXPRESSION
  "^{\"fps\":24.0,\"duration_s\":[0-9.]+,\"events\":\\[{\"line\":3,\"time_s\":0.0,\"input\":\"跳躍\",\"command\":\"jump\",\"canonical\":\"跳躍\"},.*\"warnings\":\\[.*\\],\"frames\":\\[{\"frame\":0,\"time_s\":0.0,\"state\":\"jumping\",\"speed_kmh\":0.0,\"heading_deg\":0.0,\"root\":\\[.*\\],\"angles_deg\":{\"head\":.*,\"foot\":[-0-9.e]+}}.*\\]}\n$")
