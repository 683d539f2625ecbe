cmake_minimum_required(VERSION 3.20)
project(lcmsph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# Math functions need not set errno (nothing reads it): without this a sqrt keeps a branch to the
# library call for negative arguments, and no loop that takes a square root vectorises.
add_compile_options(-fno-math-errno)
option(LCMSPH_NATIVE "Optimise for the build machine's CPU (-march=native)" ON)
if(LCMSPH_NATIVE)
  add_compile_options(-march=native)
endif()

option(LCMSPH_BUILD_TESTS "Build the test suite" ON)
option(LCMSPH_WERROR "Treat compiler warnings as errors (scripts/test.sh turns it on)" OFF)
# AddressSanitizer and UndefinedBehaviorSanitizer on everything built here (scripts/test.sh builds the
# unit tests so in build-sanitize/ and runs them); any report aborts the test that caused it.
option(LCMSPH_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(LCMSPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# Every target of ours builds with the same warnings (and, with LCMSPH_WERROR, fails on one).
# GCC 12 has two false positives here, both fixed in GCC 13: -Wmaybe-uninitialized in its own AVX-512
# intrinsics (_mm512_undefined_pd) inlined from Eigen with -march=native (GCC bug 105593), and
# -Wrestrict in std::string's copies at -O3 (GCC bug 105329); they are off for GCC < 13 only.
function(lcmsph_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized -Wno-restrict)
  endif()
  if(LCMSPH_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
option(LCMSPH_BUILD_BENCH "Build the benchmarks" ON)

find_package(OpenMP REQUIRED)
find_package(toml11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)  # CRC-32 of the checkpoints

# The library: one directory per stage of the data flow (case -> geometry -> particles -> solver -> output).
file(GLOB LCMSPH_SOURCES CONFIGURE_DEPENDS
  src/common/*.cpp src/case/*.cpp src/geometry/*.cpp src/sph/*.cpp src/physics/*.cpp
  src/boundary/*.cpp src/solvers/*.cpp src/output/*.cpp src/checkpoint/*.cpp)
add_library(lcmsph_core STATIC ${LCMSPH_SOURCES})
target_include_directories(lcmsph_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
lcmsph_warnings(lcmsph_core)
target_link_libraries(lcmsph_core PUBLIC OpenMP::OpenMP_CXX toml11::toml11 fmt::fmt
  nlohmann_json::nlohmann_json Eigen3::Eigen ZLIB::ZLIB)
target_compile_definitions(lcmsph_core PUBLIC LCMSPH_TOOLS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tools")

# Optional: hypre's BoomerAMG for large pressure systems (Debian's libhypre-dev, built on Open MPI).
# Without it lcmsph still builds, with CG only (amg_available() is false).
option(LCMSPH_WITH_HYPRE "Use hypre's AMG linear solver when hypre and MPI are found" ON)
if(LCMSPH_WITH_HYPRE)
  find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre)
  find_library(HYPRE_LIBRARY HYPRE)
  if(HYPRE_INCLUDE_DIR AND HYPRE_LIBRARY)
    enable_language(C)  # FindMPI's C component needs the C compiler
    find_package(MPI COMPONENTS C)
  endif()
  if(HYPRE_INCLUDE_DIR AND HYPRE_LIBRARY AND MPI_C_FOUND)
    message(STATUS "hypre: ${HYPRE_LIBRARY} (AMG linear solver on)")
    target_include_directories(lcmsph_core SYSTEM PRIVATE ${HYPRE_INCLUDE_DIR})  # its internal headers do not build warning-free
    target_link_libraries(lcmsph_core PRIVATE ${HYPRE_LIBRARY} MPI::MPI_C)
    target_compile_definitions(lcmsph_core PRIVATE LCMSPH_HAVE_HYPRE)
  else()
    message(STATUS "hypre or MPI not found: AMG linear solver off (install libhypre-dev for it)")
  endif()
endif()

# The CAD helper: parts from STEP, IGES, BREP, STL and Gmsh .msh files through the Gmsh API (Debian's
# libgmsh-dev, with OpenCASCADE). A program of its own, which lcmsph runs on a [mold] file: Gmsh linked
# into lcmsph would add some 40 MB to every run, and a crash of OpenCASCADE on a damaged file would take
# the run with it instead of giving a one-line error (geometry/cad_surface.hpp).
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
file(GLOB LCMSPH_CAD_SOURCES CONFIGURE_DEPENDS src/cad/*.cpp)
add_executable(lcmsph-cad ${LCMSPH_CAD_SOURCES})
target_include_directories(lcmsph-cad PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(lcmsph-cad SYSTEM PRIVATE ${GMSH_INCLUDE_DIR})
target_link_libraries(lcmsph-cad PRIVATE ${GMSH_LIBRARY} fmt::fmt nlohmann_json::nlohmann_json)
lcmsph_warnings(lcmsph-cad)
# lcmsph looks for the helper beside itself first (an installed pair), then where this build puts it.
target_compile_definitions(lcmsph_core PRIVATE LCMSPH_CAD_HELPER="$<TARGET_FILE:lcmsph-cad>")

file(GLOB LCMSPH_APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp)
add_executable(lcmsph ${LCMSPH_APP_SOURCES})
target_link_libraries(lcmsph PRIVATE lcmsph_core CLI11::CLI11)
add_dependencies(lcmsph lcmsph-cad)  # run on a [mold] file
lcmsph_warnings(lcmsph)
# The figures are drawn by tools/lcmsph_plot.py with Debian's python3-matplotlib.
set(LCMSPH_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python interpreter with matplotlib, for lcmsph plot")
target_compile_definitions(lcmsph PRIVATE LCMSPH_PYTHON="${LCMSPH_PYTHON}")

if(LCMSPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LCMSPH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
