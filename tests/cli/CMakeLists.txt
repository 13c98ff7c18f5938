# End-to-end checks of the mppi_vs_sim command line.
set(sim $<TARGET_FILE:mppi_vs_sim_exe>)
set(task113 --init 0.44 -0.23 -1.35 10.95 -20.48 -50.15)

add_test(NAME cli.help COMMAND ${sim} --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "--summary-json")

add_test(NAME cli.task113_cibvs_converges COMMAND ${sim} --scheme c-ibvs --case 0 --lambda 0.5 ${task113}
                                                  --summary-json -)
set_tests_properties(cli.task113_cibvs_converges PROPERTIES
  PASS_REGULAR_EXPRESSION "\"converged\":true.*\"r_jl\":0.*\"success\":true")

add_test(NAME cli.task45_cibvs_joint_limit COMMAND ${sim} --scheme c-ibvs
                                                   --init 0.115 -0.197 -1.311 1.67 -19.58 -109.34)
set_tests_properties(cli.task45_cibvs_joint_limit PROPERTIES PASS_REGULAR_EXPRESSION "\"r_jl\":1")

# A bad command line: exit code 2 and the message the user reads (a fixed
# string, not a pattern).
function(cli_bad exe name message)
  add_test(NAME cli.${name} COMMAND sh -c
    "msg=$1; shift; out=$(\"$0\" \"$@\" 2>&1); rc=$?; printf '%s\\n' \"$out\"; test $rc -eq 2 && printf '%s' \"$out\" | grep -qF -- \"$msg\""
    ${exe} "${message}" ${ARGN})
endfunction()

cli_bad(${sim} bad_scheme "--scheme expects c-ibvs, c-3dvs, c-pbvs, mppi-ibvs, mppi-3dvs or mppi-pbvs" --scheme nope ${task113})
cli_bad(${sim} no_init "--init is required" --scheme c-ibvs)
cli_bad(${sim} no_scheme "--scheme is required" ${task113})
cli_bad(${sim} init_two_numbers "--init expects 6 numbers: tx ty tz [m] tux tuy tuz [deg]" --scheme c-ibvs --init 1 2)
cli_bad(${sim} init_seven_numbers "unknown argument '7'" --scheme c-ibvs --init 1 2 3 4 5 6 7)
cli_bad(${sim} negative_lambda "--lambda expects a number > 0" --scheme c-ibvs --lambda -1 ${task113})
cli_bad(${sim} lambda_without_value "--lambda expects a number > 0" --scheme c-ibvs ${task113} --lambda)
cli_bad(${sim} lambda_overflows "--lambda expects a number > 0" --scheme c-ibvs ${task113} --lambda 1e999)
cli_bad(${sim} case_7 "--case expects 0, 1, 2 or 3" --scheme c-ibvs --case 7 ${task113})
cli_bad(${sim} unknown_flag "unknown argument '--bogus'" --scheme c-ibvs ${task113} --bogus 3)
cli_bad(${sim} unreachable_pose "initial pose is outside the Afma6 joint limits" --scheme c-ibvs --init 0 0 5 0 0 0)
cli_bad(${sim} depth_exact "--depth expects estimated or true" --scheme c-ibvs --depth exact ${task113})
cli_bad(${sim} depth_for_pbvs "--depth applies to c-ibvs only" --scheme c-pbvs --depth true ${task113})
cli_bad(${sim} calib_three "--calib expects 5 numbers" --scheme c-ibvs --calib 1 2 3 ${task113})
cli_bad(${sim} seed_negative "--seed expects a non-negative integer" --scheme c-ibvs --seed -1 ${task113})
cli_bad(${sim} profile_unknown "--profile expects default or paper" --scheme mppi-ibvs ${task113} --profile nope)
cli_bad(${sim} profile_without_value "--profile expects default or paper" --scheme mppi-ibvs ${task113} --profile)
cli_bad(${sim} summary_without_file "--summary-json expects a file name or -" --scheme c-ibvs ${task113} --summary-json)

add_test(NAME cli.trajectory_csv COMMAND sh -c
  "\"$0\" --scheme c-pbvs --duration 1 --init 0.44 -0.23 -1.35 10.95 -20.48 -50.15 --trajectory \"$1\" >/dev/null && test $(wc -l < \"$1\") -eq 51 && head -1 \"$1\" | grep -q '^t,q0'"
  ${sim} ${CMAKE_CURRENT_BINARY_DIR}/traj.csv)

# MPPI: a short run on a small compiled configuration; an unsupported K x T
# names the compiled ones.
add_test(NAME cli.mppi_small_run COMMAND ${sim} --scheme mppi-ibvs --samples 32 --horizon 20 --duration 0.5 ${task113})
set_tests_properties(cli.mppi_small_run PROPERTIES PASS_REGULAR_EXPRESSION "\"scheme\":\"mppi-ibvs\".*\"steps\":25")
add_test(NAME cli.mppi_unsupported_size COMMAND sh -c "\"$0\" --scheme mppi-ibvs --samples 33 --horizon 20 --init 0.44 -0.23 -1.35 10.95 -20.48 -50.15 2>&1; echo exit=$?" ${sim})
set_tests_properties(cli.mppi_unsupported_size PROPERTIES PASS_REGULAR_EXPRESSION "compiled \\(K x T\\):.*2000x175.*exit=2")
# --sigma-reading must reach the controller: the two readings give different runs.
add_test(NAME cli.mppi_sigma_reading_takes_effect COMMAND sh -c
  "e() { \"$0\" \"$@\" | grep -o 'final_translation_error_m[^,]*'; }; a=$(e \"$@\"); b=$(e \"$@\" --sigma-reading variance); c=$(e \"$@\"); test -n \"$a\" && test -n \"$b\" && test \"$a\" = \"$c\" && test \"$a\" != \"$b\""
  ${sim} --scheme mppi-3dvs --samples 32 --horizon 20 --duration 0.4 ${task113})
cli_bad(${sim} mppi_threads_5 "--threads expects 1, 2, 3 or 4" --scheme mppi-ibvs ${task113} --threads 5)
cli_bad(${sim} mppi_visibility_eq19 "--visibility expects none, eq17 or eq18" --scheme mppi-ibvs ${task113} --visibility eq19)
cli_bad(${sim} mppi_sigma_three "--sigma expects 6 numbers in (0, 100]" --scheme mppi-ibvs ${task113} --sigma 1 2 3)
cli_bad(${sim} mppi_sigma_zero "--sigma expects 6 numbers in (0, 100]" --scheme mppi-ibvs ${task113} --sigma 0 1 1 1 1 1)
cli_bad(${sim} mppi_sigma_reading "--sigma-reading expects std-cost, std or variance" --scheme mppi-ibvs ${task113}
        --sigma-reading half)
cli_bad(${sim} mppi_vmax_0 "--vmax expects a number > 0" --scheme mppi-ibvs ${task113} --vmax 0)
cli_bad(${sim} mppi_weighting "--weighting expects whole or cost-to-go" --scheme mppi-ibvs ${task113} --weighting best)
cli_bad(${sim} mppi_lambda_range "--lambda-range expects 0 < LO <= HI" --scheme mppi-ibvs ${task113} --lambda-range 2 1)
cli_bad(${sim} mppi_occlude_5 "--occlude expects POINTS (digits 1..4, e.g. 1 or 12) START DURATION [s]"
        --scheme mppi-ibvs ${task113} --occlude 5 1 1)
cli_bad(${sim} mppi_occlude_12345 "--occlude expects POINTS (digits 1..4, e.g. 1 or 12) START DURATION [s]"
        --scheme mppi-ibvs ${task113} --occlude 12345 1 1)
cli_bad(${sim} prediction_bounds "--prediction-bounds expects BRIDGE [0, 1] HIDDEN [0, 10] [s]" --scheme mppi-ibvs
        ${task113} --prediction-bounds 2 1)
cli_bad(${sim} gate_negative "--gate expects a radius in [0, 1e4] px (0: no gate)" --scheme mppi-ibvs ${task113}
        --gate -1)
cli_bad(${sim} max_frame_age "--max-frame-age expects [0, 0.3] s (0: no bound)" --scheme mppi-ibvs ${task113}
        --max-frame-age 0.5)
cli_bad(${sim} actuator_lag "--actuator-lag expects a time constant in [0, 1] s (0: none)" --scheme mppi-ibvs
        ${task113} --actuator-lag -0.1)
cli_bad(${sim} accel_max "--accel-max expects A [m/s^2] W [rad/s^2], both > 0" --scheme mppi-ibvs ${task113}
        --accel-max 0 1)
# A later flag overrides an earlier one, and a profile is applied before
# every flag wherever it stands: the same run, the same summary.
add_test(NAME cli.mppi_flags_in_command_line_order_and_profile_first COMMAND sh -c
  "s() { \"$0\" --scheme mppi-ibvs --samples 32 --horizon 20 --duration 0.3 $1 --init 0.44 -0.23 -1.35 10.95 -20.48 -50.15 | sed 's/,\"max_compute_ms\":[^,]*//'; }; a=$(s '--profile default --no-antithetic'); b=$(s '--antithetic --no-antithetic --profile default'); c=$(s '--profile default'); test -n \"$a\" && test -n \"$c\" && test \"$a\" = \"$b\" && test \"$a\" != \"$c\""
  ${sim})

# mppi_vs_campaign: a smoke campaign end to end, sharded and merged with GNU
# parallel; --help; bad arguments exit 2.
set(campaign $<TARGET_FILE:mppi_vs_campaign>)
add_test(NAME cli.campaign_smoke_two_shards_merge_to_the_single_run
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/smoke_campaign.sh ${campaign} ${CMAKE_CURRENT_BINARY_DIR}/smoke_campaign)
add_test(NAME cli.campaign_help COMMAND ${campaign} --help)
set_tests_properties(cli.campaign_help PROPERTIES PASS_REGULAR_EXPRESSION "--shard i/N.*Early stop.*Slurm")
cli_bad(${campaign} campaign_shard_3_of_2 "--shard expects i/N with 1 <= i <= N" --shard 3/2)
cli_bad(${campaign} campaign_shard_0_of_2 "--shard expects i/N with 1 <= i <= N" --shard 0/2)
cli_bad(${campaign} campaign_tests_99 "--tests: not a set of ids in 1..28" --tests 99)
cli_bad(${campaign} campaign_poses_0 "--poses: not a set of ids in 1..120" --poses 0)
cli_bad(${campaign} campaign_jobs_0 "--jobs expects 1..1024" --jobs 0)
cli_bad(${campaign} campaign_report_without_out "--report needs --out (the report is made from that file)" --report x.md)
cli_bad(${campaign} campaign_merge_without_files "--merge needs --report FILE and at least one JSON-line file" --merge
        --report x.md)
cli_bad(${campaign} campaign_extra_bad_scheme "tests.csv:7: --scheme expects c-ibvs" --extra "--scheme nope")
cli_bad(${campaign} campaign_extra_quote "--extra flags may not hold" --extra "a\"b")
cli_bad(${campaign} campaign_extra_without_value "--extra expects a value" --extra)
cli_bad(${campaign} campaign_out_without_value "--out expects a value" --out)
cli_bad(${campaign} campaign_hold_negative "--hold expects seconds in [0, 1e4]" --hold -1)
cli_bad(${campaign} campaign_unknown_flag "unknown argument '--frobnicate'" --frobnicate)
cli_bad(${campaign} campaign_stray_word "unknown argument 'stray'" stray)

# --out-of-image: with stop (the paper's rule) a point that leaves the image
# ends the episode; with continue it runs its whole duration (30 s: 1500
# periods) and still counts the point. C-IBVS on task #113 with the depths at
# start three times too large loses a point.
add_test(NAME cli.out_of_image_stop_ends_the_episode_continue_counts_and_goes_on COMMAND sh -c
  "s() { \"$0\" --scheme c-ibvs --depth-offset 2 --duration 30 --out-of-image $1 --init 0.44 -0.23 -1.35 10.95 -20.48 -50.15; }; a=$(s stop); b=$(s continue); n() { printf '%s' \"$1\" | grep -o \"\\\"$2\\\":[0-9]*\" | cut -d: -f2; }; test $(n \"$a\" points_out) -ge 1 && test $(n \"$a\" steps) -lt 1500 && test $(n \"$b\" points_out) -ge $(n \"$a\" points_out) && test $(n \"$b\" steps) -eq 1500"
  ${sim})
# --depth-offset 0 is the default run; another offset changes it (and -.5
# is -0.5, a number, not a flag).
add_test(NAME cli.depth_offset_scales_the_depths_at_start COMMAND sh -c
  "s() { \"$0\" --scheme mppi-ibvs --samples 32 --horizon 20 --duration 0.5 $1 --init 0.44 -0.23 -1.35 10.95 -20.48 -50.15 | sed 's/,\"max_compute_ms\":[^,]*//'; }; a=$(s ''); b=$(s '--depth-offset 0'); c=$(s '--depth-offset -0.5'); e=$(s '--depth-offset -.5'); test -n \"$a\" && test -n \"$c\" && test \"$a\" = \"$b\" && test \"$a\" != \"$c\" && test \"$c\" = \"$e\""
  ${sim})
cli_bad(${sim} depth_offset_for_pbvs "--depth-offset applies to the estimated depths of c-ibvs and mppi-ibvs" --scheme c-pbvs
        --depth-offset 0.5 ${task113})
cli_bad(${sim} depth_offset_minus_one "--depth-offset expects a relative offset in (-1, 10]" --scheme c-ibvs
        --depth-offset -1 ${task113})
cli_bad(${sim} w2_zero "--w2 expects a weight in (0, 1e6]" --scheme mppi-pbvs --w2 0 ${task113})
cli_bad(${sim} out_of_image_later "--out-of-image expects stop or continue" --scheme c-ibvs --out-of-image later ${task113})
# --w1 and --w2 reach MPPI-PBVS eq. 18: Table I's values are the default run.
add_test(NAME cli.pbvs_eq18_weights_take_effect COMMAND sh -c
  "s() { \"$0\" --scheme mppi-pbvs --visibility eq18 --samples 32 --horizon 20 --duration 0.5 $1 --init 0.44 -0.23 -1.35 10.95 -20.48 -50.15 | sed 's/,\"max_compute_ms\":[^,]*//'; }; a=$(s ''); b=$(s '--w1 35 --w2 150'); c=$(s '--w2 1'); d=$(s '--w1 1'); test -n \"$a\" && test -n \"$c\" && test -n \"$d\" && test \"$a\" = \"$b\" && test \"$a\" != \"$c\" && test \"$a\" != \"$d\""
  ${sim})

# mppi_vs_plot: a task's five figures, and an overlay of two runs that names
# each run once in the legend and draws each run's four points.
set(plot $<TARGET_FILE:mppi_vs_plot>)
add_test(NAME cli.plot_task_and_overlay COMMAND sh -c
  "d=$2; mkdir -p $d && \"$0\" --scheme c-ibvs --duration 1 --init 0.44 -0.23 -1.35 10.95 -20.48 -50.15 --trajectory $d/a.csv >/dev/null && \"$0\" --scheme c-ibvs --duration 1 --depth-offset 1 --init 0.44 -0.23 -1.35 10.95 -20.48 -50.15 --trajectory $d/b.csv >/dev/null && \"$1\" task $d/a.csv $d/t && for f in image camera3d velocity pose error; do test -s $d/t-$f.svg || exit 1; done && \"$1\" overlay $d/o \"run A=$d/a.csv\" \"run B=$d/b.csv\" && test $(grep -c '>run A<' $d/o-image.svg) -eq 1 && test $(grep -c '>run B<' $d/o-camera3d.svg) -eq 1 && test $(grep -c '<polyline' $d/o-image.svg) -eq 12"
  ${sim} ${plot} ${CMAKE_CURRENT_BINARY_DIR}/plot)
# histogram --by-file: one histogram per file (the trials of one test, run with
# different --extra flags, which one report refuses to mix), named by the file
# and counting only its successful episodes.
set(trials ${CMAKE_CURRENT_SOURCE_DIR}/data/trial-seed2.jsonl ${CMAKE_CURRENT_SOURCE_DIR}/data/trial-seed3.jsonl)
add_test(NAME cli.plot_histogram_by_file COMMAND sh -c
  "d=$1; shift; mkdir -p $d && \"$0\" histogram --by-file $d/h \"$@\" && grep -q '(2 successful episodes)' $d/h-trial-seed2-mppi-ibvs.svg && grep -q '(1 successful episodes)' $d/h-trial-seed3-mppi-ibvs.svg && ! \"$0\" histogram $d/all \"$@\" 2>/dev/null && ! \"$0\" histogram --by-file --by-test $d/x \"$@\" 2>/dev/null"
  ${plot} ${CMAKE_CURRENT_BINARY_DIR}/histogram ${trials})
# The campaign checks the task flags as mppi_vs_sim does, --extra included;
# --extra refuses what would not round-trip through the JSON lines.
cli_bad(${campaign} campaign_extra_depth_offset_on_pbvs "--depth-offset applies to the estimated depths" --extra
        "--depth-offset 0.5")
cli_bad(${campaign} campaign_extra_non_ascii "--extra flags may not hold" --extra "--seed 1 café")
