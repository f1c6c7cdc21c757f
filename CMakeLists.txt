cmake_minimum_required(VERSION 3.25)
project(hashire VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HASHIRE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HASHIRE_WERROR "Treat warnings in our code as errors" OFF)
option(HASHIRE_FUZZ "Build only the libFuzzer targets (needs clang; see scripts/fuzz.sh)" OFF)

# Warnings apply to our targets only (system headers are included with -isystem).
add_library(hashire_warnings INTERFACE)
target_compile_options(hashire_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${HASHIRE_WERROR}>:-Werror>)
if(HASHIRE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HASHIRE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(embree 3.13 REQUIRED)
find_package(OpenImageIO REQUIRED)
include(cmake/DebianFixups.cmake)
hashire_drop_missing_include_dirs(OpenImageIO::OpenImageIO)
find_package(glm REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

add_subdirectory(base)      # user-facing error type shared by every library
add_subdirectory(geometry)  # the plain capsule/sphere/camera description: the contract between halves
add_subdirectory(motion)    # bodies and words, no pixels (no Embree/OIIO header, ever)
if(HASHIRE_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(renderer)  # light and pixels, no commands
add_subdirectory(tools)     # the hashire executable wiring them

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
