cmake_minimum_required(VERSION 3.20)
project(tents VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(TENTS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TENTS_WERROR "Treat warnings as errors" OFF)
option(TENTS_BUILD_TESTS "Build the test suites" ON)
option(TENTS_BUILD_BENCH "Build the benchmarks" ON)
option(TENTS_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(TENTS_BUILD_FUZZ_REPLAY "Build the fuzz replay programs and their tests" ON)
option(TENTS_BUILD_PROPERTIES "Build the RapidCheck property tests" ON)

# Exact predicates rely on IEEE round-to-nearest and on every operation being rounded
# separately: no fast-math, no FMA contraction anywhere in the project.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(TENTS_WERROR)
  add_compile_options(-Werror)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports impossible overlaps inside std::string at -O3 (GCC bug 105329).
  add_compile_options(-Wno-restrict)
endif()
if(TENTS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Boost 1.74 REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(GMP REQUIRED)  # cmake/FindGMP.cmake: GMP::GMP
include(GNUInstallDirs)  # the install rules beside each library (cmake/TentsPackage.cmake)
find_package(OpenMesh REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

if(TENTS_BUILD_TESTS OR TENTS_BUILD_FUZZ)
  enable_testing()  # the fuzz build has its smoke and replay tests
endif()
if(TENTS_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(rapidcheck CONFIG REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(kernel)
add_subdirectory(verify/support)
option(TENTS_KERNEL_ONLY "Build only the kernel (for work on it alone)" OFF)
if(NOT TENTS_KERNEL_ONLY)
  add_subdirectory(meshes)
  add_subdirectory(verify)
  add_subdirectory(render)
  add_subdirectory(cli)
endif()
if(TENTS_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
# fuzz/ builds the libFuzzer targets with TENTS_BUILD_FUZZ (clang), and otherwise only the
# replay programs that run the stored regressions and corpora as ordinary tests.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt AND NOT TENTS_KERNEL_ONLY
   AND (TENTS_BUILD_FUZZ OR TENTS_BUILD_FUZZ_REPLAY))
  add_subdirectory(fuzz)
endif()
if(TENTS_BUILD_TESTS)
  add_subdirectory(proofs)
endif()

# ---- Use from other projects (issue 15): install rules, CMake package, Python module ----
# Python and ASan do not mix (the interpreter is not instrumented): the module is for the
# sanitizer-free builds (and not the libFuzzer one, which has no use for it).
if(TENTS_SANITIZE OR TENTS_BUILD_FUZZ)
  set(TENTS_BUILD_PYTHON_DEFAULT OFF)
else()
  set(TENTS_BUILD_PYTHON_DEFAULT ON)
endif()
option(TENTS_BUILD_PYTHON "Build the Python module `tents` (needs pybind11 and NumPy)"
       ${TENTS_BUILD_PYTHON_DEFAULT})
if(NOT TENTS_KERNEL_ONLY)
  # The static libraries are linked into the Python module (a shared object) and into the
  # installed package's users' programs, so they are position independent. Without semantic
  # interposition GCC keeps inlining across their functions as it does without -fPIC.
  set(TENTS_STATIC_LIBRARIES tents_number tents_mesh tents_field tents_pitch tents_meshes
                             tents_certify)
  set_target_properties(${TENTS_STATIC_LIBRARIES} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    foreach(library IN LISTS TENTS_STATIC_LIBRARIES)
      target_compile_options(${library} PRIVATE -fno-semantic-interposition)
    endforeach()
  endif()
  include(cmake/TentsPackage.cmake)
  if(TENTS_BUILD_PYTHON)
    add_subdirectory(python)
  endif()
  add_subdirectory(examples)
endif()
