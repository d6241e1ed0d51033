add_subdirectory(certify)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/properties/CMakeLists.txt AND TENTS_BUILD_TESTS AND TENTS_BUILD_PROPERTIES)
  add_subdirectory(properties)
endif()

# Every object of the certifier linked with its own dependencies and nothing else: this
# fails to link if the certifier calls into a kernel layer it must not use (the space mesh,
# the fields, the pitcher; kernel/CMakeLists.txt). Programs that link the certifier link the
# whole kernel too, so they would not notice.
if(TENTS_BUILD_TESTS AND CMAKE_VERSION VERSION_GREATER_EQUAL 3.24)
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/certify_link_check.cpp
       CONTENT "int main() { return 0; }\n")
  add_executable(certify_link_check ${CMAKE_CURRENT_BINARY_DIR}/certify_link_check.cpp)
  target_link_libraries(certify_link_check PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,tents_certify>")
  add_test(NAME certify.links_without_mesh_field_or_pitch COMMAND certify_link_check)
  set_tests_properties(certify.links_without_mesh_field_or_pitch PROPERTIES LABELS certify)
endif()
