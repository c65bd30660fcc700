# The fuzz target over load -> analyze, built two ways:
# - load_analyze_replay (always, with the tests): the target with a plain main that runs it on
#   files, so every build compiles it and ctest replays the seeds and the bad-input corpus;
# - load_analyze_fuzzer (-DDKGRASP_BUILD_FUZZERS=ON, clang only): the libFuzzer binary that
#   scripts/fuzz.sh runs. The top level adds -fsanitize=fuzzer-no-link to every project target,
#   so coverage guides the fuzzer through core/ and app/ (system libraries such as assimp run
#   uninstrumented).

if(DKGRASP_BUILD_TESTS)
  add_executable(load_analyze_replay load_analyze_fuzzer.cpp replay_main.cpp)
  target_include_directories(load_analyze_replay PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(load_analyze_replay PRIVATE dkgrasp_app dkgrasp_warnings)
  file(GLOB replay_inputs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fuzz/seeds/*
       ${PROJECT_SOURCE_DIR}/tests/data/bad/*)
  list(FILTER replay_inputs EXCLUDE REGEX "\\.(md|py)$")
  add_test(NAME FuzzTarget.ReplaysSeedsAndBadInputCorpus
           COMMAND load_analyze_replay --mesh ${replay_inputs})
  # One OpenMP thread, as every test under ctest -j (tests/test_properties.cmake).
  set_tests_properties(FuzzTarget.ReplaysSeedsAndBadInputCorpus PROPERTIES
                       ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
endif()

if(DKGRASP_BUILD_FUZZERS)
  add_executable(load_analyze_fuzzer load_analyze_fuzzer.cpp)
  target_include_directories(load_analyze_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(load_analyze_fuzzer PRIVATE dkgrasp_app dkgrasp_warnings)
  target_link_options(load_analyze_fuzzer PRIVATE -fsanitize=fuzzer)
endif()
