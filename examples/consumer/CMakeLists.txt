# A project that uses the installed tents package (issue 15): configure it with
#   cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH=<tents prefix>
# The test package.consumer does this against a fresh `cmake --install` of the build.
cmake_minimum_required(VERSION 3.20)
project(tents_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(tents CONFIG REQUIRED)

add_executable(solver solver.cpp)
target_link_libraries(solver PRIVATE tents::kernel tents::certify)

# Every installed header compiles on its own (self-contained in the install tree): one
# translation unit per header, generated here.
option(TENTS_CONSUMER_CHECK_HEADERS "Compile every installed tents header alone" ON)
if(TENTS_CONSUMER_CHECK_HEADERS)
  get_target_property(tents_include tents::number INTERFACE_INCLUDE_DIRECTORIES)
  list(GET tents_include 0 tents_include)
  file(GLOB_RECURSE tents_headers RELATIVE ${tents_include} ${tents_include}/tents/*.hpp)
  set(header_sources)
  foreach(header IN LISTS tents_headers)
    string(MAKE_C_IDENTIFIER ${header} name)
    set(source ${CMAKE_CURRENT_BINARY_DIR}/headers/${name}.cpp)
    file(WRITE ${source} "#include \"${header}\"\n")
    list(APPEND header_sources ${source})
  endforeach()
  list(LENGTH header_sources header_count)
  message(STATUS "tents: ${header_count} installed headers checked one by one")
  add_library(header_check OBJECT ${header_sources})
  target_link_libraries(header_check PRIVATE tents::kernel tents::meshes tents::certify)
  add_dependencies(solver header_check)
endif()
