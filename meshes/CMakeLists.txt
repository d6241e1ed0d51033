# Mesh input and output: readers of space and space-time meshes (Gmsh, VTK, native, OFF/OBJ,
# PLY through OpenMesh) and streaming writers of space-time meshes.
add_library(tents_meshes STATIC
  src/text_scanner.cpp
  src/numbers.cpp
  src/gmsh_reader.cpp
  src/native_reader.cpp
  src/native_fast_reader.cpp
  src/fast_numbers.cpp
  src/compact_mesh.cpp
  src/vtk_cells.cpp
  src/vtk_legacy_reader.cpp
  src/xml_scanner.cpp
  src/vtu_reader.cpp
  src/off_obj_reader.cpp
  src/ply_header.cpp
  src/openmesh_reader.cpp
  src/slope_file.cpp
  src/read_mesh.cpp
  src/temp_files.cpp
  src/file_output.cpp
  src/temp_part.cpp
  src/spacetime_writer.cpp
  src/gmsh_writer.cpp
  src/base64.cpp
  src/vtu_writer.cpp
  src/exact_text_cache.cpp
  src/native_writer.cpp
  src/space_writer.cpp
  src/a15_generator.cpp
)
target_include_directories(tents_meshes PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tents_meshes PUBLIC tents_kernel PRIVATE OpenMeshCore)
# oneTBB (as verify/certify finds it) parses the lines of a .stm block in parallel for the
# compact reader; without it the same code runs serially.
find_package(TBB CONFIG QUIET)
if(TBB_FOUND)
  target_link_libraries(tents_meshes PRIVATE TBB::tbb)
  target_compile_definitions(tents_meshes PRIVATE TENTS_MESHES_TBB)
endif()
set_target_properties(tents_meshes PROPERTIES EXPORT_NAME meshes)
add_library(tents::meshes ALIAS tents_meshes)
install(TARGETS tents_meshes EXPORT tentsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT devel)

if(TENTS_BUILD_TESTS)
  file(GLOB MESHES_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  list(FILTER MESHES_TEST_SOURCES EXCLUDE REGEX "_cgal_test\\.cpp$")
  add_executable(meshes_tests ${MESHES_TEST_SOURCES})
  target_include_directories(meshes_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_compile_definitions(meshes_tests PRIVATE
    TENTS_MESHES_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  target_link_libraries(meshes_tests PRIVATE tents_meshes GTest::gtest_main)
  gtest_discover_tests(meshes_tests TEST_PREFIX "meshes." PROPERTIES LABELS meshes)
endif()

# CGAL checks the A15 template against its Delaunay triangulation. It is a test-only
# dependency (libcgal-dev, header-only): the kernel, this library and the tents program
# never link it.
if(TENTS_BUILD_TESTS)
  find_package(CGAL QUIET)
  if(CGAL_FOUND)
    add_executable(meshes_cgal_tests tests/a15_cgal_test.cpp)
    target_link_libraries(meshes_cgal_tests PRIVATE tents_meshes CGAL::CGAL GTest::gtest_main)
    gtest_discover_tests(meshes_cgal_tests TEST_PREFIX "meshes." PROPERTIES LABELS meshes)
  else()
    message(STATUS "CGAL not found: meshes_cgal_tests (the A15 template against CGAL's "
                   "Delaunay triangulation) is not built; install libcgal-dev")
  endif()
endif()

# The paper cases (issue 16): meshes/cases/CMakeLists.txt.
add_subdirectory(cases)
