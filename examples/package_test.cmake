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
file(GLOB_RECURSE configs ${prefix}/*tentsConfig.cmake)
if(NOT configs)
  message(FATAL_ERROR "the install has no tentsConfig.cmake")
endif()

# No build type: the consumer's speed does not matter, its compile time does (it compiles
# every installed header alone). The build's compiler launcher (ccache) when it has one.
run_step("configure the consumer" ${CMAKE_COMMAND} -S ${TENTS_CONSUMER_SOURCE}
         -B ${consumer_build} -G ${TENTS_GENERATOR} -DCMAKE_BUILD_TYPE=
         -DCMAKE_CXX_COMPILER=${TENTS_CXX_COMPILER} "-DCMAKE_CXX_COMPILER_LAUNCHER=${TENTS_LAUNCHER}"
         -DCMAKE_PREFIX_PATH=${prefix})
run_step("build the consumer" ${CMAKE_COMMAND} --build ${consumer_build} -j 2)
run_step("run the consumer" ${consumer_build}/solver)
message(STATUS "${step_output}")
if(NOT step_output MATCHES "\nCERTIFIED: k = ")
  message(FATAL_ERROR "the consumer did not certify its slab:\n${step_output}")
endif()
run_step("run the installed tents" ${prefix}/bin/tents --version)
# The Python package, when the build has it, imports from the install and pitches.
if(TENTS_PYTHON)
  file(GLOB_RECURSE init ${prefix}/*__init__.py)
  list(FILTER init INCLUDE REGEX "/tents/__init__\\.py$")
  if(NOT init)
    message(FATAL_ERROR "the build has the Python module but the install has no tents/__init__.py")
  endif()
  get_filename_component(package_dir ${init} DIRECTORY)
  get_filename_component(python_path ${package_dir} DIRECTORY)
  # A file, not -c: a CMake argument list would split the code at its semicolons.
  file(WRITE ${TENTS_WORK_DIR}/check.py
       "import tents\n"
       "slab = tents.pitch(tents.SpaceMesh([0.0, 0.5, 1.0], [[0, 1], [1, 2]]), 1.0, slope=1)\n"
       "assert tents.certify(slab)['certified']\n"
       "print(tents.__file__)\n")
  run_step("import the installed Python module" ${CMAKE_COMMAND} -E env PYTHONPATH=${python_path}
           ${TENTS_PYTHON} ${TENTS_WORK_DIR}/check.py)
  if(NOT step_output MATCHES "^${python_path}/tents/__init__.py")
    message(FATAL_ERROR "imported tents from elsewhere: ${step_output}")
  endif()
endif()
message(STATUS "package.consumer: installed, built against the package, CERTIFIED")
