# libFuzzer target over load → clear → detect → report → tag → serialize → reload → clear
# (-DVECSYM_FUZZ=ON, clang only; the top-level CMakeLists instruments every target with
# -fsanitize=fuzzer-no-link,address,undefined so that coverage reaches the library).
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DVECSYM_FUZZ=ON -DVECSYM_TESTS=OFF \
#     -DVECSYM_BENCH=OFF -DCMAKE_BUILD_TYPE=Fuzz -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only"
#   cmake --build build-fuzz --target vecsym_fuzz
#   mkdir -p fuzz-work && build-fuzz/tests/fuzz/vecsym_fuzz -max_total_time=1800 -timeout=10 \
#     -rss_limit_mb=2048 -jobs=1 -artifact_prefix=fuzz-work/ fuzz-work tests/fuzz/corpus
# Crashers go to tests/fuzz/corpus/ (ctest fuzz:corpus replays it in every build, see
# tests/CMakeLists.txt) and, where they show a kind of bad input, cases in tests/test_bad_input.cpp.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VECSYM_FUZZ needs clang (CXX=clang++)")
endif()
add_executable(vecsym_fuzz fuzz_detect.cpp)
target_compile_options(vecsym_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(vecsym_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(vecsym_fuzz PRIVATE vecsym_extension)
