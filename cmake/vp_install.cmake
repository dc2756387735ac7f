# Install rules of voroplan (included from the top-level CMakeLists when VP_INSTALL is on), the
# package config files for find_package(voroplan CONFIG), voroplan.pc, and the Debian package (CPack).
# Layout (GNUInstallDirs, relative to the prefix):
#   include/voroplan/*.h                  the library's headers, vp_version.h, vp_host_config.h
#   <libdir>/libvoroplan.a                the default (firmware) capacities, built for this target
#   <libdir>/libvoroplan_host.a           the host capacities (host builds only)
#   <libdir>/cmake/voroplan/              voroplanConfig.cmake, ...Version.cmake, voroplanTargets.cmake
#   <libdir>/pkgconfig/voroplan.pc
#   share/voroplan/voroplan.cmake, src/   vp_add_library() and the library's sources, for a project
#                                         that builds its own configuration (capacities, float, ...)
#   share/voroplan/lcmtypes/*.lcm         the LCM message definitions (lcmtypes/CMakeLists.txt adds
#                                         the generated Python package and the Java jar)
#   bin/                                  the programs (apps/*/CMakeLists.txt)
include(CMakePackageConfigHelpers)

set(VP_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/voroplan)
set(VP_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/voroplan)

set(vp_targets voroplan)
if(TARGET voroplan_host)
    list(APPEND vp_targets voroplan_host)
endif()
install(TARGETS ${vp_targets} EXPORT voroplanTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lib/include/voroplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
    FILES_MATCHING PATTERN "*.h")
install(FILES ${VP_VERSION_INCLUDE}/voroplan/vp_version.h
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/voroplan)
if(TARGET voroplan_host)
    install(FILES ${PROJECT_SOURCE_DIR}/apps/common/vp_host_config.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/voroplan)
endif()
install(EXPORT voroplanTargets NAMESPACE voroplan:: DESTINATION ${VP_INSTALL_CMAKEDIR})

# vp_add_library from the installed tree
install(FILES ${PROJECT_SOURCE_DIR}/lib/voroplan.cmake DESTINATION ${VP_INSTALL_DATADIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lib/src/ DESTINATION ${VP_INSTALL_DATADIR}/src
    FILES_MATCHING PATTERN "*.c" PATTERN "*.h")

# The message definitions (the generated code is installed by lcmtypes/CMakeLists.txt).
file(GLOB vp_lcm_defs ${PROJECT_SOURCE_DIR}/lcmtypes/*.lcm)
if(vp_lcm_defs)
    install(FILES ${vp_lcm_defs} DESTINATION ${VP_INSTALL_DATADIR}/lcmtypes)
endif()

# What the installed libvoroplan.a was built for: the config file imports the targets only into a
# project that builds for the same system, processor and (firmware) CPU flags; any other project
# still gets vp_add_library.
if(CMAKE_CROSSCOMPILING)
    set(VP_BUILT_FOR "${CMAKE_SYSTEM_NAME};${CMAKE_SYSTEM_PROCESSOR};${VP_ARM_FLAGS}")
    set(VP_PC_CFLAGS "-DVP_REAL_FLOAT -DVP_NO_ASSERT")
    set(VP_PC_LIBS "")
else()
    set(VP_BUILT_FOR "${CMAKE_SYSTEM_NAME};${CMAKE_SYSTEM_PROCESSOR};")
    set(VP_PC_CFLAGS "")
    set(VP_PC_LIBS " -lm")
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/voroplanConfig.cmake.in
    ${PROJECT_BINARY_DIR}/voroplanConfig.cmake
    INSTALL_DESTINATION ${VP_INSTALL_CMAKEDIR}
    PATH_VARS CMAKE_INSTALL_INCLUDEDIR VP_INSTALL_DATADIR)
# 0.x: a minor version may break the API
write_basic_package_version_file(${PROJECT_BINARY_DIR}/voroplanConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT) # the config file checks the target itself
install(FILES ${PROJECT_BINARY_DIR}/voroplanConfig.cmake ${PROJECT_BINARY_DIR}/voroplanConfigVersion.cmake
    DESTINATION ${VP_INSTALL_CMAKEDIR})

# voroplan.pc, relocatable (prefix from ${pcfiledir}): `cmake --install --prefix` anywhere works.
file(RELATIVE_PATH VP_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
string(REGEX REPLACE "/$" "" VP_PC_TO_PREFIX "${VP_PC_TO_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/voroplan.pc.in ${PROJECT_BINARY_DIR}/voroplan.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/voroplan.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# Documentation
# docs/ keeps its place beside README.md, so that the relative links between them still work
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})


# The example Python client of vp_daemon (apps/python/vp_client.py)
if(EXISTS ${PROJECT_SOURCE_DIR}/apps/python/vp_client.py)
    install(PROGRAMS ${PROJECT_SOURCE_DIR}/apps/python/vp_client.py DESTINATION ${VP_INSTALL_DATADIR}/examples)
endif()

include(${PROJECT_SOURCE_DIR}/cmake/vp_cpack.cmake)
