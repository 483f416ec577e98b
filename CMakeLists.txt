cmake_minimum_required(VERSION 3.25)
project(Intentscope VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Intention estimation from gaze and hand motion for shared-control teleoperation")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(IntentscopeWarnings)
include(IntentscopeTargets)

option(INTENTSCOPE_BUILD_GUI "Build the Qt widgets and the intentscope GUI" ON)
option(INTENTSCOPE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(INTENTSCOPE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(INTENTSCOPE_BUILD_FUZZ "Build the libFuzzer targets (clang only; the fuzz preset)" OFF)
include(IntentscopePackaging)  # install helpers and the Debian package (docs/PACKAGING.md)

# The shared reference data (paper, meshes, hmmlearn outputs) sits beside the
# repository; tests that need it skip with a message when it is absent.
set(INTENTSCOPE_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH
    "Read-only reference data (meshes, hmmlearn outputs)")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)  # libcrypto's SHA-256 (engine/common/sha256.h)

add_subdirectory(engine)
include(CheckEngineIsQtFree)

if(INTENTSCOPE_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Charts Svg Test LinguistTools)
  find_package(assimp REQUIRED)
  qt_standard_project_setup()
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(INTENTSCOPE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(INTENTSCOPE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(INTENTSCOPE_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

check_engine_is_qt_free()
