# Extra ctest entries of the scenario language (included by tests/CMakeLists.txt).

# `rehabsim check` on every shipped scenario succeeds, and on an invalid file fails.
if(TARGET rehabsim)
  file(GLOB_RECURSE DSL_SHIPPED_SCENARIOS CONFIGURE_DEPENDS ${REHABSIM_ROOT}/scenarios/*.rehab)
  add_test(NAME dsl_check_shipped_scenarios COMMAND rehabsim check ${DSL_SHIPPED_SCENARIOS})
  add_test(NAME dsl_check_invalid_fails COMMAND rehabsim check several_errors.rehab
           WORKING_DIRECTORY ${REHABSIM_ROOT}/tests/dsl/invalid)
  set_tests_properties(dsl_check_invalid_fails PROPERTIES WILL_FAIL TRUE)
  # --set takes one value, so files may follow it; a swept key set there is no longer swept.
  add_test(NAME dsl_check_set_override
           COMMAND rehabsim check --set gait.frequency=0.5Hz ${REHABSIM_ROOT}/scenarios/paper.rehab)
  set_tests_properties(dsl_check_set_override PROPERTIES PASS_REGULAR_EXPRESSION "paper.rehab: OK, 4 runs")
endif()

# libFuzzer run of the parser. libFuzzer needs clang, so the fuzzer is built
# by a custom command with clang++ directly (whatever compiler the rest of the
# build uses), with AddressSanitizer and UndefinedBehaviorSanitizer. The run
# is bounded (20 s, 5 s per input) and seeded from scenarios/ and the invalid
# test files; new inputs go to the build folder, never to the sources.
find_program(REHABSIM_CLANGXX NAMES clang++ clang++-14)
if(REHABSIM_CLANGXX)
  file(GLOB DSL_FUZZ_SOURCES CONFIGURE_DEPENDS ${REHABSIM_ROOT}/dsl/*.cpp ${REHABSIM_ROOT}/engine/model/*.cpp)
  file(GLOB DSL_FUZZ_HEADERS CONFIGURE_DEPENDS ${REHABSIM_ROOT}/dsl/*.h ${REHABSIM_ROOT}/engine/model/*.h)
  set(DSL_FUZZER ${CMAKE_CURRENT_BINARY_DIR}/dsl_parser_fuzzer)
  set(DSL_FUZZ_TARGET ${CMAKE_CURRENT_LIST_DIR}/fuzz/parser_fuzz.cpp)
  add_custom_command(
    OUTPUT ${DSL_FUZZER}
    COMMAND ${REHABSIM_CLANGXX} -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
            -I${REHABSIM_ROOT} ${DSL_FUZZ_SOURCES} ${DSL_FUZZ_TARGET} -o ${DSL_FUZZER}
    DEPENDS ${DSL_FUZZ_SOURCES} ${DSL_FUZZ_HEADERS} ${DSL_FUZZ_TARGET}
    COMMENT "Building the scenario parser fuzzer with clang (libFuzzer, ASan, UBSan)"
    VERBATIM)
  add_custom_target(dsl_parser_fuzzer ALL DEPENDS ${DSL_FUZZER})
  set(DSL_FUZZ_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/dsl_fuzz_corpus)
  file(MAKE_DIRECTORY ${DSL_FUZZ_CORPUS})
  add_test(NAME dsl_parser_fuzz
           COMMAND ${DSL_FUZZER} -max_total_time=20 -timeout=5 -max_len=4096 -rss_limit_mb=2048
                   -dict=${CMAKE_CURRENT_LIST_DIR}/fuzz/rehab.dict
                   ${DSL_FUZZ_CORPUS} ${REHABSIM_ROOT}/scenarios ${REHABSIM_ROOT}/tests/dsl/invalid)
  set_tests_properties(dsl_parser_fuzz PROPERTIES TIMEOUT 120 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1")
else()
  message(STATUS "clang++ not found: the scenario parser fuzz test is skipped")
endif()
