# Code shared by the host programs (vp_plan, and later the daemon and the fake sensor): scenario
# files, JSON output, SVG drawing, the simulation (sensor geometry, robot motion, the in-process
# replanning loop). Built against the host capacities (voroplan_host).
add_library(vp_app_common STATIC
    vp_scenario.c
    vp_gridmap.c
    vp_json_out.c
    vp_svg.c
    vp_sim.c
    vp_sim_geom.c
    vp_sim_svg.c
)
target_include_directories(vp_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(vp_app_common PRIVATE ${VP_APP_FLAGS})
target_link_libraries(vp_app_common PUBLIC voroplan_host PkgConfig::CJSON m)
