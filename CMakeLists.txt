cmake_minimum_required(VERSION 3.20)
project(vecsym VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(VECSYM_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(VECSYM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(VECSYM_FUZZ "Build the libFuzzer target (needs clang)" OFF)
option(VECSYM_BENCH "Build the benchmark programs" ${PROJECT_IS_TOP_LEVEL})
set(VECSYM_INKSCAPE_EXTENSIONS_DIR "$ENV{HOME}/.config/inkscape/extensions"
    CACHE PATH "Inkscape extensions folder that `cmake --install` writes to")

find_package(2Geom REQUIRED)
find_package(pugixml REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

if(VECSYM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(VECSYM_FUZZ)
  # Coverage and sanitizers for every target, so libFuzzer sees the library's branches.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

function(vecsym_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
endfunction()

# --- the library: every stage of the pipeline, no I/O beyond parsing given bytes ---
# One folder per stage under native/src (docs/design "Source layout"); each private header sits
# beside its source and is included by its name alone.
set(VECSYM_STAGES svg sampling matching symmetry elements arrangement unwarp edit report pipeline util)
set(VECSYM_PRIVATE_INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/native/src)
foreach(stage ${VECSYM_STAGES})
  list(APPEND VECSYM_PRIVATE_INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/native/src/${stage})
endforeach()
file(GLOB_RECURSE VECSYM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/native/src/*.cpp)
add_library(vecsym_core STATIC ${VECSYM_CORE_SOURCES})
target_include_directories(vecsym_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/native/include
                                       PRIVATE ${VECSYM_PRIVATE_INCLUDES})
target_link_libraries(vecsym_core PUBLIC 2Geom::2geom pugixml::pugixml Eigen3::Eigen Boost::boost
                                         nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(vecsym_core PUBLIC VECSYM_VERSION="${PROJECT_VERSION}")
# Boost.Geometry 1.74 includes boost/detail/no_exceptions_support.hpp, which prints a deprecation
# note in every file that includes the rtree (rtree.h); the header is Boost's, not ours.
target_compile_definitions(vecsym_core PRIVATE BOOST_ALLOW_DEPRECATED_HEADERS)
vecsym_warnings(vecsym_core)

# --- the executable: command line, Inkscape conventions, SVG writing ---
file(GLOB VECSYM_EXT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/extension/*.cpp)
list(FILTER VECSYM_EXT_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(vecsym_extension STATIC ${VECSYM_EXT_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/extension/version.cpp)
target_include_directories(vecsym_extension PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/extension)
target_link_libraries(vecsym_extension PUBLIC vecsym_core CLI11::CLI11)
vecsym_warnings(vecsym_extension)
add_executable(vecsym extension/main.cpp)
target_link_libraries(vecsym PRIVATE vecsym_extension)
vecsym_warnings(vecsym)
install(TARGETS vecsym RUNTIME DESTINATION ${VECSYM_INKSCAPE_EXTENSIONS_DIR}/vecsym)
file(GLOB VECSYM_INX CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/inx/*.inx)
install(FILES ${VECSYM_INX} DESTINATION ${VECSYM_INKSCAPE_EXTENSIONS_DIR}/vecsym)

if(VECSYM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VECSYM_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/bench/CMakeLists.txt)
  add_subdirectory(tests/bench)
endif()
if(VECSYM_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/CMakeLists.txt)
  add_subdirectory(tests/fuzz)
endif()
