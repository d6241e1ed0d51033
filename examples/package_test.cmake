# package.consumer: install the current build into a fresh prefix, configure
# examples/consumer against it (find_package(tents CONFIG REQUIRED)), build it, run it, and
# check that the installed program and package are there. Every step must succeed.
foreach(variable TENTS_BUILD_DIR TENTS_CONSUMER_SOURCE TENTS_WORK_DIR TENTS_CXX_COMPILER
                 TENTS_GENERATOR)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "package_test.cmake: -D${variable}=... is required")
  endif()
endforeach()

set(prefix ${TENTS_WORK_DIR}/prefix)
set(consumer_build ${TENTS_WORK_DIR}/consumer-build)
file(REMOVE_RECURSE ${TENTS_WORK_DIR})
file(MAKE_DIRECTORY ${TENTS_WORK_DIR})

function(run_step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${name} failed (${code}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

run_step("cmake --install" ${CMAKE_COMMAND} --install ${TENTS_BUILD_DIR} --prefix ${prefix})

foreach(file bin/tents include/tents/pitch/pitcher.hpp include/tents/verify/certify.hpp
             include/tents/meshes/readers.hpp)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "the install has no ${file}")
  endif()
endforeach()
file(GLOB_RECURSE configs ${prefix}/*/tentsConfig.cmake)
if(NOT configs)
  message(FATAL_ERROR "the install has no tentsConfig.cmake")
endif()

run_step("configure the consumer" ${CMAKE_COMMAND} -S ${TENTS_CONSUMER_SOURCE}
         -B ${consumer_build} -G ${TENTS_GENERATOR} -DCMAKE_BUILD_TYPE=Release
         -DCMAKE_CXX_COMPILER=${TENTS_CXX_COMPILER} -DCMAKE_PREFIX_PATH=${prefix})
run_step("build the consumer" ${CMAKE_COMMAND} --build ${consumer_build} -j 2)
run_step("run the consumer" ${consumer_build}/solver)
message(STATUS "${step_output}")
if(NOT step_output MATCHES "\nCERTIFIED: k = ")
  message(FATAL_ERROR "the consumer did not certify its slab:\n${step_output}")
endif()
run_step("run the installed tents" ${prefix}/bin/tents --version)
message(STATUS "package.consumer: installed, built against the package, CERTIFIED")
