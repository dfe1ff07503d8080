# libFuzzer target over load → detect → report → tag → serialize (-DVECSYM_FUZZ=ON, clang only).
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DVECSYM_FUZZ=ON -DVECSYM_TESTS=OFF
#   cmake --build build-fuzz --target vecsym_fuzz && build-fuzz/tests/fuzz/vecsym_fuzz tests/fuzz/corpus
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VECSYM_FUZZ needs clang (CXX=clang++)")
endif()
add_executable(vecsym_fuzz fuzz_detect.cpp)
target_compile_options(vecsym_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(vecsym_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(vecsym_fuzz PRIVATE vecsym_extension)
