find_package(PkgConfig REQUIRED)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

# The library at the test capacities (tests/unit/vp_test_config.h), in double and in float, so that
# every unit test runs in both number types.
vp_add_library(voroplan_test_d CONFIG_FILE ${CMAKE_CURRENT_SOURCE_DIR}/unit/vp_test_config.h)
vp_add_library(voroplan_test_f FLOAT CONFIG_FILE ${CMAKE_CURRENT_SOURCE_DIR}/unit/vp_test_config.h)
# and once with asserts compiled out
vp_add_library(voroplan_test_na NO_ASSERT CONFIG_FILE ${CMAKE_CURRENT_SOURCE_DIR}/unit/vp_test_config.h)

add_library(vp_test_support STATIC unit/vp_test_support.c)
target_include_directories(vp_test_support PUBLIC unit)
target_compile_options(vp_test_support PRIVATE ${VP_LIGHT_FLAGS})
target_link_libraries(vp_test_support PUBLIC PkgConfig::CMOCKA m)

# vp_add_unit_test(module): tests/unit/test_<module>.c against both number types.
function(vp_add_unit_test module)
    foreach(variant d f)
        set(t test_${module}_${variant})
        add_executable(${t} unit/test_${module}.c)
        target_compile_options(${t} PRIVATE ${VP_LIGHT_FLAGS})
        target_link_libraries(${t} PRIVATE voroplan_test_${variant} vp_test_support)
        if(variant STREQUAL "d")
            add_test(NAME unit.${module}.double COMMAND ${t})
        else()
            add_test(NAME unit.${module}.float COMMAND ${t})
        endif()
    endforeach()
endfunction()

foreach(m predicates circles cover triangulation search roadmap planner path)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_${m}.c)
        vp_add_unit_test(${m})
    endif()
endforeach()

# The segment test by cells crossed against the scan it stands for (tests/unit/test_walk.c): the library
# once more with VP_WALK_VERIFY, which exports both answers; both number types.
foreach(variant d f)
    if(variant STREQUAL "f")
        vp_add_library(voroplan_test_wv_${variant} FLOAT CONFIG_FILE ${CMAKE_CURRENT_SOURCE_DIR}/unit/vp_test_config.h)
    else()
        vp_add_library(voroplan_test_wv_${variant} CONFIG_FILE ${CMAKE_CURRENT_SOURCE_DIR}/unit/vp_test_config.h)
    endif()
    target_compile_definitions(voroplan_test_wv_${variant} PRIVATE VP_WALK_VERIFY)
    add_executable(test_walk_${variant} unit/test_walk.c)
    target_compile_options(test_walk_${variant} PRIVATE ${VP_LIGHT_FLAGS})
    target_link_libraries(test_walk_${variant} PRIVATE voroplan_test_wv_${variant} vp_test_support)
endforeach()
add_test(NAME unit.walk.double COMMAND test_walk_d)
add_test(NAME unit.walk.float COMMAND test_walk_f)

# Regression tests (tests/regress/: one CMocka test per bug, oracle.h independent geometry), in both
# number types like the unit tests.
foreach(m regress property guarantee)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regress/test_${m}.c)
        foreach(variant d f)
            add_executable(test_${m}_${variant} regress/test_${m}.c)
            target_compile_options(test_${m}_${variant} PRIVATE ${VP_LIGHT_FLAGS})
            target_link_libraries(test_${m}_${variant} PRIVATE voroplan_test_${variant} vp_test_support)
            if(variant STREQUAL "d")
                add_test(NAME regress.${m}.double COMMAND test_${m}_${variant})
            else()
                add_test(NAME regress.${m}.float COMMAND test_${m}_${variant})
            endif()
        endforeach()
    endif()
endforeach()

# The library with voronoi mode compiled out (VP_NO_VORONOI_MODE, the firmware's power-only build):
# tests/unit/test_power_only.c, in both number types.
vp_add_library(voroplan_test_po_d POWER_ONLY CONFIG_FILE ${CMAKE_CURRENT_SOURCE_DIR}/unit/vp_test_config.h)
vp_add_library(voroplan_test_po_f FLOAT POWER_ONLY CONFIG_FILE ${CMAKE_CURRENT_SOURCE_DIR}/unit/vp_test_config.h)
foreach(variant d f)
    add_executable(test_power_only_${variant} unit/test_power_only.c)
    target_compile_options(test_power_only_${variant} PRIVATE ${VP_LIGHT_FLAGS})
    target_link_libraries(test_power_only_${variant} PRIVATE voroplan_test_po_${variant} vp_test_support)
endforeach()
add_test(NAME unit.power_only.double COMMAND test_power_only_d)
add_test(NAME unit.power_only.float COMMAND test_power_only_f)

# The planner tests once more with asserts compiled out.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_planner.c)
    add_executable(test_planner_na unit/test_planner.c)
    target_compile_options(test_planner_na PRIVATE ${VP_LIGHT_FLAGS})
    target_link_libraries(test_planner_na PRIVATE voroplan_test_na vp_test_support)
    add_test(NAME unit.planner.no_assert COMMAND test_planner_na)
endif()

if(VP_BUILD_APPS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/apps/CMakeLists.txt)
    add_subdirectory(apps)
endif()

# Integration tests over LCM (tests/integration, integration.*): only when the LCM programs are built.
if(VP_BUILD_APPS AND VP_HAVE_LCM AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/integration/CMakeLists.txt)
    add_subdirectory(integration)
endif()

# The long run of the property tests (random maps, local updates against a full build, completeness):
# not part of ctest; `cmake --build <dir> --target long_property_tests`. The seed is printed.
add_custom_target(long_property_tests
    COMMAND ${CMAKE_COMMAND} -E env VP_TEST_ITERS=400 $<TARGET_FILE:test_planner_d>
    COMMAND ${CMAKE_COMMAND} -E env VP_TEST_ITERS=400 $<TARGET_FILE:test_planner_f>
    COMMAND ${CMAKE_COMMAND} -E env VP_TEST_ITERS=2000 $<TARGET_FILE:test_triangulation_d>
    COMMAND ${CMAKE_COMMAND} -E env VP_TEST_ITERS=400 $<TARGET_FILE:test_roadmap_d>
    COMMAND ${CMAKE_COMMAND} -E env VP_GUARANTEE_LONG=1 $<TARGET_FILE:test_guarantee_d>
    COMMAND ${CMAKE_COMMAND} -E env VP_GUARANTEE_LONG=1 $<TARGET_FILE:test_guarantee_f>
    DEPENDS test_planner_d test_planner_f test_triangulation_d test_roadmap_d test_guarantee_d test_guarantee_f
    USES_TERMINAL)
