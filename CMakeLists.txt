cmake_minimum_required(VERSION 3.25)
# C is enabled because VTK's MPI dependency needs it (see docs/platform.md).
project(ChiroTrack VERSION 0.1.0 LANGUAGES C CXX)

option(CHIRO_GUI "Build the Qt6 workbench (widgets/, app/gui/)" ON)
option(CHIRO_TESTS "Build the GoogleTest suite" ON)
option(CHIRO_BENCH "Build the Google Benchmark programs" OFF)
option(CHIRO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CHIRO_WERROR "Treat compiler warnings as errors" OFF)
# The filters' dense algebra is 2-4x faster with AVX2/FMA; the binaries are built
# where they run (make demo, make test, CI), so tuning for this CPU is safe.
option(CHIRO_NATIVE "Use the building machine's AVX2/FMA when it has them" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

include(cmake/ChiroWarnings.cmake)
include(cmake/ChiroDependencies.cmake)

# The built-in resources (the bat skeleton) are compiled into the core, so
# every tool finds them without an install step.
set(CHIRO_RESOURCE_DIR ${CMAKE_SOURCE_DIR}/resources)

add_subdirectory(core)
add_subdirectory(app/cli)

if(CHIRO_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets OpenGL Charts Test)
  add_subdirectory(widgets)
  add_subdirectory(app/gui)
endif()

if(CHIRO_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(CHIRO_BENCH)
  add_subdirectory(tests/bench)
endif()
