# One library per layer of the kernel (design/architecture.md), each linking only the layers
# it may use: number <- predicates <- mesh, number <- field, all <- pitch. Every public
# header lives in the one folder kernel/include, so any target that sees one layer's headers
# sees them all; the separation is enforced at link time instead: a call into a layer that
# is not linked leaves an undefined symbol. That is what keeps the certifier
# (verify/certify, which links number, predicates and mesh_data only) off the pitcher.

add_library(tents_number STATIC
  src/number/rational.cpp
  src/number/parse.cpp
  src/number/format.cpp
  src/number/dyadic.cpp
)
target_include_directories(tents_number PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Imported targets (system headers): what the installed package's users find again.
target_link_libraries(tents_number PUBLIC Boost::headers GMP::GMP)

# Header-only: the predicates are templates over the number type (their filter statistics
# live in tents_number).
add_library(tents_predicates INTERFACE)
target_link_libraries(tents_predicates INTERFACE tents_number)

# Header-only: what readers produce (mesh_data.hpp, plain arrays of rationals), shared by the
# space mesh and the certifier.
add_library(tents_mesh_data INTERFACE)
target_link_libraries(tents_mesh_data INTERFACE tents_number)

add_library(tents_mesh STATIC
  src/mesh/space_mesh.cpp
  src/mesh/space_mesh_measure.cpp
  src/mesh/space_mesh_validation.cpp
)
target_link_libraries(tents_mesh PUBLIC tents_mesh_data tents_predicates tents_number)

# The cone type a field hands out is tents/predicates/cone.hpp (a plain struct), hence the
# header-only predicates.
add_library(tents_field STATIC
  src/field/cone_field.cpp
  src/field/exact_cone.cpp
  src/field/enclosure.cpp
)
target_link_libraries(tents_field PUBLIC tents_predicates tents_number)

add_library(tents_pitch STATIC
  src/pitch/pitcher.cpp
  src/pitch/default_heuristic.cpp
  src/pitch/pitch_slab.cpp
  src/pitch/apex_for_own_cone.cpp
  src/pitch/progress_mode.cpp
  src/pitch/element_reach.cpp
  src/pitch/element_reach_rule.cpp
  src/pitch/box_rule.cpp
  src/pitch/erickson_rule.cpp
  src/pitch/ngstents_rules.cpp
  src/pitch/ngstents_vol_rule.cpp
  src/pitch/double_reference_pitcher.cpp
  src/pitch/parallel_pitch.cpp
)
target_link_libraries(tents_pitch PUBLIC tents_mesh tents_field tents_predicates tents_number)
# oneTBB (Debian libtbb-dev) runs the round schedule's tents on several threads
# (tents/pitch/parallel_pitch.hpp); without it the same rounds run on one thread, with the
# same output.
find_package(TBB CONFIG QUIET)
if(TBB_FOUND)
  target_link_libraries(tents_pitch PRIVATE TBB::tbb)
  set_source_files_properties(src/pitch/parallel_pitch.cpp PROPERTIES
                              COMPILE_DEFINITIONS TENTS_PITCH_TBB)
  message(STATUS "pitch: rounds on several threads with oneTBB ${TBB_VERSION}")
else()
  message(STATUS "pitch: oneTBB not found, rounds on one thread")
endif()

# The whole kernel, for the programs, tests and readers that use all of it.
add_library(tents_kernel INTERFACE)
target_link_libraries(tents_kernel INTERFACE tents_number tents_predicates tents_mesh_data
                                             tents_mesh tents_field tents_pitch)

# Installed and exported as tents::number, ..., tents::kernel (cmake/TentsPackage.cmake).
set(TENTS_KERNEL_LIBRARIES tents_number tents_predicates tents_mesh_data tents_mesh tents_field
                           tents_pitch tents_kernel)
foreach(library IN LISTS TENTS_KERNEL_LIBRARIES)
  string(REPLACE "tents_" "" export_name ${library})
  set_target_properties(${library} PROPERTIES EXPORT_NAME ${export_name})
  add_library(tents::${export_name} ALIAS ${library})
endforeach()
install(TARGETS ${TENTS_KERNEL_LIBRARIES} EXPORT tentsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT devel)

if(TENTS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
