# App tests: the real vp_plan binary on tests/data/*.json, checked by exit code, JSON status, the
# messages on stderr and, for valid maps, by the independent checker check_path.c (cJSON and its own
# geometry; nothing from lib/ or apps/common/). Every test is named app.*.
if(NOT TARGET PkgConfig::CJSON) # imported targets are local to apps/
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
endif()

add_executable(check_path check_path.c check_traj.c check_util.c)
target_compile_options(check_path PRIVATE -std=c99 -Wall -Wextra -Werror)
target_link_libraries(check_path PRIVATE PkgConfig::CJSON m)

add_executable(gen_scenario gen_scenario.c)
target_compile_options(gen_scenario PRIVATE -std=c99 -Wall -Wextra -Werror)
target_link_libraries(gen_scenario PRIVATE m)

find_program(VP_XMLLINT xmllint)
if(NOT VP_XMLLINT)
    set(VP_XMLLINT "")
endif()

set(VP_APP_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${VP_APP_WORK})
# Tests run in the source tree so that messages name files as a user types them: tests/data/x.json.
get_filename_component(VP_APP_SRC ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

# vp_app_test(NAME ARGS a|b|c [EXIT n] [STATUS s] [STDERR sub|sub] [STDOUT sub|sub] [NO_STDERR]
#             [PATH scenario] [PATH_ARGS a|b] [TRAJ scenario] [TRAJ_ARGS a|b] [SVG file] [SVG_LAYERS a|b]
#             [COMPARE a|b] [FIXTURE f])
function(vp_app_test name)
    cmake_parse_arguments(T "NO_STDERR"
        "ARGS;EXIT;STATUS;STDERR;STDOUT;PATH;PATH_ARGS;TRAJ;TRAJ_ARGS;SVG;SVG_LAYERS;COMPARE;FIXTURE" "" ${ARGN})
    set(defs -DVP_PLAN=$<TARGET_FILE:vp_plan> -DCHECK=$<TARGET_FILE:check_path> -DWORK=${VP_APP_WORK}
        -DNAME=${name} "-DARGS=${T_ARGS}" -DXMLLINT=${VP_XMLLINT})
    if(DEFINED T_EXIT)
        list(APPEND defs -DEXPECT_EXIT=${T_EXIT})
    endif()
    if(DEFINED T_STATUS)
        list(APPEND defs -DEXPECT_STATUS=${T_STATUS})
    endif()
    if(DEFINED T_STDERR)
        list(APPEND defs "-DEXPECT_STDERR=${T_STDERR}")
    endif()
    if(DEFINED T_STDOUT)
        list(APPEND defs "-DEXPECT_STDOUT=${T_STDOUT}")
    endif()
    if(T_NO_STDERR)
        list(APPEND defs -DNO_STDERR=1)
    endif()
    if(DEFINED T_PATH)
        list(APPEND defs -DPATH_CHECK=1 -DSCENARIO=${T_PATH} "-DPATH_CHECK_ARGS=${T_PATH_ARGS}")
    endif()
    if(DEFINED T_TRAJ)
        list(APPEND defs -DTRAJ_CHECK=1 -DSCENARIO=${T_TRAJ} "-DTRAJ_ARGS=${T_TRAJ_ARGS}")
    endif()
    if(DEFINED T_SVG)
        list(APPEND defs -DSVG=${T_SVG})
    endif()
    if(DEFINED T_SVG_LAYERS)
        list(APPEND defs "-DSVG_LAYERS=${T_SVG_LAYERS}")
    endif()
    if(DEFINED T_COMPARE)
        list(APPEND defs "-DCOMPARE_ARGS=${T_COMPARE}")
    endif()
    add_test(NAME app.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake
             WORKING_DIRECTORY ${VP_APP_SRC})
    if(DEFINED T_FIXTURE)
        set_tests_properties(app.${name} PROPERTIES FIXTURES_REQUIRED ${T_FIXTURE})
    endif()
endfunction()

# ---- valid maps: a path, checked independently, in both diagrams -----------------------------------
foreach(map default corridor empty one_obstacle two_obstacles collinear cocircular far_origin
        narrow_polygons start_in_inflated start_is_goal bom)
    set(diagrams power voronoi)
    if(map STREQUAL "narrow_polygons")
        set(diagrams power) # voronoi: see below
    endif()
    foreach(diagram IN LISTS diagrams)
        vp_app_test(plan.${map}.${diagram} ARGS plan|tests/data/${map}.json|--diagram|${diagram}
                    EXIT 0 STATUS ok NO_STDERR PATH tests/data/${map}.json PATH_ARGS --diagram|${diagram})
    endforeach()
    # both Dijkstras: the same path length
    vp_app_test(dijkstra.${map} ARGS plan|tests/data/${map}.json|--dijkstra|classical EXIT 0 STATUS ok
                PATH tests/data/${map}.json COMPARE plan|tests/data/${map}.json|--dijkstra|improved)
    # without the shortcut pass the path is the roadmap path
    vp_app_test(no_shortcut.${map} ARGS plan|tests/data/${map}.json|--no-shortcut EXIT 0 STATUS ok
                PATH tests/data/${map}.json PATH_ARGS --raw)
endforeach()
vp_app_test(dijkstra.default.voronoi ARGS plan|tests/data/default.json|--diagram|voronoi|--dijkstra|classical
            EXIT 0 STATUS ok COMPARE plan|tests/data/default.json|--diagram=voronoi|--dijkstra=improved)
vp_app_test(default.output ARGS plan|tests/data/default.json EXIT 0 STATUS ok
            STDOUT "{\"status\":\"ok\",\"scenario\":\"default\",\"diagram\":\"power\",\"length\":|\"path\":[[1.5,2],|[18.5,13]],\"length_raw\":|\"path_points\":|\"generators\":12,|\"dijkstra\":{\"classical\":")
vp_app_test(unknown_field_warning ARGS plan|tests/data/warn_unknown_field.json EXIT 0 STATUS ok
            STDERR "tests/data/warn_unknown_field.json: warning: obstacels: unknown field, ignored"
            PATH tests/data/warn_unknown_field.json)

# ---- SVG --------------------------------------------------------------------------------------------
foreach(diagram power voronoi)
    vp_app_test(svg.default.${diagram} ARGS plan|tests/data/default.json|--diagram|${diagram}|--svg|${VP_APP_WORK}/default_${diagram}.svg
                EXIT 0 STATUS ok SVG ${VP_APP_WORK}/default_${diagram}.svg)
endforeach()
vp_app_test(svg.far_origin ARGS plan|tests/data/far_origin.json|--svg=${VP_APP_WORK}/far_origin.svg
            EXIT 0 STATUS ok SVG ${VP_APP_WORK}/far_origin.svg)
vp_app_test(svg.no_path ARGS plan|tests/data/no_path.json|--svg|${VP_APP_WORK}/no_path.svg
            EXIT 3 STATUS no_path SVG ${VP_APP_WORK}/no_path.svg)
vp_app_test(svg.unwritable ARGS plan|tests/data/default.json|--svg|${VP_APP_WORK}/no/such/dir/x.svg
            EXIT 1 STATUS error STDERR "--svg: cannot write")

# The paper's merge joins the overlapping inflated circles of the close polygons, again and again, into
# one circle round the whole block; it cuts the shrunk workspace boundary top and bottom, so in the
# voronoi model start and goal are not connected (the power diagram, complete, finds the corridors).
vp_app_test(plan.narrow_polygons.voronoi ARGS plan|tests/data/narrow_polygons.json|--diagram|voronoi
            EXIT 3 STATUS no_path STDOUT "\"generators\":1,")

# ---- no path ----------------------------------------------------------------------------------------
foreach(diagram power voronoi)
    vp_app_test(no_path.${diagram} ARGS plan|tests/data/no_path.json|--diagram|${diagram} EXIT 3 STATUS no_path
                STDERR "tests/data/no_path.json: no path from start to goal")
endforeach()

# ---- 10,000 obstacles, and one more than the capacity -----------------------------------------------
add_test(NAME app.gen.grid_10000 COMMAND gen_scenario 10000 ${VP_APP_WORK}/grid_10000.json)
add_test(NAME app.gen.grid_over COMMAND gen_scenario 12001 ${VP_APP_WORK}/grid_over.json)
set_tests_properties(app.gen.grid_10000 PROPERTIES FIXTURES_SETUP grid_10000)
set_tests_properties(app.gen.grid_over PROPERTIES FIXTURES_SETUP grid_over)
vp_app_test(plan.grid_10000 ARGS plan|${VP_APP_WORK}/grid_10000.json EXIT 0 STATUS ok
            PATH ${VP_APP_WORK}/grid_10000.json FIXTURE grid_10000)
vp_app_test(capacity.obstacles ARGS plan|${VP_APP_WORK}/grid_over.json EXIT 4 STATUS capacity
            STDERR "grid_over.json: obstacles: 12001 obstacles, more than the planner's capacity" FIXTURE grid_over)

# ---- invalid scenarios: exit 2, status invalid, a message naming the file and the field -----------
# name | the message's text after "tests/data/NAME.json: "
set(VP_INVALID_CASES
    "bad_json|malformed JSON at line 3, column 31 (near '\"max\": [10, 10]},')"
    "bad_empty|malformed JSON at line 1, column 1: unexpected end of input"
    "bad_trailing|malformed JSON at line 2"
    "bad_root|the document must be a JSON object (got an array)"
    "bad_format|format: unknown format \"voroplan-scenario/2\""
    "bad_format_missing|format: missing (required"
    "bad_format_type|format: must be the string"
    "bad_name_type|name: must be a string (got an array)"
    "bad_missing_workspace|workspace: missing (required)"
    "bad_missing_max|workspace.max: missing (required)"
    "bad_missing_robot_radius|robot.radius: missing (required)"
    "bad_missing_start|start: missing (required)"
    "bad_missing_goal|goal: missing (required)"
    "bad_type_radius|robot.radius: must be a number (got a string)"
    "bad_type_obstacles|obstacles: must be an array of obstacles (got an object)"
    "bad_type_obstacle|obstacles[1]: must be an object"
    "bad_unknown_type|unknown: must be an array of obstacles (got a string)"
    "bad_vec2_short|start: must be an array [x, y] of 2 numbers (got 1 elements)"
    "bad_vec2_type|goal[1]: must be a number (got a string)"
    "bad_nonfinite|obstacles[1].circle.radius: must be a finite number (got inf)"
    "bad_nan|malformed JSON at line"
    "bad_robot_radius|robot.radius: must be > 0"
    "bad_safety|robot.safety: must be >= 0"
    "bad_speed|robot.speed: must be > 0 (got 0)"
    "bad_sensor_fov|sensor.fov_deg: must be > 0 and <= 360 (got 400)"
    "bad_radius|obstacles[1].circle.radius: must be > 0 (got -1)"
    "bad_radius_zero|obstacles[0].circle.radius: must be > 0 (got 0)"
    "bad_poly_few|obstacles[2].polygon: needs at least 3 vertices (got 2)"
    "bad_poly_many|obstacles[2].polygon: has 17 vertices, more than the planner's VP_MAX_POLY_VERTS = 16"
    "bad_poly_zero_area|obstacles[2].polygon: zero area"
    "bad_poly_nonconvex|obstacles[2].polygon: not a strictly convex polygon"
    "bad_poly_vertex|obstacles[2].polygon[2]: must be an array [x, y] of 2 numbers (got 1 elements)"
    "bad_both_shapes|obstacles[0]: has both \"circle\" and \"polygon\""
    "bad_no_shape|obstacles[0]: has no shape"
    "bad_id_missing|obstacles[2].id: missing (required)"
    "bad_id_float|obstacles[2].id: must be an integer"
    "bad_duplicate_id|obstacles[2].id: duplicate id 1 (already used by obstacles[0])"
    "bad_duplicate_id_unknown|unknown[0].id: duplicate id 2 (already used by obstacles[1])"
    "bad_duplicate_key|start: given 2 times"
    "bad_workspace_inverted|workspace: inverted or empty"
    "bad_start_outside|start: [-1, 5] is outside the workspace"
    "bad_goal_outside|goal: [9, 10.5] is outside the workspace"
    "bad_coord_range|obstacles[0].circle.center[0]: beyond the planner's coordinate range"
    "bad_start_collision|start: in collision with obstacle 3"
    "bad_goal_collision|goal: in collision with obstacle 1"
    "bad_start_wall|start: [0.1, 5] is closer than robot.radius 0.25 to the workspace boundary"
    "bad_start_unknown|start: in collision with unknown obstacle 9"
)
foreach(c IN LISTS VP_INVALID_CASES)
    string(FIND "${c}" "|" bar)
    string(SUBSTRING "${c}" 0 ${bar} file)
    math(EXPR from "${bar} + 1")
    string(SUBSTRING "${c}" ${from} -1 text)
    vp_app_test(invalid.${file} ARGS plan|tests/data/${file}.json EXIT 2 STATUS invalid
                STDERR "tests/data/${file}.json: ${text}")
endforeach()
vp_app_test(invalid.missing_file ARGS plan|tests/data/does_not_exist.json EXIT 2 STATUS invalid
            STDERR "tests/data/does_not_exist.json: cannot open: No such file or directory")
vp_app_test(invalid.directory ARGS plan|tests/data EXIT 2 STATUS invalid
            STDERR "tests/data: cannot read: Is a directory")

# ---- command line -----------------------------------------------------------------------------------
vp_app_test(cli.help ARGS --help EXIT 0 NO_STDERR
            STDOUT "usage: vp_plan plan SCENARIO.json|--diagram power|voronoi|--dijkstra improved|classical|--no-shortcut|--svg OUT.svg|Exit status:|capacity exceeded|\"length_raw\"|\"dijkstra\"")
vp_app_test(cli.plan_help ARGS plan|--help EXIT 0 NO_STDERR STDOUT "Exit status:|no_path")
vp_app_test(cli.no_args ARGS "" EXIT 2 STATUS invalid STDERR "usage: vp_plan")
vp_app_test(cli.unknown_command ARGS frobnicate EXIT 2 STATUS invalid STDERR "unknown command 'frobnicate'")
vp_app_test(cli.missing_file ARGS plan EXIT 2 STATUS invalid STDERR "plan: missing the scenario file")
vp_app_test(cli.unknown_option ARGS plan|tests/data/default.json|--fast EXIT 2 STATUS invalid
            STDERR "unknown option '--fast'")
vp_app_test(cli.bad_diagram ARGS plan|tests/data/default.json|--diagram|delaunay EXIT 2 STATUS invalid
            STDERR "--diagram: unknown value 'delaunay' (power or voronoi)")
vp_app_test(cli.bad_dijkstra ARGS plan|tests/data/default.json|--dijkstra=astar EXIT 2 STATUS invalid
            STDERR "--dijkstra: unknown value 'astar'")
vp_app_test(cli.diagram_no_value ARGS plan|tests/data/default.json|--diagram EXIT 2 STATUS invalid
            STDERR "--diagram: needs a value")
vp_app_test(cli.svg_no_value ARGS plan|tests/data/default.json|--svg EXIT 2 STATUS invalid
            STDERR "--svg: needs a value")
vp_app_test(cli.two_files ARGS plan|tests/data/default.json|tests/data/corridor.json EXIT 2 STATUS invalid
            STDERR "unexpected argument 'tests/data/corridor.json'")

# ---- sim: drive, detect the unknown obstacles, replan (vp_plan sim) ---------------------------------
# Each run is checked by check_path traj against the TRUE shapes of all obstacles, known and unknown,
# with the sensor replayed independently, and draws an SVG that must be well-formed.
# map | expected replans | check_path traj arguments (ids detected in order, never detected, ...)
set(VP_SIM_CASES
    "default|2|--detected|101,102"
    "sim_block|1|--detected|101"
    "sim_inside|1|--detected|101|--inside|101"
    "sim_two|2|--detected|101,102"
    "sim_fov|1|--detected|102|--undetected|101|--in-range|101"
)
set(VP_SIM_LAYERS "trajectory|old-paths|stops|detected|sensor|unknown")
foreach(c IN LISTS VP_SIM_CASES)
    string(REPLACE "|" ";" parts "${c}")
    list(GET parts 0 map)
    list(GET parts 1 replans)
    list(SUBLIST parts 2 -1 extra)
    string(REPLACE ";" "|" extra "${extra}")
    foreach(diagram power voronoi)
        set(svg ${VP_APP_WORK}/sim_${map}_${diagram}.svg)
        vp_app_test(sim.${map}.${diagram} ARGS sim|tests/data/${map}.json|--diagram|${diagram}|--svg|${svg}
                    EXIT 0 STATUS reached NO_STDERR
                    TRAJ tests/data/${map}.json
                    TRAJ_ARGS --status|reached|--diagram|${diagram}|--replans|${replans}|${extra}
                    SVG ${svg} SVG_LAYERS ${VP_SIM_LAYERS})
    endforeach()
endforeach()
# the unknown obstacle closes the only corridor: the robot stops where it detected it
foreach(diagram power voronoi)
    set(svg ${VP_APP_WORK}/sim_no_path_${diagram}.svg)
    vp_app_test(sim.sim_no_path.${diagram} ARGS sim|tests/data/sim_no_path.json|--diagram|${diagram}|--svg|${svg}
                EXIT 3 STATUS no_path
                STDERR "tests/data/sim_no_path.json: no path from [7.2, 5] to the goal after detecting obstacle 101"
                TRAJ tests/data/sim_no_path.json
                TRAJ_ARGS --status|no_path|--diagram|${diagram}|--replans|1|--detected|101
                SVG ${svg} SVG_LAYERS "trajectory|old-paths|stops|detected|sensor")
endforeach()
# a sensor that looks almost straight ahead (1 degree) misses an obstacle the robot's side would touch:
# the world check stops the robot before the contact
vp_app_test(sim.blind ARGS sim|tests/data/sim_blind.json EXIT 1 STATUS collision
            STDERR "would touch unknown obstacle 101, which the sensor has not seen"
            TRAJ tests/data/sim_blind.json TRAJ_ARGS --status|collision|--replans|0|--undetected|101)
# other time steps: the same checks (the sensor replay follows dt)
foreach(dt 0.01 0.3)
    vp_app_test(sim.dt_${dt} ARGS sim|tests/data/default.json|--dt|${dt} EXIT 0 STATUS reached
                TRAJ tests/data/default.json TRAJ_ARGS --status|reached|--replans|2|--detected|101,102)
endforeach()
vp_app_test(sim.no_unknown ARGS sim|tests/data/two_obstacles.json EXIT 0 STATUS reached
            TRAJ tests/data/two_obstacles.json TRAJ_ARGS --status|reached|--replans|0)
vp_app_test(sim.start_is_goal ARGS sim|tests/data/start_is_goal.json EXIT 0 STATUS reached
            TRAJ tests/data/start_is_goal.json TRAJ_ARGS --status|reached|--replans|0)
vp_app_test(sim.no_path_known ARGS sim|tests/data/no_path.json EXIT 3 STATUS no_path
            STDERR "tests/data/no_path.json: no path from start to goal with the"
            TRAJ tests/data/no_path.json TRAJ_ARGS --status|no_path|--replans|0)
vp_app_test(sim.output ARGS sim|tests/data/sim_block.json EXIT 0 STATUS reached
            STDOUT "{\"status\":\"reached\",\"scenario\":\"sim_block\",\"diagram\":\"power\",|\"trajectory\":[[1.5,6],|[18.5,6]],\"length\":|\"replans\":1,\"events\":[{\"t\":|\"type\":\"detect\",\"id\":101,\"at\":[7.3,6],|\"update_us\":|\"replan_us\":|\"detected\":[101],\"undetected\":[]")
# invalid input: the same validation and messages as plan
foreach(file bad_radius bad_start_unknown bad_json bad_goal_collision)
    vp_app_test(sim.invalid.${file} ARGS sim|tests/data/${file}.json EXIT 2 STATUS invalid STDERR "tests/data/${file}.json: ")
endforeach()
vp_app_test(sim.invalid.start_unknown_message ARGS sim|tests/data/bad_start_unknown.json EXIT 2 STATUS invalid
            STDERR "tests/data/bad_start_unknown.json: start: in collision with unknown obstacle 9")
vp_app_test(sim.invalid.missing_file ARGS sim|tests/data/does_not_exist.json EXIT 2 STATUS invalid
            STDERR "tests/data/does_not_exist.json: cannot open: No such file or directory")
vp_app_test(sim.svg_unwritable ARGS sim|tests/data/default.json|--svg|${VP_APP_WORK}/no/such/dir/x.svg
            EXIT 1 STATUS error STDERR "--svg: cannot write")
vp_app_test(cli.sim_help ARGS sim|--help EXIT 0 NO_STDERR
            STDOUT "vp_plan sim SCENARIO.json|--dt SECONDS|\"replans\"|\"update_us\"|inside_inflated|Exit status:")
vp_app_test(cli.sim_missing_file ARGS sim EXIT 2 STATUS invalid STDERR "sim: missing the scenario file")
foreach(bad 0 -1 abc 1e400 nan)
    vp_app_test(cli.sim_bad_dt_${bad} ARGS sim|tests/data/default.json|--dt|${bad} EXIT 2 STATUS invalid
                STDERR "--dt: must be a number of seconds > 0 (got '${bad}')")
endforeach()
vp_app_test(cli.sim_dt_no_value ARGS sim|tests/data/default.json|--dt EXIT 2 STATUS invalid STDERR "--dt: needs a value")
vp_app_test(cli.plan_no_dt ARGS plan|tests/data/default.json|--dt|0.1 EXIT 2 STATUS invalid
            STDERR "unknown option '--dt'")

# ---- issue 8 reproducers: a collision-free path (checked against the true shapes) in both diagrams ----
foreach(map regress_polygon_margin_escape regress_near_collinear_poles regress_join_split_edge)
    foreach(diagram power voronoi)
        vp_app_test(${map}.${diagram} ARGS plan|tests/data/${map}.json|--diagram|${diagram}
                    EXIT 0 STATUS ok PATH tests/data/${map}.json PATH_ARGS --diagram|${diagram})
    endforeach()
endforeach()
