# `cmake --install build --prefix P`: the CLI in P/bin, the libraries in P/lib, the public headers
# in P/include/haff (included as <haff/md/...>, <haff/theory/...>, <haff/validation/...>,
# <haff/version.hpp>), the example configurations, scenarios and scripts in P/share/haff
# (cmake/HaffShare.cmake), and the CMake package in P/lib/cmake/haff, so that a downstream project's
#   find_package(haff 0.1 REQUIRED)
#   target_link_libraries(app PRIVATE haff::md haff::theory haff::validation)
# finds the targets and their dependencies (cmake/haffConfig.cmake.in). The Python module has
# its own install rule next to its target; it installs under P's site-packages, beside these.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(HAFF_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/haff)
set(HAFF_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/haff)  # the headers; P/include is the include path

# Exported names: haff::md, haff::theory, haff::validation, and the layers and helpers they link.
set(haff_exported_targets haff_md haff_md_core haff_md_config haff_md_io haff_md_run haff_theory haff_validation
                          haff_random123 haff_fftw3 haff_build_flags)
foreach(target IN LISTS haff_exported_targets)
  string(REGEX REPLACE "^haff_" "" name ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
endforeach()

install(TARGETS haff RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${haff_exported_targets} EXPORT haffTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The headers, their includes of each other given the haff/ prefix (cmake/HaffInstallHeaders.cmake).
install(CODE "set(HAFF_SOURCE \"${CMAKE_SOURCE_DIR}\")
set(HAFF_STAGE \"${CMAKE_BINARY_DIR}/install-headers\")
set(HAFF_INCLUDE_DESTINATION \"\${CMAKE_INSTALL_PREFIX}/${HAFF_INSTALL_INCLUDEDIR}\")
include(\"${CMAKE_SOURCE_DIR}/cmake/HaffInstallHeaders.cmake\")")
install(FILES ${CMAKE_BINARY_DIR}/generated/haff/version.hpp ${CMAKE_BINARY_DIR}/generated/haff/git_commit.hpp
        DESTINATION ${HAFF_INSTALL_INCLUDEDIR})

install(EXPORT haffTargets NAMESPACE haff:: DESTINATION ${HAFF_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/haffConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/package/haffConfig.cmake
                              INSTALL_DESTINATION ${HAFF_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the API, so only the same minor version is compatible.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/package/haffConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/package/haffConfig.cmake ${CMAKE_BINARY_DIR}/package/haffConfigVersion.cmake
        DESTINATION ${HAFF_INSTALL_CMAKEDIR})
