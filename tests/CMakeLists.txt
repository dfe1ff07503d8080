find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 executable per module test file (tests/test_<module>.cpp), sharing one main.
add_library(vecsym_test_main STATIC test_main.cpp)
target_link_libraries(vecsym_test_main PUBLIC Catch2::Catch2 vecsym_extension)
# The tests also reach the library's private headers (building blocks tested directly).
target_include_directories(vecsym_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${VECSYM_PRIVATE_INCLUDES})
target_compile_definitions(vecsym_test_main PUBLIC
  VECSYM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  VECSYM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VECSYM_EXE="$<TARGET_FILE:vecsym>")

file(GLOB VECSYM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(FILTER VECSYM_TEST_SOURCES EXCLUDE REGEX ".*/test_main\\.cpp$")
file(GLOB VECSYM_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
if(VECSYM_TEST_SUPPORT)
  target_sources(vecsym_test_main PRIVATE ${VECSYM_TEST_SUPPORT})
endif()
# catch_discover_tests passes each test name through a CMake list: a ';' splits it and a
# bracket stops the splitting, so such a test case would silently never run under ctest.
foreach(src ${VECSYM_TEST_SOURCES})
  file(STRINGS ${src} bad_names REGEX "TEST_CASE\\(\"[^\"]*[];[][^\"]*\"")
  if(bad_names)
    message(FATAL_ERROR "${src}: a TEST_CASE name holds ';', '[' or ']', which ctest cannot run: ${bad_names}")
  endif()
endforeach()
foreach(src ${VECSYM_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE vecsym_test_main)
  vecsym_warnings(${name})
  # Labels: `evaluation` for the generated-scene suites (Catch tag [evaluation]), `unit` for
  # the rest; `ctest -L unit` is the quick loop of one stage's work.
  catch_discover_tests(${name} TEST_SPEC "~[evaluation]" TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 600 LABELS unit)
  catch_discover_tests(${name} TEST_SPEC "[evaluation]" TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 600 LABELS evaluation)
endforeach()

# End-to-end tests through real Inkscape and shell scripts (tests/e2e/*.sh).
file(GLOB VECSYM_E2E CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*.sh)
foreach(script ${VECSYM_E2E})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME e2e:${name}
           COMMAND bash ${script} $<TARGET_FILE:vecsym> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/e2e-${name})
  set_tests_properties(e2e:${name} PROPERTIES TIMEOUT 900 LABELS e2e)
endforeach()
# The fixed sample of 300 openclipart files (docs/testing.md): two detect processes at a time,
# up to 60 s a file. Labelled `sweep` so that the sanitizer pass of tests/setup.sh can leave it out.
set_tests_properties(e2e:sweep_sample PROPERTIES TIMEOUT 3600 PROCESSORS 2 LABELS "e2e;sweep")

# Class recall and motif precision on real drawings with known structure (tests/data/real:
# openclipart cards and decorations, an Inkscape example); drawings not installed are skipped.
add_test(NAME eval:real_drawings COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/real_drawings.py $<TARGET_FILE:vecsym>)
set_tests_properties(eval:real_drawings PROPERTIES TIMEOUT 900 LABELS evaluation)

# The fuzz corpus (crashers found by the fuzzer included) replayed through the fuzz target, in
# every build; no libFuzzer needed (tests/fuzz/replay_main.cpp).
add_executable(fuzz_replay ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_detect.cpp ${PROJECT_SOURCE_DIR}/tests/fuzz/replay_main.cpp)
target_link_libraries(fuzz_replay PRIVATE vecsym_extension)
vecsym_warnings(fuzz_replay)
add_test(NAME fuzz:corpus COMMAND fuzz_replay ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus)
set_tests_properties(fuzz:corpus PROPERTIES TIMEOUT 900 LABELS unit)
