# The Python module `tents` (issue 15; python/README.md): a package python/tents (pure
# Python: meshio, the tent-by-tent loop, ngstents names) around the compiled part _tents
# (pybind11). Built into <build>/python/tents, so that PYTHONPATH=<build>/python imports it.
# Optional: without pybind11 or NumPy it is left out with a message.

# The interpreter: the one given (-DPython_EXECUTABLE=...), else the first python3 that has
# NumPy (a python3 ahead on PATH, pyenv's say, may have none; Debian's /usr/bin/python3
# has python3-numpy).
if(NOT Python_EXECUTABLE)
  find_program(TENTS_PATH_PYTHON NAMES python3 NO_CACHE)
  foreach(candidate ${TENTS_PATH_PYTHON} /usr/bin/python3)
    if(EXISTS ${candidate})
      execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE no_numpy
                      OUTPUT_QUIET ERROR_QUIET)
      if(no_numpy EQUAL 0)
        set(Python_EXECUTABLE ${candidate} CACHE FILEPATH "The Python of the tents module")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(NOT Python_FOUND OR NOT Python_NumPy_FOUND)
  message(STATUS "Python module: no Python 3 with its headers and NumPy found; not built "
                 "(scripts/setup.sh installs python3-dev python3-numpy)")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "Python module: pybind11 not found; not built (scripts/setup.sh installs "
                 "pybind11-dev)")
  return()
endif()
message(STATUS "Python module: tents for ${Python_EXECUTABLE} (${Python_VERSION}), "
               "pybind11 ${pybind11_VERSION}")

set(TENTS_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
# NO_EXTRAS: no link-time optimisation (a long serial link on a shared machine, for code
# that spends its time in the kernel's static libraries anyway).
pybind11_add_module(_tents MODULE NO_EXTRAS
  src/module.cpp
  src/space_mesh.cpp
  src/slab.cpp
  src/pitch.cpp
  src/certify.cpp
  src/errors.cpp
  # The field options as `tents pitch` reads them (--slope, --wave-speed, --field): the
  # same numbers, so that the module and the command line pitch the same tents.
  ${PROJECT_SOURCE_DIR}/cli/field_options.cpp
)
target_include_directories(_tents PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
                                          ${PROJECT_SOURCE_DIR}/cli)
target_link_libraries(_tents PRIVATE tents::kernel tents::meshes tents::certify CLI11::CLI11
                                     Python::NumPy)
set_target_properties(_tents PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TENTS_PYTHON_DIR}/tents)

# The pure-Python part, copied beside the compiled one at build time.
file(GLOB TENTS_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tents/*.py)
set(TENTS_PY_OUTPUTS)
foreach(source IN LISTS TENTS_PY_SOURCES)
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${TENTS_PYTHON_DIR}/tents/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy ${source} ${TENTS_PYTHON_DIR}/tents/${name}
                     DEPENDS ${source} COMMENT "python/tents/${name}")
  list(APPEND TENTS_PY_OUTPUTS ${TENTS_PYTHON_DIR}/tents/${name})
endforeach()
add_custom_target(tents_python ALL DEPENDS ${TENTS_PY_OUTPUTS})
add_dependencies(_tents tents_python)

# Installed for the interpreter it was built for: <prefix>/lib/python3/dist-packages/tents
# (Debian's layout); -DTENTS_PYTHON_INSTALL_DIR=... to choose.
set(TENTS_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE STRING
    "Where `cmake --install` puts the Python package tents (relative to the prefix)")
install(TARGETS _tents LIBRARY DESTINATION ${TENTS_PYTHON_INSTALL_DIR}/tents COMPONENT python)
install(FILES ${TENTS_PY_SOURCES} DESTINATION ${TENTS_PYTHON_INSTALL_DIR}/tents
        COMPONENT python)

if(TENTS_BUILD_TESTS)
  # One CTest test per pytest file; pytest exits 5 when it collects no test, which fails
  # the test like any other non-zero code.
  find_program(GMSH gmsh)
  file(GLOB TENTS_PY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file IN LISTS TENTS_PY_TESTS)
    get_filename_component(name ${test_file} NAME_WE)
    string(REGEX REPLACE "^test_" "" name ${name})
    add_test(NAME python.${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python.${name} PROPERTIES LABELS python ENVIRONMENT
      "PYTHONPATH=${TENTS_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;TENTS_EXE=$<TARGET_FILE:tents>;TENTS_SOURCE_DIR=${PROJECT_SOURCE_DIR};TENTS_GMSH=${GMSH}")
  endforeach()
endif()
