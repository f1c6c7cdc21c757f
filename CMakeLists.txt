cmake_minimum_required(VERSION 3.25)
project(hashire VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HASHIRE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (clang: also the fuzzers)" OFF)
option(HASHIRE_WERROR "Treat warnings in our code as errors" OFF)

# Warnings apply to our targets only (system headers are included with -isystem).
add_library(hashire_warnings INTERFACE)
target_compile_options(hashire_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${HASHIRE_WERROR}>:-Werror>)
# AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer on everything built here: the
# libraries, hashire and every test binary (Embree, TBB, OIIO stay uninstrumented system libraries).
# Any UB report is fatal. HASHIRE_SANITIZE_OPT replaces the build type's -O level (later options
# win); -g1 is line tables only, enough for the reports' stacks and lighter to build than -g.
# tools/ and tests/ (template-heavy glue, never hot) get HASHIRE_SANITIZE_GLUE_OPT after it: -O0
# builds them faster (CLI11's header alone: 5 s instead of 8 s at -O2). With clang (scripts/test-sanitize.sh uses it: it builds this
# in two thirds of g++'s CPU time) the same build holds the libFuzzer targets of tests/fuzz, so that one
# instrumented build serves the suite and the fuzzers (scripts/fuzz.sh). ctest's options are set at
# the end.
set(HASHIRE_SANITIZE_OPT "-O1 -g1" CACHE STRING "Optimisation and debug options of the HASHIRE_SANITIZE build")
set(HASHIRE_SANITIZE_GLUE_OPT "-O0" CACHE STRING "Added for tools/ and tests/ in the HASHIRE_SANITIZE build")
if(HASHIRE_SANITIZE)
  separate_arguments(sanitize_opt UNIX_COMMAND "${HASHIRE_SANITIZE_OPT}")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined ${sanitize_opt})
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(HASHIRE_DCHECKS)  # base/check.h: the sanitized suite runs the debug checks too
endif()
set(HASHIRE_FUZZERS OFF)
if(HASHIRE_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set(HASHIRE_FUZZERS ON)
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
if(HASHIRE_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(renderer)  # light and pixels, no commands
add_subdirectory(sequence)  # a script rendered as a film: motion and renderer joined
add_subdirectory(tools)     # the hashire executable: options, printing, exit codes

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

if(HASHIRE_SANITIZE)
  function(hashire_targets_under dir out)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    foreach(sub IN LISTS subdirs)
      hashire_targets_under(${sub} more)
      list(APPEND targets ${more})
    endforeach()
    set(${out} ${targets} PARENT_SCOPE)
  endfunction()
  hashire_targets_under(${PROJECT_SOURCE_DIR}/tools glue)
  if(BUILD_TESTING)
    hashire_targets_under(${PROJECT_SOURCE_DIR}/tests more)
    list(APPEND glue ${more})
  endif()
  separate_arguments(glue_opt UNIX_COMMAND "${HASHIRE_SANITIZE_GLUE_OPT}")
  foreach(target IN LISTS glue)
    get_target_property(type ${target} TYPE)
    if(type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|OBJECT_LIBRARY)$")
      target_compile_options(${target} PRIVATE ${glue_opt})
    endif()
  endforeach()
endif()

if(HASHIRE_SANITIZE AND BUILD_TESTING)
  # ctest reads this before any test, so every test (gtest shards, cmake -P and bash scripts, and
  # every hashire they start) inherits the options; options already in the environment come last
  # and win. No leak is suppressed: OIIO leaked reading truncated PNGs, which renderer/image_check
  # now refuses before OIIO sees them.
  set(sanitize_env ${CMAKE_BINARY_DIR}/sanitize_env.cmake)
  file(WRITE ${sanitize_env} [=[
set(ENV{ASAN_OPTIONS} "detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_string_checks=1:$ENV{ASAN_OPTIONS}")
set(ENV{UBSAN_OPTIONS} "print_stacktrace=1:halt_on_error=1:$ENV{UBSAN_OPTIONS}")
]=])
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${sanitize_env})
endif()
