add_executable(vp_fake_sensor vp_fake_sensor.c vp_ccd_geom.c)
target_compile_options(vp_fake_sensor PRIVATE ${VP_APP_FLAGS})
target_link_libraries(vp_fake_sensor PRIVATE vp_lcm_common PkgConfig::CCD)
if(VP_INSTALL)
    install(TARGETS vp_fake_sensor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# One SVG of a fleet run from the --track files (tools/demo --fleet).
add_executable(vp_fleet_svg vp_fleet_svg.c)
target_compile_options(vp_fleet_svg PRIVATE ${VP_APP_FLAGS})
target_link_libraries(vp_fleet_svg PRIVATE vp_app_common)
if(VP_INSTALL)
    install(TARGETS vp_fleet_svg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
