# SPDX-License-Identifier: MIT
# sweepcircle::c -- the C API: a C99 header and a small compiled library (C++ inside) that
# C programs link, and Fortran programs through the iso_c_binding module in fortran/.
# Static unless BUILD_SHARED_LIBS; position-independent either way, so it can go into a host's
# shared library or Python/Fortran extension module.
add_library(sweepcircle_c src/sweepcircle_c.cpp src/sweepcircle_constrained_c.cpp)
add_library(sweepcircle::c ALIAS sweepcircle_c)
set_target_properties(sweepcircle_c PROPERTIES
  EXPORT_NAME c
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden          # only the SWEEPCIRCLE_C_API functions are exported
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(sweepcircle_c PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sweepcircle_c PRIVATE sweepcircle::triangulation)
# The warning flags as options, not as a link to sweepcircle_warnings: a static library's private
# links are exported ($<LINK_ONLY:...>, also into the build tree's package), and
# sweepcircle_warnings is no part of the package.
target_compile_options(sweepcircle_c PRIVATE $<TARGET_PROPERTY:sweepcircle_warnings,INTERFACE_COMPILE_OPTIONS>)
target_compile_definitions(sweepcircle_c PRIVATE SWEEPCIRCLE_VERSION_STRING="${PROJECT_VERSION}")
get_target_property(_sweepcircle_c_type sweepcircle_c TYPE)
if(_sweepcircle_c_type STREQUAL "SHARED_LIBRARY")
  target_compile_definitions(sweepcircle_c PUBLIC SWEEPCIRCLE_C_SHARED PRIVATE SWEEPCIRCLE_C_BUILDING)
endif()

# A C or Fortran program linking the C API also needs the C++ runtime: the libraries the C++
# compiler links that a C compiler does not (libstdc++ and libm with GCC; libc++ with clang's).
# One list, for the CMake target here and the pkg-config file (cmake/SweepcircleInstall.cmake).
set(_sweepcircle_cxx_runtime "")
foreach(_lib IN LISTS CMAKE_CXX_IMPLICIT_LINK_LIBRARIES)
  if(NOT _lib IN_LIST CMAKE_C_IMPLICIT_LINK_LIBRARIES AND NOT _lib MATCHES "^(c|gcc|gcc_s|gcc_eh)$"
     AND NOT _lib IN_LIST _sweepcircle_cxx_runtime)
    list(APPEND _sweepcircle_cxx_runtime ${_lib})
  endif()
endforeach()
set(SWEEPCIRCLE_CXX_RUNTIME_LIBRARIES "${_sweepcircle_cxx_runtime}" CACHE INTERNAL
  "what a C linker must add to link sweepcircle::c (static)")
if(_sweepcircle_c_type STREQUAL "STATIC_LIBRARY")
  # A usage requirement, so a project with LANGUAGES C only links (a shared library records its
  # C++ runtime itself).
  target_link_libraries(sweepcircle_c INTERFACE ${_sweepcircle_cxx_runtime})
endif()

# The Fortran bindings are source (a .mod file is compiler-specific): users compile this file.
set(sweepcircle_FORTRAN_MODULE_SOURCE "${CMAKE_CURRENT_SOURCE_DIR}/fortran/sweepcircle.f90"
  CACHE INTERNAL "the sweepcircle Fortran module (iso_c_binding interface to sweepcircle::c)")
