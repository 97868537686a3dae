# SPDX-License-Identifier: MIT
# `cmake --install`: headers, the sweepcircle::c library, the CMake package
# (lib/cmake/sweepcircle: sweepcircleConfig.cmake, ...ConfigVersion.cmake, ...Targets.cmake)
# and a pkg-config file (lib/pkgconfig/sweepcircle.pc).
# The build tree is a CMake package too, made from the same template: find_package(sweepcircle
# CONFIG) with -Dsweepcircle_DIR=<this build tree> uses the library without installing it.
option(SWEEPCIRCLE_INSTALL "Generate sweepcircle's install rules (also when used as a subproject)" ON)
if(NOT SWEEPCIRCLE_INSTALL)
  return()
endif()
include(CMakePackageConfigHelpers)

set(SWEEPCIRCLE_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/sweepcircle" CACHE STRING
  "Where sweepcircleConfig.cmake is installed, relative to the prefix")
set(SWEEPCIRCLE_INSTALL_PKGCONFIGDIR "${CMAKE_INSTALL_LIBDIR}/pkgconfig" CACHE STRING
  "Where sweepcircle.pc is installed, relative to the prefix")
mark_as_advanced(SWEEPCIRCLE_INSTALL_CMAKEDIR SWEEPCIRCLE_INSTALL_PKGCONFIGDIR)

# Both header trees land in one include/sweepcircle/.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/kernel/include/sweepcircle"
                  "${PROJECT_SOURCE_DIR}/triangulation/include/sweepcircle"
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}" COMPONENT sweepcircle_development
        FILES_MATCHING PATTERN "*.h")
install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" DESTINATION "${CMAKE_INSTALL_DOCDIR}"
        COMPONENT sweepcircle_development)

set(_sweepcircle_targets sweepcircle_kernel sweepcircle_triangulation)
set(SWEEPCIRCLE_HAVE_CAPI OFF)
if(TARGET sweepcircle_c)
  set(SWEEPCIRCLE_HAVE_CAPI ON)
  list(APPEND _sweepcircle_targets sweepcircle_c)
  install(FILES "${PROJECT_SOURCE_DIR}/capi/include/sweepcircle/sweepcircle.h"
                "${PROJECT_SOURCE_DIR}/capi/include/sweepcircle/sweepcircle_constrained.h"
          DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/sweepcircle" COMPONENT sweepcircle_development)
  install(FILES "${sweepcircle_FORTRAN_MODULE_SOURCE}"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/sweepcircle/fortran" COMPONENT sweepcircle_development)
endif()

install(TARGETS ${_sweepcircle_targets} EXPORT sweepcircleTargets
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT sweepcircle_development
        LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT sweepcircle_runtime
        RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT sweepcircle_runtime
        INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(EXPORT sweepcircleTargets NAMESPACE sweepcircle:: FILE sweepcircleTargets.cmake
        DESTINATION "${SWEEPCIRCLE_INSTALL_CMAKEDIR}" COMPONENT sweepcircle_development)
# The same targets for the build tree (headers from the source tree, the library from here).
export(EXPORT sweepcircleTargets NAMESPACE sweepcircle::
       FILE "${PROJECT_BINARY_DIR}/sweepcircleTargets.cmake")

# The config file re-finds what the exported targets name: Boost::headers, and GMP when this
# build used it (with this build's GMP as the first place to look).
set(SWEEPCIRCLE_BOOST_MIN_VERSION 1.71)  # as cmake/SweepcircleDependencies.cmake requires
set(SWEEPCIRCLE_GMP_LIBRARY_DIR "")
if(SWEEPCIRCLE_HAVE_GMP)
  get_filename_component(SWEEPCIRCLE_GMP_LIBRARY_DIR "${GMP_LIBRARY}" DIRECTORY)
endif()
# One template, configured twice: for the prefix (paths relative to it, so the installed tree
# can move) and for the build tree (the Fortran module from the source tree).
set(SWEEPCIRCLE_FORTRAN_MODULE_INSTALLED "${CMAKE_INSTALL_DATADIR}/sweepcircle/fortran/sweepcircle.f90")
set(SWEEPCIRCLE_FORTRAN_MODULE "${SWEEPCIRCLE_FORTRAN_MODULE_INSTALLED}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/sweepcircleConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/CMakeFiles/sweepcircle-install/sweepcircleConfig.cmake"
  INSTALL_DESTINATION "${SWEEPCIRCLE_INSTALL_CMAKEDIR}"
  PATH_VARS SWEEPCIRCLE_FORTRAN_MODULE)
set(SWEEPCIRCLE_FORTRAN_MODULE "${PROJECT_SOURCE_DIR}/capi/fortran/sweepcircle.f90")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/sweepcircleConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/sweepcircleConfig.cmake"
  INSTALL_DESTINATION "${PROJECT_BINARY_DIR}" INSTALL_PREFIX "${PROJECT_BINARY_DIR}"
  PATH_VARS SWEEPCIRCLE_FORTRAN_MODULE)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/sweepcircleConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/CMakeFiles/sweepcircle-install/sweepcircleConfig.cmake"
              "${PROJECT_BINARY_DIR}/sweepcircleConfigVersion.cmake"
        DESTINATION "${SWEEPCIRCLE_INSTALL_CMAKEDIR}" COMPONENT sweepcircle_development)

# pkg-config: prefix relative to the .pc file, so an installed tree can be moved.
if(IS_ABSOLUTE "${SWEEPCIRCLE_INSTALL_PKGCONFIGDIR}")
  set(SWEEPCIRCLE_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH _sweepcircle_up "/p/${SWEEPCIRCLE_INSTALL_PKGCONFIGDIR}" "/p")
  string(REGEX REPLACE "/$" "" _sweepcircle_up "${_sweepcircle_up}")
  set(SWEEPCIRCLE_PC_PREFIX "\${pcfiledir}/${_sweepcircle_up}")
endif()
set(SWEEPCIRCLE_PC_CFLAGS "")
set(SWEEPCIRCLE_PC_REQUIRES "")
set(SWEEPCIRCLE_PC_LIBS "")
set(SWEEPCIRCLE_PC_LIBS_PRIVATE "")
set(SWEEPCIRCLE_PC_VARIABLES "")
foreach(_dir IN LISTS Boost_INCLUDE_DIRS)
  if(NOT _dir IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
    string(APPEND SWEEPCIRCLE_PC_CFLAGS " -I${_dir}")
  endif()
endforeach()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  string(APPEND SWEEPCIRCLE_PC_CFLAGS " -ffp-contract=off")  # see kernel/CMakeLists.txt
endif()
if(SWEEPCIRCLE_HAVE_GMP)
  string(APPEND SWEEPCIRCLE_PC_CFLAGS " -DSWEEPCIRCLE_HAVE_GMP=1")
  set(SWEEPCIRCLE_PC_REQUIRES "gmp")
endif()
if(SWEEPCIRCLE_HAVE_CAPI)
  set(SWEEPCIRCLE_PC_LIBS "-L\${libdir} -lsweepcircle_c")
  # `pkg-config --variable=fortran_module sweepcircle`: the Fortran bindings' source.
  set(SWEEPCIRCLE_PC_VARIABLES "fortran_module=\${prefix}/${SWEEPCIRCLE_FORTRAN_MODULE_INSTALLED}")
  # The C++ runtime (see capi/CMakeLists.txt). Static library: needed always, so in Libs.
  set(_sweepcircle_cxx_runtime "")
  foreach(_lib IN LISTS SWEEPCIRCLE_CXX_RUNTIME_LIBRARIES)
    string(APPEND _sweepcircle_cxx_runtime " -l${_lib}")
  endforeach()
  get_target_property(_sweepcircle_c_type sweepcircle_c TYPE)
  if(_sweepcircle_c_type STREQUAL "STATIC_LIBRARY")
    string(APPEND SWEEPCIRCLE_PC_LIBS "${_sweepcircle_cxx_runtime}")
  else()
    set(SWEEPCIRCLE_PC_LIBS_PRIVATE "${_sweepcircle_cxx_runtime}")
  endif()
endif()
configure_file("${PROJECT_SOURCE_DIR}/cmake/sweepcircle.pc.in" "${PROJECT_BINARY_DIR}/sweepcircle.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/sweepcircle.pc"
        DESTINATION "${SWEEPCIRCLE_INSTALL_PKGCONFIGDIR}" COMPONENT sweepcircle_development)
