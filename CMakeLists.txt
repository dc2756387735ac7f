# 3.21: PROJECT_IS_TOP_LEVEL (Debian 12 has 3.25).
cmake_minimum_required(VERSION 3.21)
# The one version source: vp_version.h (VP_VERSION_*), vp_plan --version, voroplan.pc, the package
# config file and the Debian package all take it from here.
project(voroplan VERSION 0.1.0 LANGUAGES C)

# Programs and tests only when voroplan is the project being built: add_subdirectory() and
# FetchContent users get the library targets (and vp_add_library) only.
option(VP_BUILD_APPS "Build the host programs (vp_plan ...)" ${PROJECT_IS_TOP_LEVEL})
option(VP_BUILD_TESTS "Build the CMocka unit tests and the app tests" ${PROJECT_IS_TOP_LEVEL})
option(VP_INSTALL "Install rules and the package (cmake --install, CPack)" ${PROJECT_IS_TOP_LEVEL})

if(CMAKE_CROSSCOMPILING)
    set(VP_BUILD_APPS OFF CACHE BOOL "" FORCE)
    set(VP_BUILD_TESTS OFF CACHE BOOL "" FORCE)
endif()

# The strict flag set of lib/. Generated and test code get lighter flags.
set(VP_STRICT_FLAGS -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wmissing-prototypes
    -Wdouble-promotion -Werror -ffp-contract=off)
set(VP_LIGHT_FLAGS -Wall -Wextra -Wno-unused-parameter -ffp-contract=off)

include(GNUInstallDirs)
# vp_version.h, generated into the build tree, included as <voroplan/vp_version.h>
set(VP_VERSION_INCLUDE ${PROJECT_BINARY_DIR}/include)
configure_file(cmake/vp_version.h.in ${VP_VERSION_INCLUDE}/voroplan/vp_version.h @ONLY)
set(VP_ADD_LIBRARY_INSTALL_INCLUDE ${CMAKE_INSTALL_INCLUDEDIR})
include(lib/voroplan.cmake)

# The library at its default (firmware) capacities, vp_real = double on the host, float on targets
# (asserts compiled out there: newlib's assert would pull in fiprintf).
if(CMAKE_CROSSCOMPILING)
    # a .su (frame sizes) and a .ci (call graph) file beside every object: tools/fw_check, tools/budget
    add_compile_options(-fstack-usage -fcallgraph-info=su)
    vp_add_library(voroplan FLOAT NO_ASSERT)
else()
    vp_add_library(voroplan)
endif()
add_library(voroplan::voroplan ALIAS voroplan)

if(NOT CMAKE_CROSSCOMPILING)
    # Host capacities (10,000+ obstacles) for the programs, in double and float.
    vp_add_library(voroplan_host CONFIG_FILE ${CMAKE_CURRENT_SOURCE_DIR}/apps/common/vp_host_config.h
                   INSTALL_CONFIG_FILE voroplan/vp_host_config.h)
    add_library(voroplan::voroplan_host ALIAS voroplan_host)
    if(VP_BUILD_APPS OR VP_BUILD_TESTS)
        vp_add_library(voroplan_host_f FLOAT CONFIG_FILE ${CMAKE_CURRENT_SOURCE_DIR}/apps/common/vp_host_config.h)
    endif()
    if(NOT PROJECT_IS_TOP_LEVEL AND NOT VP_INSTALL)
        # a project that takes voroplan in builds the host configuration only when it links it (or
        # when it installs voroplan with it, VP_INSTALL)
        set_target_properties(voroplan_host PROPERTIES EXCLUDE_FROM_ALL ON)
    endif()
endif()

# Firmware builds (toolchain files in tools/toolchains): the bare-metal example and, in the *-tests
# presets, the unit tests cross-built and run under qemu-system-arm ($VP_QEMU_MACHINE of the toolchain).
if(CMAKE_CROSSCOMPILING)
    option(VP_FW_EXAMPLE "Firmware builds: apps/fw_example and its QEMU run" ON)
    option(VP_TARGET_TESTS "Firmware builds: the unit tests on the QEMU board (tests/target)" OFF)
    find_program(VP_QEMU qemu-system-arm)
    find_program(VP_TIMEOUT timeout)
    if(VP_FW_EXAMPLE OR VP_TARGET_TESTS)
        enable_testing()
    endif()
    if(VP_FW_EXAMPLE)
        add_subdirectory(apps/fw_example)
    endif()
    if(VP_TARGET_TESTS)
        add_subdirectory(tests/target)
    endif()
endif()

if(VP_BUILD_APPS)
    add_subdirectory(apps)
endif()

if(VP_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()

if(VP_INSTALL)
    include(cmake/vp_install.cmake)
    # the install, package and consumer tests (host builds)
    # (not in sanitizer builds: their flags do not reach the consumer projects, and the host preset
    # runs these tests already)
    if(VP_BUILD_TESTS AND NOT CMAKE_CROSSCOMPILING AND NOT CMAKE_C_FLAGS MATCHES "-fsanitize"
       AND EXISTS ${PROJECT_SOURCE_DIR}/tests/install/CMakeLists.txt)
        add_subdirectory(tests/install)
    endif()
endif()
