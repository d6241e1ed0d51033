# GMP (Debian libgmp-dev) as the imported target GMP::GMP. GMP ships no CMake package, so
# both this build and the installed tents package (tentsConfig.cmake) find it through this
# module; the cache variables are the ones the top-level CMakeLists.txt used before.
find_library(GMP_LIBRARY gmp)
find_path(GMP_INCLUDE_DIR gmp.h)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(GMP REQUIRED_VARS GMP_LIBRARY GMP_INCLUDE_DIR)
if(GMP_FOUND AND NOT TARGET GMP::GMP)
  add_library(GMP::GMP UNKNOWN IMPORTED)
  set_target_properties(GMP::GMP PROPERTIES IMPORTED_LOCATION "${GMP_LIBRARY}"
                                            INTERFACE_INCLUDE_DIRECTORIES "${GMP_INCLUDE_DIR}")
endif()
mark_as_advanced(GMP_LIBRARY GMP_INCLUDE_DIR)
