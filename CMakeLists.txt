cmake_minimum_required(VERSION 3.25)
project(Linea VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(LINEA_BUILD_GUI "Build the Qt widgets and the linea app" ON)
option(LINEA_BUILD_TESTS "Build the tests" ON)
option(LINEA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LINEA_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)

# ./setup.sh sanitize and ./setup.sh fuzz (docs/robustness.md). A fuzz build is always a
# sanitizer build too: a fuzzer only finds what crashes, and most memory errors do not crash.
if(LINEA_SANITIZE OR LINEA_FUZZ)
  # No recovery: the first UBSan report aborts the test (or the fuzz run) so it cannot go unseen.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Source-relative debug paths: with CCACHE_BASEDIR, ccache then leaves the build folder out of
  # its hash, so a fresh clone (CI) reuses these slow objects.
  add_compile_options(-fdebug-prefix-map=${PROJECT_SOURCE_DIR}=.)
  # -O1 and line tables only (enough for symbolised stack traces): compiles about twice as fast
  # as -O2 -g, which matters on a two-core CI machine; these come after the build type's flags.
  add_compile_options(-O1 -gline-tables-only)
endif()
if(LINEA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LINEA_FUZZ needs clang (CXX=clang++)")
  endif()
  # Coverage instrumentation everywhere; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_subdirectory(core)
if(LINEA_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets LinguistTools)
  qt_standard_project_setup()
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(LINEA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
