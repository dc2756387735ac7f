# The Debian package: `cpack -G DEB` in the build directory (or `cmake --build . --target package`)
# writes voroplan_<version>_<arch>.deb with everything `cmake --install` installs, under /usr.
set(CPACK_PACKAGE_NAME voroplan)
set(CPACK_PACKAGE_VENDOR "voroplan")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Voronoi-diagram path planner for mobile robots")
set(CPACK_PACKAGE_DESCRIPTION "voroplan plans collision-free paths on a Voronoi/power roadmap of \
inflated obstacle circles (static allocation C99 library for microcontrollers), with the vp_plan \
command-line planner, the vp_daemon LCM service, the LCM message types (C, Python, Java) and the \
CMake/pkg-config files to build against the library.")
set(CPACK_PACKAGE_CONTACT "voroplan maintainers <voroplan@localhost>")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)          # voroplan_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS OFF)           # fixed list below (dpkg-shlibdeps needs a debian/ tree)
# the programs' shared libraries (Debian 12 names); python3 for the message classes
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libc6, libcjson1")
if(VP_HAVE_LCM)
    string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", liblcm1, libccd2, libglib2.0-0")
    set(CPACK_DEBIAN_PACKAGE_SUGGESTS "python3, liblcm-java, libjchart2d-java, default-jre-headless")
endif()
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION}")
set(CPACK_SOURCE_GENERATOR "")
include(CPack)
