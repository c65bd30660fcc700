# libFuzzer targets (-DDKGRASP_BUILD_FUZZERS=ON, clang only); scripts/fuzz.sh builds and runs
# them. The top level adds -fsanitize=fuzzer-no-link to every project target, so coverage
# guides the fuzzer through core/ and app/ (system libraries such as assimp run uninstrumented).

add_executable(load_analyze_fuzzer load_analyze_fuzzer.cpp)
target_include_directories(load_analyze_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(load_analyze_fuzzer PRIVATE dkgrasp_app dkgrasp_warnings)
target_link_options(load_analyze_fuzzer PRIVATE -fsanitize=fuzzer)
