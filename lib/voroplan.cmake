# vp_add_library(NAME [FLOAT] [NO_ASSERT] [CONFIG_FILE path])
# One build of lib/ for one configuration: capacities (VP_CONFIG_FILE), number type and asserts are
# compile-time, so each configuration is its own static library. The definitions are PUBLIC, so code
# that links the target sees the same vp_config.h values as the library.
set(VP_LIB_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/src/vp_predicates.c
    ${CMAKE_CURRENT_LIST_DIR}/src/vp_circles.c
    ${CMAKE_CURRENT_LIST_DIR}/src/vp_triangulation.c
    ${CMAKE_CURRENT_LIST_DIR}/src/vp_search.c
    ${CMAKE_CURRENT_LIST_DIR}/src/vp_roadmap.c
    ${CMAKE_CURRENT_LIST_DIR}/src/vp_path.c
    ${CMAKE_CURRENT_LIST_DIR}/src/vp_planner.c
)
set(VP_LIB_INCLUDE ${CMAKE_CURRENT_LIST_DIR}/include)

function(vp_add_library name)
    cmake_parse_arguments(ARG "FLOAT;NO_ASSERT" "CONFIG_FILE" "" ${ARGN})
    add_library(${name} STATIC ${VP_LIB_SOURCES})
    target_include_directories(${name} PUBLIC ${VP_LIB_INCLUDE})
    target_compile_options(${name} PRIVATE ${VP_STRICT_FLAGS})
    if(ARG_FLOAT)
        target_compile_definitions(${name} PUBLIC VP_REAL_FLOAT)
    endif()
    if(ARG_NO_ASSERT)
        target_compile_definitions(${name} PUBLIC VP_NO_ASSERT)
    endif()
    if(ARG_CONFIG_FILE)
        target_compile_definitions(${name} PUBLIC "VP_CONFIG_FILE=\"${ARG_CONFIG_FILE}\"")
    endif()
    if(NOT CMAKE_CROSSCOMPILING)
        target_link_libraries(${name} PUBLIC m)
    endif()
endfunction()
