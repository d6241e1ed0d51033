add_subdirectory(certify)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/properties/CMakeLists.txt AND TENTS_BUILD_TESTS AND TENTS_BUILD_PROPERTIES)
  add_subdirectory(properties)
endif()
