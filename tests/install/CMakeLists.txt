# Install, package and consumer tests (install.*), host builds: cmake --install into a prefix in the
# build tree (fixture install.prefix), then projects outside voroplan built against it
# (find_package, pkg-config, Cortex-M4F cross build), an add_subdirectory consumer, and the Debian
# package. They run the build tree's install, so they test what was built, after `cmake --build`.
# Under VP_REQUIRE_ALL (CI: tools/test --require-tests) a missing tool of these tests is a configure
# error, not a test that quietly is not there (tools/setup installs them all).
find_program(VP_ARM_GCC arm-none-eabi-gcc)
find_program(VP_DPKG_DEB dpkg-deb)
find_program(VP_PYTHON3 python3)
find_program(VP_JAVA java)
find_program(VP_PKG_CONFIG pkg-config)
if(VP_REQUIRE_ALL)
    set(vp_missing "")
    foreach(t VP_ARM_GCC VP_DPKG_DEB VP_PYTHON3 VP_JAVA VP_PKG_CONFIG)
        if(NOT ${t})
            list(APPEND vp_missing ${t})
        endif()
    endforeach()
    if(NOT VP_HAVE_LCM)
        list(APPEND vp_missing "LCM (the Python client test)")
    endif()
    if(NOT VP_LCM_TYPES_JAR)
        list(APPEND vp_missing "voroplan_lcmtypes.jar (javac, jar, lcm.jar: default-jdk-headless, liblcm-java)")
    endif()
    if(NOT EXISTS /usr/share/java/jchart2d.jar)
        list(APPEND vp_missing "/usr/share/java/jchart2d.jar (libjchart2d-java)")
    endif()
    if(vp_missing)
        string(REPLACE ";" ", " vp_missing "${vp_missing}")
        message(FATAL_ERROR "voroplan: VP_REQUIRE_ALL is ON and ${vp_missing} not found: install.m4f, install.deb, "
                            "install.pkg_config, integration.python_client* or tools.lcm_spy would be dropped "
                            "(tools/setup --firmware --lcm)")
    endif()
endif()

set(VP_INSTALL_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
set(VP_INSTALL_SH ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh)
set(args ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${VP_INSTALL_WORK} ${PROJECT_VERSION})

add_test(NAME install.prefix COMMAND sh ${VP_INSTALL_SH} prefix ${args})
set_tests_properties(install.prefix PROPERTIES FIXTURES_SETUP vp_installed TIMEOUT 60)
foreach(m find_package pkg_config)
    add_test(NAME install.${m} COMMAND sh ${VP_INSTALL_SH} ${m} ${args})
    set_tests_properties(install.${m} PROPERTIES FIXTURES_REQUIRED vp_installed TIMEOUT 120)
endforeach()
if(VP_ARM_GCC)
    add_test(NAME install.m4f COMMAND sh ${VP_INSTALL_SH} m4f ${args})
    set_tests_properties(install.m4f PROPERTIES FIXTURES_REQUIRED vp_installed TIMEOUT 120)
    add_test(NAME install.m4f_install COMMAND sh ${VP_INSTALL_SH} m4f_install ${args})
    set_tests_properties(install.m4f_install PROPERTIES TIMEOUT 180)
else()
    message(STATUS "voroplan: arm-none-eabi-gcc not found (tools/setup --firmware): no install.m4f")
endif()
foreach(m subdir fetchcontent)
    add_test(NAME install.${m} COMMAND sh ${VP_INSTALL_SH} ${m} ${args})
    set_tests_properties(install.${m} PROPERTIES TIMEOUT 120)
endforeach()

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
if(VP_LCM_TYPES_JAR AND VP_JAVA AND EXISTS /usr/share/java/jchart2d.jar)
    add_test(NAME tools.lcm_spy COMMAND ${CMAKE_COMMAND} -E env VP_LCM_TYPES_JAR=${VP_LCM_TYPES_JAR}
             sh ${PROJECT_SOURCE_DIR}/tools/lcm-spy --check)
    set_tests_properties(tools.lcm_spy PROPERTIES TIMEOUT 60)
    # what lcm-spy shows: a logged exchange with the daemon decoded by lcm-spy's type database
    find_program(VP_LCM_LOGGER lcm-logger)
    if(VP_HAVE_LCM AND TARGET vp_daemon AND VP_PYTHON3 AND VP_LCM_LOGGER AND TARGET voroplan_lcmtypes_py)
        add_test(NAME integration.lcm_spy_decode
                 COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_spy_decode.sh $<TARGET_FILE:vp_daemon> ${VP_LCM_LOGGER}
                         ${VP_LCM_PY_DIR} ${PROJECT_SOURCE_DIR} ${VP_INSTALL_WORK}
                         "udpm://239.255.76.81:17960?ttl=0" ${VP_LCM_TYPES_JAR})
        set_tests_properties(integration.lcm_spy_decode PROPERTIES TIMEOUT 90)
    endif()
endif()
