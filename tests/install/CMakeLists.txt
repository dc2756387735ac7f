# Install, package and consumer tests (install.*), host builds: cmake --install into a prefix in the
# build tree (fixture install.prefix), then projects outside voroplan built against it
# (find_package, pkg-config, Cortex-M4F cross build), an add_subdirectory consumer, and the Debian
# package. They run the build tree's install, so they test what was built, after `cmake --build`.
set(VP_INSTALL_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
set(VP_INSTALL_SH ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh)
set(args ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${VP_INSTALL_WORK} ${PROJECT_VERSION})

add_test(NAME install.prefix COMMAND sh ${VP_INSTALL_SH} prefix ${args})
set_tests_properties(install.prefix PROPERTIES FIXTURES_SETUP vp_installed TIMEOUT 60)
foreach(m find_package pkg_config)
    add_test(NAME install.${m} COMMAND sh ${VP_INSTALL_SH} ${m} ${args})
    set_tests_properties(install.${m} PROPERTIES FIXTURES_REQUIRED vp_installed TIMEOUT 120)
endforeach()
find_program(VP_ARM_GCC arm-none-eabi-gcc)
if(VP_ARM_GCC)
    add_test(NAME install.m4f COMMAND sh ${VP_INSTALL_SH} m4f ${args})
    set_tests_properties(install.m4f PROPERTIES FIXTURES_REQUIRED vp_installed TIMEOUT 120)
else()
    message(STATUS "voroplan: arm-none-eabi-gcc not found (tools/setup --firmware): no install.m4f")
endif()
add_test(NAME install.subdir COMMAND sh ${VP_INSTALL_SH} subdir ${args})
set_tests_properties(install.subdir PROPERTIES TIMEOUT 120)

find_program(VP_DPKG_DEB dpkg-deb)
if(VP_DPKG_DEB)
    set(deb_env "")
    if(VP_HAVE_LCM)
        list(APPEND deb_env VP_EXPECT_LCM=1)
        if(VP_LCM_TYPES_JAR)
            list(APPEND deb_env VP_EXPECT_JAR=1)
        endif()
    endif()
    add_test(NAME install.deb COMMAND ${CMAKE_COMMAND} -E env ${deb_env} sh ${VP_INSTALL_SH} deb ${args})
    set_tests_properties(install.deb PROPERTIES TIMEOUT 120)
endif()

# vp_plan --version prints the project version
if(TARGET vp_plan)
    add_test(NAME install.version COMMAND vp_plan --version)
    string(REPLACE "." "\\." vre "${PROJECT_VERSION}")
    set_tests_properties(install.version PROPERTIES PASS_REGULAR_EXPRESSION "^vp_plan \\(voroplan\\) ${vre}\n$")
endif()

# The example Python client against a running vp_daemon (apps/python/vp_client.py), over LCM in
# the private network namespace like tests/integration (its own multicast port, above theirs).
find_program(VP_PYTHON3 python3)
if(VP_HAVE_LCM AND TARGET vp_daemon AND TARGET vp_plan AND VP_PYTHON3 AND TARGET voroplan_lcmtypes_py)
    add_test(NAME integration.python_client
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/python_client.sh $<TARGET_FILE:vp_daemon>
                     $<TARGET_FILE:vp_plan> ${VP_LCM_PY_DIR} ${PROJECT_SOURCE_DIR} ${VP_INSTALL_WORK}
                     "udpm://239.255.76.81:17951?ttl=0")
    set_tests_properties(integration.python_client PROPERTIES TIMEOUT 180)
    # regress_client_pieces: the client's map is vp_plan's (non-convex polygons as convex pieces, walls
    # whole or cut as the model and diagram say), the daemon in the default cover model and in the
    # circumscribed one (python_client.sh)
    set(port 17952)
    foreach(m cover circumscribed)
        add_test(NAME integration.python_client.regress_client_pieces.${m}
                 COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/python_client.sh $<TARGET_FILE:vp_daemon>
                         $<TARGET_FILE:vp_plan> ${VP_LCM_PY_DIR} ${PROJECT_SOURCE_DIR} ${VP_INSTALL_WORK}
                         "udpm://239.255.76.81:${port}?ttl=0" pieces-${m})
        set_tests_properties(integration.python_client.regress_client_pieces.${m} PROPERTIES TIMEOUT 180)
        math(EXPR port "${port} + 1")
    endforeach()
endif()

# tools/lcm-spy: the type jar of this build on lcm-spy's class path, every message type discovered
find_program(VP_JAVA java)
if(VP_LCM_TYPES_JAR AND VP_JAVA AND EXISTS /usr/share/java/jchart2d.jar)
    add_test(NAME tools.lcm_spy COMMAND ${CMAKE_COMMAND} -E env VP_LCM_TYPES_JAR=${VP_LCM_TYPES_JAR}
             sh ${PROJECT_SOURCE_DIR}/tools/lcm-spy --check)
    set_tests_properties(tools.lcm_spy PROPERTIES TIMEOUT 60)
endif()
