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

# Python classes (lcm-gen -p): package `voroplan` in ${VP_LCM_PY_DIR}/voroplan, made at build time
# (target voroplan_lcmtypes_py) and installed into the Debian python3 path (override with
# VP_PYTHON_INSTALL_DIR). They need only the Python standard library to encode and decode; the
# transport is the user's (apps/python/vp_client.py brings a small UDP-multicast one).
set(VP_LCM_PY_DIR ${CMAKE_CURRENT_BINARY_DIR}/python CACHE INTERNAL "the generated Python package's parent")
set(lcm_py ${VP_LCM_PY_DIR}/voroplan/__init__.py)
foreach(t IN LISTS VP_LCM_TYPES)
    list(APPEND lcm_py ${VP_LCM_PY_DIR}/voroplan/${t}.py)
endforeach()
add_custom_command(
    OUTPUT ${lcm_py}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${VP_LCM_PY_DIR}/voroplan
    COMMAND ${CMAKE_COMMAND} -E make_directory ${VP_LCM_PY_DIR}
    COMMAND ${VP_LCM_GEN} -p --ppath ${VP_LCM_PY_DIR} ${lcm_defs}
    DEPENDS ${lcm_defs}
    COMMENT "lcm-gen -p: voroplan message types (Python)"
    VERBATIM)
add_custom_target(voroplan_lcmtypes_py ALL DEPENDS ${lcm_py})
set(VP_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where the Python package voroplan (message classes) is installed, relative to the prefix")
if(VP_INSTALL)
    install(DIRECTORY ${VP_LCM_PY_DIR}/voroplan DESTINATION ${VP_PYTHON_INSTALL_DIR}
        FILES_MATCHING PATTERN "*.py")
endif()

# Java classes (lcm-gen -j) in a jar, for lcm-spy (tools/lcm-spy) and Java programs: needs javac,
# jar and lcm.jar (Debian: default-jdk-headless, liblcm-java). Built when all three are there.
find_program(VP_JAVAC javac)
find_program(VP_JAR jar)
find_file(VP_LCM_JAR lcm.jar PATHS /usr/share/java NO_CMAKE_FIND_ROOT_PATH)
if(VP_JAVAC AND VP_JAR AND VP_LCM_JAR)
    set(VP_LCM_JAVA_DIR ${CMAKE_CURRENT_BINARY_DIR}/java)
    set(VP_LCM_TYPES_JAR ${CMAKE_CURRENT_BINARY_DIR}/voroplan_lcmtypes.jar)
    set(lcm_java "")
    foreach(t IN LISTS VP_LCM_TYPES)
        list(APPEND lcm_java ${VP_LCM_JAVA_DIR}/src/voroplan/${t}.java)
    endforeach()
    set(VP_LCM_TYPES_JAR ${VP_LCM_TYPES_JAR} CACHE INTERNAL "the jar of the message types")
    add_custom_command(
        OUTPUT ${VP_LCM_TYPES_JAR}
        COMMAND ${CMAKE_COMMAND} -E rm -rf ${VP_LCM_JAVA_DIR}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${VP_LCM_JAVA_DIR}/src ${VP_LCM_JAVA_DIR}/classes
        COMMAND ${VP_LCM_GEN} -j --jpath ${VP_LCM_JAVA_DIR}/src ${lcm_defs}
        COMMAND ${VP_JAVAC} -nowarn -cp ${VP_LCM_JAR} -d ${VP_LCM_JAVA_DIR}/classes ${lcm_java}
        COMMAND ${VP_JAR} cf ${VP_LCM_TYPES_JAR} -C ${VP_LCM_JAVA_DIR}/classes .
        DEPENDS ${lcm_defs}
        COMMENT "lcm-gen -j, javac, jar: voroplan_lcmtypes.jar"
        VERBATIM)
    add_custom_target(voroplan_lcmtypes_jar ALL DEPENDS ${VP_LCM_TYPES_JAR})
    if(VP_INSTALL)
        install(FILES ${VP_LCM_TYPES_JAR} DESTINATION ${CMAKE_INSTALL_DATADIR}/java)
    endif()
else()
    set(VP_LCM_TYPES_JAR "" CACHE INTERNAL "the jar of the message types")
    message(STATUS "voroplan: javac, jar or lcm.jar (liblcm-java) not found: no voroplan_lcmtypes.jar")
endif()
