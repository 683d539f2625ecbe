# The libFuzzer target over the case-file reader and the geometry checks (fuzz_case_file.cpp), a
# project of its own because it needs clang (-fsanitize=fuzzer) and only the sources that reading a
# case touches. scripts/test.sh configures it with CMAKE_CXX_COMPILER=clang++ in build-fuzz/ and runs
# it for 60 s on the seed corpus (the shipped examples and tests/data, malformed cases included).
cmake_minimum_required(VERSION 3.20)
project(lcmsph_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz target needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
find_package(toml11 REQUIRED)
find_package(fmt REQUIRED)

get_filename_component(LCMSPH_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
# The case reader and the geometry checks stand on the lowest layers only (tests/structure/check_layering.py).
file(GLOB READER_SOURCES CONFIGURE_DEPENDS ${LCMSPH_ROOT}/src/common/*.cpp ${LCMSPH_ROOT}/src/case/*.cpp
     ${LCMSPH_ROOT}/src/geometry/*.cpp)

add_executable(lcmsph_fuzz_case_file fuzz_case_file.cpp ${READER_SOURCES})
target_include_directories(lcmsph_fuzz_case_file PRIVATE ${LCMSPH_ROOT}/src)
target_compile_options(lcmsph_fuzz_case_file PRIVATE -O1 -g -fsanitize=fuzzer,address,undefined
                       -fno-sanitize-recover=all -Wno-unknown-pragmas)
target_link_options(lcmsph_fuzz_case_file PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(lcmsph_fuzz_case_file PRIVATE toml11::toml11 fmt::fmt)
