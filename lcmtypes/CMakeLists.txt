# The LCM message types (package voroplan), generated into the build tree with `lcm-gen -c` at build
# time and compiled with the light flags (generated code is not held to lib/'s -Werror set).
# Target: voroplan_lcmtypes (static), include directory with voroplan_*_t.h.
# Included from apps/CMakeLists.txt only when pkg-config finds lcm (tools/setup --lcm).
find_program(VP_LCM_GEN lcm-gen REQUIRED)

set(VP_LCM_TYPES pose_t obstacle_t map_t detection_t plan_request_t path_t roadmap_t status_t forget_t move_t)
set(VP_LCM_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(lcm_srcs "")
set(lcm_hdrs "")
set(lcm_defs "")
foreach(t IN LISTS VP_LCM_TYPES)
    list(APPEND lcm_defs ${CMAKE_CURRENT_SOURCE_DIR}/${t}.lcm)
    list(APPEND lcm_srcs ${VP_LCM_GEN_DIR}/voroplan_${t}.c)
    list(APPEND lcm_hdrs ${VP_LCM_GEN_DIR}/voroplan_${t}.h)
endforeach()

# lcm-gen exits 0 without writing anything when the output directory is missing: create it first.
add_custom_command(
    OUTPUT ${lcm_srcs} ${lcm_hdrs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${VP_LCM_GEN_DIR}
    COMMAND ${VP_LCM_GEN} -c --c-cpath ${VP_LCM_GEN_DIR} --c-hpath ${VP_LCM_GEN_DIR} ${lcm_defs}
    DEPENDS ${lcm_defs}
    COMMENT "lcm-gen -c: voroplan message types"
    VERBATIM)

add_library(voroplan_lcmtypes STATIC ${lcm_srcs})
target_include_directories(voroplan_lcmtypes PUBLIC ${VP_LCM_GEN_DIR})
target_compile_options(voroplan_lcmtypes PRIVATE -w)
target_link_libraries(voroplan_lcmtypes PUBLIC PkgConfig::LCM)
