cmake_minimum_required(VERSION 3.20)
project(drft VERSION 0.1.0 LANGUAGES C CXX)

# ---------------------------------------------------------------------------
# Build settings
# ---------------------------------------------------------------------------
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DRFT_WITH_MPI "Build drft map with MPI rank distribution (OpenMPI)" OFF)
option(DRFT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DRFT_BUILD_BENCH "Build the Google Benchmark programs in tests/bench" ON)
option(DRFT_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
set(DRFT_SANITIZE "" CACHE STRING "Comma-separated sanitizers, e.g. address,undefined")
set(DRFT_WITH_PYTHON "AUTO" CACHE STRING
    "Build the Python module drft (tools/python): AUTO (when Python 3 Development + pybind11 are found), ON, OFF")

add_compile_options(-Wall -Wextra -Wpedantic)
if(DRFT_SANITIZE)
  add_compile_options(-fsanitize=${DRFT_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${DRFT_SANITIZE})
endif()

# ---------------------------------------------------------------------------
# Dependencies (all from Debian packages; see tools/install-deps.sh)
# ---------------------------------------------------------------------------
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
if(DRFT_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()
include(tools/python/python_option.cmake)  # sets DRFT_PYTHON_ENABLED (and position-independent code)

# Version metadata recorded in every output file. The git hash is taken at build time (every build),
# not at configure time, so it follows commits made after cmake ran.
configure_file(${CMAKE_SOURCE_DIR}/include/drft/common/build_info.hpp.in
               ${CMAKE_BINARY_DIR}/generated/drft/common/build_info.hpp @ONLY)
set(DRFT_GIT_HASH_HEADER ${CMAKE_BINARY_DIR}/generated/drft/common/git_hash.hpp)
set(DRFT_GIT_HASH_COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${DRFT_GIT_HASH_HEADER}
                          -P ${CMAKE_SOURCE_DIR}/tools/git_hash.cmake)
execute_process(COMMAND ${DRFT_GIT_HASH_COMMAND})
add_custom_target(drft_git_hash ALL COMMAND ${DRFT_GIT_HASH_COMMAND} BYPRODUCTS ${DRFT_GIT_HASH_HEADER} VERBATIM)

# ---------------------------------------------------------------------------
# Targets
# ---------------------------------------------------------------------------
add_subdirectory(tools/common)    # drft_common: units, config, errors, outcomes, files
add_subdirectory(tools/campaign)  # drft_campaign: the map engine (grid, runners, checkpoint, stats)
add_subdirectory(solver)          # drft_solver
add_subdirectory(dem)             # drft_dem
add_subdirectory(dem/calibration) # drft_calibration: DEM -> medium file (drft calibrate, drft.calibrate)
add_subdirectory(tools)           # drft executable
if(DRFT_PYTHON_ENABLED)
  add_subdirectory(tools/python)  # the Python module drft (build/python/drft)
endif()

if(DRFT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
