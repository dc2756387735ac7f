# vp_add_library(NAME [FLOAT] [NO_ASSERT] [CONFIG_FILE path])
# One build of lib/ for one configuration: capacities (VP_CONFIG_FILE), number type and asserts are
# compile-time, so each configuration is its own static library. The definitions are PUBLIC, so code
# that links the target sees the same vp_config.h values as the library.
#
# Used in two places: from the source tree (the top-level CMakeLists includes this file from lib/),
# and from an installed tree (share/voroplan/voroplan.cmake, included by find_package(voroplan),
# which sets VP_LIB_SOURCE_DIR and VP_LIB_INCLUDE to the installed sources and headers first).
if(NOT DEFINED VP_LIB_SOURCE_DIR)
    set(VP_LIB_SOURCE_DIR ${CMAKE_CURRENT_LIST_DIR}/src)
endif()
if(NOT DEFINED VP_LIB_INCLUDE)
    set(VP_LIB_INCLUDE ${CMAKE_CURRENT_LIST_DIR}/include)
endif()
# The library's warning set. The voroplan build itself sets it first, with -Werror; a
# project building a custom configuration from the installed tree gets it without -Werror (its
# compiler may be newer than the ones the library was checked with).
if(NOT DEFINED VP_STRICT_FLAGS)
    if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
        set(VP_STRICT_FLAGS -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wmissing-prototypes
            -Wdouble-promotion -ffp-contract=off)
    else()
        set(VP_STRICT_FLAGS "")
    endif()
endif()
set(VP_LIB_SOURCES
    ${VP_LIB_SOURCE_DIR}/vp_predicates.c
    ${VP_LIB_SOURCE_DIR}/vp_circles.c
    ${VP_LIB_SOURCE_DIR}/vp_cover.c
    ${VP_LIB_SOURCE_DIR}/vp_triangulation.c
    ${VP_LIB_SOURCE_DIR}/vp_search.c
    ${VP_LIB_SOURCE_DIR}/vp_roadmap.c
    ${VP_LIB_SOURCE_DIR}/vp_path.c
    ${VP_LIB_SOURCE_DIR}/vp_planner.c
)

# VP_ADD_LIBRARY_INSTALL_INCLUDE (set by the voroplan build): the include directory of the installed
# tree, recorded in the exported targets. VP_VERSION_INCLUDE: where vp_version.h was generated.
# The function reads them from global properties: a project that took voroplan in with
# add_subdirectory() calls it from its own directory, where voroplan's variables are not visible.
set_property(GLOBAL PROPERTY VP_LIB_SOURCES ${VP_LIB_SOURCES})
set_property(GLOBAL PROPERTY VP_LIB_INCLUDE ${VP_LIB_INCLUDE})
set_property(GLOBAL PROPERTY VP_STRICT_FLAGS ${VP_STRICT_FLAGS})
set_property(GLOBAL PROPERTY VP_VERSION_INCLUDE ${VP_VERSION_INCLUDE})
set_property(GLOBAL PROPERTY VP_ADD_LIBRARY_INSTALL_INCLUDE ${VP_ADD_LIBRARY_INSTALL_INCLUDE})

function(vp_add_library name)
    cmake_parse_arguments(ARG "FLOAT;NO_ASSERT;POWER_ONLY" "CONFIG_FILE;INSTALL_CONFIG_FILE" "" ${ARGN})
    foreach(v VP_LIB_SOURCES VP_LIB_INCLUDE VP_STRICT_FLAGS VP_VERSION_INCLUDE VP_ADD_LIBRARY_INSTALL_INCLUDE)
        get_property(${v} GLOBAL PROPERTY ${v})
    endforeach()
    add_library(${name} STATIC ${VP_LIB_SOURCES})
    target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${VP_LIB_INCLUDE}>)
    if(VP_VERSION_INCLUDE)
        target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${VP_VERSION_INCLUDE}>)
    endif()
    if(VP_ADD_LIBRARY_INSTALL_INCLUDE)
        target_include_directories(${name} PUBLIC $<INSTALL_INTERFACE:${VP_ADD_LIBRARY_INSTALL_INCLUDE}>)
    endif()
    target_compile_options(${name} PRIVATE ${VP_STRICT_FLAGS})
    if(ARG_FLOAT)
        target_compile_definitions(${name} PUBLIC VP_REAL_FLOAT)
    endif()
    if(ARG_NO_ASSERT)
        target_compile_definitions(${name} PUBLIC VP_NO_ASSERT)
    endif()
    if(ARG_POWER_ONLY)
        target_compile_definitions(${name} PUBLIC VP_NO_VORONOI_MODE)
    endif()
    if(ARG_CONFIG_FILE)
        # INSTALL_CONFIG_FILE: how the installed tree names the same header (an include path)
        if(ARG_INSTALL_CONFIG_FILE)
            target_compile_definitions(${name} PUBLIC
                "$<BUILD_INTERFACE:VP_CONFIG_FILE=\"${ARG_CONFIG_FILE}\">"
                "$<INSTALL_INTERFACE:VP_CONFIG_FILE=\"${ARG_INSTALL_CONFIG_FILE}\">")
        else()
            target_compile_definitions(${name} PUBLIC "VP_CONFIG_FILE=\"${ARG_CONFIG_FILE}\"")
        endif()
    endif()
    if(NOT CMAKE_CROSSCOMPILING)
        target_link_libraries(${name} PUBLIC m)
    endif()
endfunction()
