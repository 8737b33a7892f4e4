# Command-line behaviour of `rehabsim` (included by tests/CMakeLists.txt).
if(TARGET rehabsim)
  add_test(NAME app_version COMMAND rehabsim --version)
  set_tests_properties(app_version PROPERTIES PASS_REGULAR_EXPRESSION "^rehabsim [0-9]+\\.[0-9]+\\.[0-9]+")
  add_test(NAME app_run_help COMMAND rehabsim run --help)
  set_tests_properties(app_run_help PROPERTIES PASS_REGULAR_EXPRESSION "--controller")
  # Out-of-range option: usage error, exit 2.
  add_test(NAME app_run_bad_option COMMAND rehabsim run --frequency 50)
  set_tests_properties(app_run_bad_option PROPERTIES WILL_FAIL TRUE)
  # A missing scenario file: a message naming it, exit 1.
  add_test(NAME app_run_missing_file COMMAND rehabsim run no/such/file.rehab -o ${CMAKE_BINARY_DIR}/app_missing)
  set_tests_properties(app_run_missing_file PROPERTIES WILL_FAIL TRUE)
  add_test(NAME app_run_missing_file_message COMMAND sh -c "$<TARGET_FILE:rehabsim> run no/such/file.rehab 2>&1; exit 0")
  set_tests_properties(app_run_missing_file_message PROPERTIES PASS_REGULAR_EXPRESSION "no/such/file.rehab")
  # The default scenario end to end, short: prints the metrics table.
  add_test(NAME app_run_default_short COMMAND rehabsim run --duration 1 -q -o ${CMAKE_BINARY_DIR}/app_run_default)
  set_tests_properties(app_run_default_short PROPERTIES PASS_REGULAR_EXPRESSION "knee +[0-9]+\\.[0-9]+")
  # The run's report is written by default and its path is the last line.
  add_test(NAME app_run_prints_report_last COMMAND rehabsim run --duration 0.5 -o ${CMAKE_BINARY_DIR}/app_run_report)
  set_tests_properties(app_run_prints_report_last PROPERTIES
    PASS_REGULAR_EXPRESSION "\nreport: [^\n]*app_run_report/report\\.html\n$")
  # tune --across: a malformed value is a usage error naming the option; a
  # valid one tunes one set of gains over every condition and lists them.
  add_test(NAME app_tune_bad_across COMMAND rehabsim tune --across gait.frequency)
  set_tests_properties(app_tune_bad_across PROPERTIES WILL_FAIL TRUE)
  add_test(NAME app_tune_bad_across_message COMMAND sh -c "$<TARGET_FILE:rehabsim> tune --across gait.frequency=0.2Hz,,0.5Hz 2>&1; exit 0")
  set_tests_properties(app_tune_bad_across_message PROPERTIES PASS_REGULAR_EXPRESSION "--across gait.frequency=0.2Hz,,0.5Hz: an empty value")
  add_test(NAME app_tune_across_conditions COMMAND rehabsim tune --controller smc --engine fast
           --across gait.frequency=0.2Hz,0.5Hz)
  set_tests_properties(app_tune_across_conditions PROPERTIES
    PASS_REGULAR_EXPRESSION "over 2 conditions[^\n]*\n#[^\n]*gait.frequency=0.2Hz[^\n]*\n#[^\n]*gait.frequency=0.5Hz.*k_s = ")
  # tune --joint-rounds: per-joint gains, written per joint when they differ
  # (on the bench default scenario the knee takes a larger c than the hip).
  add_test(NAME app_tune_joint_rounds COMMAND rehabsim tune --engine fast --joint-rounds 1)
  set_tests_properties(app_tune_joint_rounds PROPERTIES
    PASS_REGULAR_EXPRESSION "--joint-rounds 1`.*1 per-joint rounds.*hip\\.c1 = [0-9.]+\n  hip\\.c2 = [0-9.]+\n  hip\\.input_gain_scale = [0-9.]+\n  knee\\.c1 = ")
  add_test(NAME app_tune_bad_chattering_weight COMMAND rehabsim tune --chattering-weight -1)
  set_tests_properties(app_tune_bad_chattering_weight PROPERTIES WILL_FAIL TRUE)
  add_test(NAME app_tune_bad_margin COMMAND rehabsim tune --margin 0.5)
  set_tests_properties(app_tune_bad_margin PROPERTIES WILL_FAIL TRUE)
endif()
