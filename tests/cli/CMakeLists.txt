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

# Bad arguments: a message and exit code 2.
foreach(bad "--scheme;nope;${task113}" "--scheme;c-ibvs" "--scheme;c-ibvs;--init;1;2" "--scheme;c-ibvs;--lambda;-1;${task113}"
            "--scheme;c-ibvs;--case;7;${task113}" "--bogus" "--scheme;c-ibvs;--init;0;0;5;0;0;0"
            "--scheme;c-ibvs;--depth;exact;${task113}" "--scheme;c-pbvs;--depth;true;${task113}")
  string(MAKE_C_IDENTIFIER "${bad}" id)
  add_test(NAME cli.bad_args_${id} COMMAND sh -c "\"$0\" \"$@\" 2>&1; test $? -eq 2" ${sim} ${bad})
endforeach()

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
  "e() { \"$0\" \"$@\" | grep -o 'final_translation_error_m[^,]*'; }; a=$(e \"$@\"); b=$(e \"$@\" --sigma-reading variance); c=$(e \"$@\"); test -n \"$a\" && test \"$a\" = \"$c\" && test \"$a\" != \"$b\""
  ${sim} --scheme mppi-3dvs --samples 32 --horizon 20 --duration 0.4 ${task113})
foreach(bad "--threads;5" "--visibility;eq19" "--sigma;1;2;3" "--sigma;0;1;1;1;1;1" "--sigma-reading;half" "--vmax;0"
            "--weighting;best")
  string(MAKE_C_IDENTIFIER "${bad}" id)
  add_test(NAME cli.mppi_bad_${id} COMMAND sh -c "\"$0\" \"$@\" 2>&1; test $? -eq 2" ${sim} --scheme mppi-ibvs ${task113} ${bad})
endforeach()

# mppi_vs_campaign: a smoke campaign end to end, sharded and merged with GNU
# parallel; --help; bad arguments exit 2.
set(campaign $<TARGET_FILE:mppi_vs_campaign>)
add_test(NAME cli.campaign_smoke_two_shards_merge_to_the_single_run
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/smoke_campaign.sh ${campaign} ${CMAKE_CURRENT_BINARY_DIR}/smoke_campaign)
add_test(NAME cli.campaign_help COMMAND ${campaign} --help)
set_tests_properties(cli.campaign_help PROPERTIES PASS_REGULAR_EXPRESSION "--shard i/N.*Early stop.*Slurm")
foreach(bad "--shard;3/2" "--shard;0/2" "--tests;99" "--poses;0" "--jobs;0" "--report;x.md" "--merge;--report;x.md"
            "--extra;--scheme nope" "--frobnicate")
  string(MAKE_C_IDENTIFIER "${bad}" id)
  add_test(NAME cli.campaign_bad_${id} COMMAND sh -c "\"$0\" \"$@\" 2>&1; test $? -eq 2" ${campaign} ${bad})
endforeach()
