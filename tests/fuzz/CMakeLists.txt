# The libFuzzer targets over the case-file reader and the geometry checks (fuzz_case_file.cpp) and over
# the CAD helper's answer as lcmsph reads and checks it (fuzz_surface_document.cpp), a project of its own because it needs clang (-fsanitize=fuzzer) and only the sources that reading a
# case touches. scripts/test.sh configures it with CMAKE_CXX_COMPILER=clang++ in build-fuzz/ and runs
# them for 60 s and 30 s on their seed corpora (the shipped examples and tests/data, malformed cases
# included; tests/fuzz/surface_seeds).
cmake_minimum_required(VERSION 3.20)
project(lcmsph_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz target needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
find_package(toml11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)

get_filename_component(LCMSPH_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
# The case reader and the geometry checks stand on the lowest layers only (tests/structure/check_layering.py).
file(GLOB READER_SOURCES CONFIGURE_DEPENDS ${LCMSPH_ROOT}/src/common/*.cpp ${LCMSPH_ROOT}/src/case/*.cpp
     ${LCMSPH_ROOT}/src/geometry/*.cpp)

foreach(target lcmsph_fuzz_case_file lcmsph_fuzz_surface_document)
  string(REPLACE "lcmsph_" "" source ${target})
  add_executable(${target} ${source}.cpp ${READER_SOURCES})
  target_include_directories(${target} PRIVATE ${LCMSPH_ROOT}/src)
  target_compile_options(${target} PRIVATE -O1 -g -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=all -Wno-unknown-pragmas)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${target} PRIVATE toml11::toml11 fmt::fmt nlohmann_json::nlohmann_json)
endforeach()
