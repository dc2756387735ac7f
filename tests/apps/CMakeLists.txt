# App tests: the real vp_plan binary on tests/data/*.json, checked by exit code, JSON status, the
# messages on stderr and, for valid maps, by the independent checker check_path.c (cJSON and its own
# geometry; nothing from lib/ or apps/common/). Every test is named app.*.
if(NOT TARGET PkgConfig::CJSON) # imported targets are local to apps/
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
endif()

add_executable(check_path check_path.c check_traj.c check_util.c)
# the checker's own geometry, tested against known answers (regressions of false findings)
add_executable(test_check_util test_check_util.c check_util.c)
target_link_libraries(test_check_util PRIVATE PkgConfig::CJSON m)
add_test(NAME app.check_util COMMAND test_check_util)
target_compile_options(check_path PRIVATE -std=c99 -Wall -Wextra -Werror)
target_link_libraries(check_path PRIVATE PkgConfig::CJSON m)

get_filename_component(VP_APP_SRC_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../apps/common ABSOLUTE)
# the convex pieces of non-convex polygons and segments (apps/common/vp_scenario.c), checked with the
# test's own geometry on random simple polygons
add_executable(test_scenario_pieces test_scenario_pieces.c)
target_link_libraries(test_scenario_pieces PRIVATE vp_app_common m)
add_test(NAME app.scenario_pieces COMMAND test_scenario_pieces)

# regress_float_positive_underflow (fuzz G57): a positive field must stay positive and finite as vp_real;
# the parser compiled against the float and the double host library
foreach(v f d)
    set(lib voroplan_host)
    if(v STREQUAL "f")
        set(lib voroplan_host_f)
    endif()
    add_executable(test_scenario_numbers_${v} test_scenario_numbers.c ${VP_APP_SRC_DIR}/vp_scenario.c
                   ${VP_APP_SRC_DIR}/vp_json_out.c)
    target_include_directories(test_scenario_numbers_${v} PRIVATE ${VP_APP_SRC_DIR})
    target_compile_options(test_scenario_numbers_${v} PRIVATE ${VP_APP_FLAGS})
    target_link_libraries(test_scenario_numbers_${v} PRIVATE ${lib} PkgConfig::CJSON m)
    add_test(NAME app.regress_float_positive_underflow.${v} COMMAND test_scenario_numbers_${v})
endforeach()

# issue 11: the wall shapes of obstacle_t (SHAPE_SEGMENT, SHAPE_CAPSULE) through the LCM edge validation
if(VP_HAVE_LCM AND TARGET vp_lcm_common)
    add_executable(test_lcm_convert test_lcm_convert.c)
    target_compile_options(test_lcm_convert PRIVATE -std=c99 -Wall -Wextra -Wshadow -Werror)
    target_link_libraries(test_lcm_convert PRIVATE vp_lcm_common m)
    add_test(NAME app.lcm_convert_walls COMMAND test_lcm_convert)
    # the fake sensor's libccd geometry on walls (flat and round ends) against the test's own distances
    if(NOT TARGET PkgConfig::CCD)
        pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)
    endif()
    add_executable(test_ccd_walls test_ccd_walls.c ${CMAKE_CURRENT_SOURCE_DIR}/../../apps/vp_fake_sensor/vp_ccd_geom.c)
    target_include_directories(test_ccd_walls PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../apps/vp_fake_sensor)
    target_compile_options(test_ccd_walls PRIVATE -std=c99 -Wall -Wextra -Werror)
    target_link_libraries(test_ccd_walls PRIVATE vp_app_common PkgConfig::CCD m)
    add_test(NAME app.ccd_walls COMMAND test_ccd_walls)
endif()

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
        narrow_polygons start_in_inflated start_is_goal bom poly_nonconvex)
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
            STDOUT "{\"status\":\"ok\",\"scenario\":\"default\",\"diagram\":\"power\",\"length\":|\"path\":[[1.5,2],|[18.5,13]],\"length_raw\":|\"path_points\":|\"generators\":548,|\"dijkstra\":{\"classical\":")
# issue 11: wall segments (flat and round ends), a non-convex polygon and the model field: the file
# obstacles become 8 convex pieces (segment 1, capsule 3, L-shape 2, circle, triangle); check_path
# measures the path against the walls as the file gives them (its own rectangle and capsule).
foreach(diagram power voronoi)
    vp_app_test(plan.walls_and_shapes.${diagram} ARGS plan|tests/data/walls_and_shapes.json|--diagram|${diagram}
                EXIT 0 STATUS ok NO_STDERR PATH tests/data/walls_and_shapes.json PATH_ARGS --diagram|${diagram})
endforeach()
# In the cover model (the file's, tolerance 0.05) the walls go to the planner whole and each obstacle
# is its cover's circles: segment 9, capsule 10, the L-shape's two pieces 42 + 42, circle 1, triangle 53
# (the sum of vp_cover's k, counted by a separate program on 2026-12-24; the planner's generators).
vp_app_test(walls_and_shapes.pieces ARGS plan|tests/data/walls_and_shapes.json EXIT 0 STATUS ok
            STDOUT "\"generators\":157,")
# UTF-8 in the name (2-, 3- and 4-byte sequences), an escaped backslash before "u0000" (text, not a
# NUL) and a \u escape: accepted, and written back as the same characters
vp_app_test(name_utf8 ARGS plan|tests/data/name_utf8.json EXIT 0 STATUS ok NO_STDERR
            STDOUT "\"scenario\":\"Straße ✓ 𝄞 C:\\\\u0000dir é\","
            PATH tests/data/name_utf8.json)
# bytes that are not UTF-8 where the scenario cannot reject them (the file name, as the default name
# and in messages): the JSON output stays valid UTF-8, each such byte written as \ufffd
add_test(NAME app.json_utf8_file_name
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/utf8_file_name.sh $<TARGET_FILE:vp_plan> $<TARGET_FILE:check_path>
                 ${VP_APP_WORK} tests/data/one_obstacle.json
         WORKING_DIRECTORY ${VP_APP_SRC})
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
# issue 11: the true shapes (one element each: a wall whole, the L-shape's two convex pieces) and each
# obstacle's cover circles, as many as the planner's generators (157); in voronoi mode (circumscribed
# model) one circle per obstacle (its pieces: the capsule's 3; 5 merged generators). The sim: known and detected walls drawn whole, the cover after the run.
add_test(NAME app.svg.cover.walls_and_shapes.power
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/svg_cover.sh $<TARGET_FILE:vp_plan> ${VP_APP_WORK}
                 svg_cover_ws_power plan tests/data/walls_and_shapes.json 6 0 generators
         WORKING_DIRECTORY ${VP_APP_SRC})
add_test(NAME app.svg.cover.walls_and_shapes.voronoi
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/svg_cover.sh $<TARGET_FILE:vp_plan> ${VP_APP_WORK}
                 svg_cover_ws_voronoi plan tests/data/walls_and_shapes.json 8 0 8 --diagram voronoi
         WORKING_DIRECTORY ${VP_APP_SRC})
add_test(NAME app.svg.cover.lcm_walls.sim
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/svg_cover.sh $<TARGET_FILE:vp_plan> ${VP_APP_WORK}
                 svg_cover_lcm_walls sim tests/data/lcm_walls.json 4 2 -
         WORKING_DIRECTORY ${VP_APP_SRC})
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
    "bad_poly_self_intersecting|obstacles[0].polygon: not a simple polygon: edges 0-1 and 2-3 cross or touch"
    "bad_poly_collinear|obstacles[0].polygon: vertices 0, 1, 2 lie on one line"
    "bad_poly_repeated|obstacles[0].polygon: vertices 2 and 4 are the same point"
    # issue 11: wall segments and the obstacle model
    "bad_segment_type|obstacles[0].segment: must be an object"
    "bad_segment_same|obstacles[1].segment: \"from\" and \"to\" are the same point [6, 1]"
    "bad_segment_thickness|obstacles[0].segment.thickness: must be > 0 and at most 30000 (got -0.2)"
    "bad_segment_ends|obstacles[0].segment.ends: must be \"flat\" or \"round\" (got \"square\")"
    "bad_segment_missing_to|obstacles[0].segment.to: missing (required)"
    "bad_segment_and_circle|obstacles[0]: has both \"circle\" and \"segment\""
    "bad_segment_start_collision|start: in collision with obstacle 7"
    "bad_model_type|model: must be an object (got a string)"
    "bad_model_obstacles|model.obstacles: must be \"cover\" or \"circumscribed\" (got \"exact\")"
    "bad_model_obstacles_type|model.obstacles: must be the string \"cover\" or \"circumscribed\" (got a number)"
    "bad_model_tolerance|model.tolerance: must be > 0 and at most 30000 (got 0)"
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
    # issue 8, reproducer 4: the inflated radius (robot.radius + robot.safety + circumscribed radius)
    # and the inflated circle's extent are checked against the coordinate range at the edge
    "bad_safety_range|robot.safety: robot.radius + robot.safety = 30000.25 m is out of range (max 30000 m"
    "bad_radius_inflated|obstacles[2].circle.radius: radius + robot.radius + robot.safety = 30000.25 m (the inflated circle) is out of range (max 30000 m"
    "bad_poly_inflated|obstacles[2].polygon: circumscribed radius 29999.75 + robot.radius + robot.safety = 30000.25 m (the inflated circle) is out of range"
    "bad_inflated_extent|obstacles[2].circle: the inflated circle (centre [29999, 5], radius 0.5 + robot.radius + robot.safety = 1.25 m) reaches x = 30000.25, beyond the planner's coordinate range of +-30000 m"
    "bad_unknown_inflated|unknown[0].circle.radius: radius + robot.radius + robot.safety = 30000.25 m"
    # numbers in messages read back as the value in the file
    "bad_coord_digits|obstacles[2].circle.center[0]: beyond the planner's coordinate range of +-30000 m (got -30000.0000001)"
    # strings: no escaped NUL (cJSON would cut the string there), only well-formed UTF-8
    "bad_format_nul|format: the string contains an escaped NUL character (\\u0000 at line 2, column 33)"
    "bad_name_nul|name: the string contains an escaped NUL character (\\u0000 at line 3, column 19)"
    "bad_key_nul|robot: a field name contains an escaped NUL character (\\u0000 at line 5, column 36)"
    "bad_name_utf8|name: the string is not valid UTF-8 (byte 0xe9 at line 3, column 15)"
    "bad_utf8_unknown_field|obstacles[2].note[1]: the string is not valid UTF-8 (byte 0xc0 at line 12, column 40)"
    "bad_utf8_surrogate|name: the string is not valid UTF-8 (byte 0xed at line 3, column 22)"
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
            STDOUT "usage: vp_plan plan SCENARIO.json|--diagram power|voronoi|--dijkstra improved|classical|--no-shortcut|--svg OUT.svg|Exit status:|capacity exceeded|\"length_raw\"|\"dijkstra\"|Output is valid UTF-8|written as \\ufffd")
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
# issue 11's corridor: the unknown wall [14, 14.3] x [3, 9] across the route, detected at x = 11.5.
# Power mode (cover model, the default): the wall is 26 circles and the robot goes round it to the
# goal, in both path kinds; voronoi mode keeps the circumscribed model (radius 3.0 at (14.15, 6)),
# whose circle holds the robot: it stops with no_path, as the issue reports for the old default.
foreach(kind shortcut shortest)
    set(svg ${VP_APP_WORK}/sim_corridor_wall_${kind}.svg)
    vp_app_test(sim.corridor_wall.power.${kind} ARGS sim|tests/data/corridor_wall.json|--path|${kind}|--svg|${svg}
                EXIT 0 STATUS reached NO_STDERR
                TRAJ tests/data/corridor_wall.json
                TRAJ_ARGS --status|reached|--diagram|power|--replans|1|--detected|101
                SVG ${svg} SVG_LAYERS ${VP_SIM_LAYERS})
endforeach()
# issue 11, walls detected and known (tests/data/lcm_walls.json, also the LCM test's map): flat and round
# walls whole, an L-shape; the trajectory checked against the true shapes (the events are the scenario's
# pieces, a capsule's end disc a piece of its own: check_path traj --events no)
foreach(kind shortcut shortest)
    set(svg ${VP_APP_WORK}/sim_lcm_walls_${kind}.svg)
    vp_app_test(sim.lcm_walls.power.${kind} ARGS sim|tests/data/lcm_walls.json|--path|${kind}|--svg|${svg}
                EXIT 0 STATUS reached NO_STDERR
                TRAJ tests/data/lcm_walls.json TRAJ_ARGS --status|reached|--diagram|power|--replans|3|--events|no
                SVG ${svg} SVG_LAYERS ${VP_SIM_LAYERS}|cover)
endforeach()
vp_app_test(sim.corridor_wall.voronoi ARGS sim|tests/data/corridor_wall.json|--diagram|voronoi EXIT 3 STATUS no_path
            STDERR "closer than robot.radius to the circumscribed circle of detected obstacle 101"
            STDOUT "\"trajectory\":[[1,6],[11.5,6]],")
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

# ---- occupancy-grid maps (ROS map_server YAML + PGM): vp_plan plan --map, vp_plan map2scenario ---------
# The maps are generated (gen_gridmap.c) except the tiny hand-written P2 example tests/data/grid_tiny.*;
# paths are checked by check_gridpath.c against the map's CELLS (its own YAML/PGM reading, exact
# segment-to-square distances), not against the obstacles the import made.
add_executable(gen_gridmap gen_gridmap.c)
target_compile_options(gen_gridmap PRIVATE -std=c99 -Wall -Wextra -Werror)
add_executable(check_gridpath check_gridpath.c)
target_compile_options(check_gridpath PRIVATE -std=c99 -Wall -Wextra -Werror)
target_link_libraries(check_gridpath PRIVATE PkgConfig::CJSON m)
set(VP_GRID_WORK ${VP_APP_WORK}/grid)
file(MAKE_DIRECTORY ${VP_GRID_WORK})
add_test(NAME app.grid.gen.cases COMMAND gen_gridmap cases ${VP_GRID_WORK})
add_test(NAME app.grid.gen.office COMMAND gen_gridmap office ${VP_GRID_WORK})
add_test(NAME app.grid.gen.office_closed COMMAND gen_gridmap office ${VP_GRID_WORK} --closed)
set_tests_properties(app.grid.gen.cases PROPERTIES FIXTURES_SETUP grid_cases)
set_tests_properties(app.grid.gen.office PROPERTIES FIXTURES_SETUP grid_office)
set_tests_properties(app.grid.gen.office_closed PROPERTIES FIXTURES_SETUP grid_office_closed)

# vp_grid_test(NAME ARGS a|b [EXIT n] [STATUS s] [STDERR a|b] [STDOUT a|b] [PATH map.yaml] [PATH_ARGS a|b]
#              [FIXTURE f] [SVG file]): run_case.cmake with check_gridpath as the checker
function(vp_grid_test name)
    cmake_parse_arguments(T "" "ARGS;EXIT;STATUS;STDERR;STDOUT;PATH;PATH_ARGS;FIXTURE;SVG" "" ${ARGN})
    set(defs -DVP_PLAN=$<TARGET_FILE:vp_plan> -DCHECK=$<TARGET_FILE:check_gridpath> -DWORK=${VP_APP_WORK}
        -DNAME=grid.${name} "-DARGS=${T_ARGS}" -DEXPECT_EXIT=${T_EXIT})
    foreach(k STATUS STDERR STDOUT)
        if(DEFINED T_${k})
            list(APPEND defs "-DEXPECT_${k}=${T_${k}}")
        endif()
    endforeach()
    if(DEFINED T_PATH)
        list(APPEND defs -DPATH_CHECK=1 -DSCENARIO=${T_PATH} "-DPATH_CHECK_ARGS=${T_PATH_ARGS}")
    endif()
    if(DEFINED T_SVG)
        list(APPEND defs -DSVG=${T_SVG} -DXMLLINT=${VP_XMLLINT})
    endif()
    add_test(NAME app.grid.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake
             WORKING_DIRECTORY ${VP_APP_SRC})
    if(DEFINED T_FIXTURE)
        set_tests_properties(app.grid.${name} PROPERTIES FIXTURES_REQUIRED ${T_FIXTURE})
    endif()
endfunction()

# the office: 2000 x 2000 cells, through two doors and three corridors; the goal room's door closed: no path
set(VP_OFFICE_TASK --start|8,86.4|--goal|85,18.65|--robot-radius|0.25|--safety|0.05)
string(REPLACE ";" "|" VP_OFFICE_TASK "${VP_OFFICE_TASK}")
vp_grid_test(office ARGS plan|--map|${VP_GRID_WORK}/office.yaml|${VP_OFFICE_TASK} EXIT 0 STATUS ok
             STDOUT "\"scenario\":\"office\""
             PATH ${VP_GRID_WORK}/office.yaml PATH_ARGS --clearance|0.3|--radius|0.25|--start|8,86.4|--goal|85,18.65
             FIXTURE grid_office)
vp_grid_test(office_closed ARGS plan|--map|${VP_GRID_WORK}/office_closed.yaml|${VP_OFFICE_TASK} EXIT 3
             STATUS no_path STDERR "office_closed.yaml: no path from start to goal" FIXTURE grid_office_closed)
# the converter, then the scenario planned like any other (check_path against its polygons)
vp_grid_test(office_m2s ARGS map2scenario|${VP_GRID_WORK}/office.yaml|${VP_OFFICE_TASK} EXIT 0
             STDOUT "\"format\": \"voroplan-scenario/1\"|\"polygon\": " STDERR "occupied" FIXTURE grid_office)
set_tests_properties(app.grid.office_m2s PROPERTIES FIXTURES_SETUP grid_office_scn)
add_test(NAME app.grid.office_pieces COMMAND check_gridpath pieces ${VP_GRID_WORK}/office.yaml
         ${VP_APP_WORK}/grid.office_m2s.out.json 0.05)
set_tests_properties(app.grid.office_pieces PROPERTIES FIXTURES_REQUIRED grid_office_scn)
vp_app_test(grid.office_scenario ARGS plan|${VP_APP_WORK}/grid.office_m2s.out.json EXIT 0 STATUS ok
            PATH ${VP_APP_WORK}/grid.office_m2s.out.json FIXTURE grid_office_scn)

# the small maps: P5, P2, 16-bit, negate, thresholds, unknown cells
set(VP_SMALL_TASK --start|2,4|--goal|6.5,4.5|--robot-radius|0.2|--safety|0.05)
string(REPLACE ";" "|" VP_SMALL_TASK "${VP_SMALL_TASK}")
set(VP_SMALL_CHECK --clearance|0.25|--radius|0.2|--start|2,4|--goal|6.5,4.5)
string(REPLACE ";" "|" VP_SMALL_CHECK "${VP_SMALL_CHECK}")
# issue 11 in the cover model: the import's tolerance is the planner's (regress_grid_tolerance_to_planner:
# at --tolerance 0.1 the 16 pieces of small_p5 are 16 generators, one circle each; the planner kept its
# own 0.05 m before and cut them again), and map2scenario writes the model with it.
vp_grid_test(regress_grid_tolerance_to_planner
             ARGS plan|--map|${VP_GRID_WORK}/small_p5.yaml|${VP_SMALL_TASK}|--tolerance|0.1 EXIT 0 STATUS ok
             STDOUT "\"generators\":16," PATH ${VP_GRID_WORK}/small_p5.yaml PATH_ARGS ${VP_SMALL_CHECK}
             FIXTURE grid_cases)
vp_grid_test(m2s_model ARGS map2scenario|${VP_GRID_WORK}/small_p5.yaml|${VP_SMALL_TASK}|--tolerance|0.1 EXIT 0
             STDOUT "\"model\": {\"obstacles\": \"cover\", \"tolerance\": 0.1}"
             STDERR "boundary cells -> 16 obstacles (tolerance 0.1 m)" FIXTURE grid_cases)
# a solid region costs its outline, not its area, in the cover model: blocks of side 40..320 cells
add_executable(grid_cover grid_cover.c)
target_compile_options(grid_cover PRIVATE -std=c99 -Wall -Wextra -Werror)
target_link_libraries(grid_cover PRIVATE vp_app_common m)
add_test(NAME app.grid.outline_cover COMMAND grid_cover outline ${VP_GRID_WORK})

foreach(map small_p5 small_p2 small_16 small_p2_16 small_neg gray_free)
    vp_grid_test(${map} ARGS plan|--map|${VP_GRID_WORK}/${map}.yaml|${VP_SMALL_TASK}
                 EXIT 0 STATUS ok PATH ${VP_GRID_WORK}/${map}.yaml PATH_ARGS ${VP_SMALL_CHECK} FIXTURE grid_cases)
endforeach()
# the paper's merge (voronoi) joins the touching inflated circles of a wall's pieces into one circle round
# the whole map: no path (the import's pieces are meant for the power diagram)
vp_grid_test(small_p5.voronoi ARGS plan|--map|${VP_GRID_WORK}/small_p5.yaml|${VP_SMALL_TASK}|--diagram|voronoi
             EXIT 3 STATUS no_path STDOUT "\"generators\":1," FIXTURE grid_cases)
# gray 128 in the door: unknown at the default thresholds, so occupied unless --unknown-free
vp_grid_test(gray_unknown ARGS plan|--map|${VP_GRID_WORK}/gray_default.yaml|${VP_SMALL_TASK} EXIT 3 STATUS no_path
             FIXTURE grid_cases)
vp_grid_test(gray_unknown_free ARGS plan|--map|${VP_GRID_WORK}/gray_default.yaml|${VP_SMALL_TASK}|--unknown-free
             EXIT 0 STATUS ok PATH ${VP_GRID_WORK}/gray_default.yaml PATH_ARGS ${VP_SMALL_CHECK}|--unknown-free
             FIXTURE grid_cases)
# occupied_thresh 0.4: the gray is occupied, --unknown-free does not open it
vp_grid_test(gray_occupied ARGS plan|--map|${VP_GRID_WORK}/gray_occ.yaml|${VP_SMALL_TASK}|--unknown-free EXIT 3
             STATUS no_path FIXTURE grid_cases)
vp_grid_test(closed ARGS plan|--map|${VP_GRID_WORK}/closed.yaml|${VP_SMALL_TASK} EXIT 3 STATUS no_path FIXTURE grid_cases)
vp_grid_test(negate_missing ARGS plan|--map|${VP_GRID_WORK}/small_neg_wrong.yaml|${VP_SMALL_TASK} EXIT 2
             STATUS invalid STDERR "small_neg_wrong.yaml: start: [2, 4] is closer than robot.radius 0.2 to the occupied cell"
             FIXTURE grid_cases)
# the unknown block (x 5.5..6.1, y 5..5.5) is an obstacle by default: a goal inside it is rejected
vp_grid_test(goal_in_unknown ARGS plan|--map|${VP_GRID_WORK}/small_p5.yaml|--start|2,4|--goal|5.8,5.2|--robot-radius|0.2
             EXIT 2 STATUS invalid STDERR "small_p5.yaml: goal: [5.8, 5.2] is closer than robot.radius 0.2 to the unknown (treated as occupied) cell"
             FIXTURE grid_cases)
# a goal inside a solid block (no boundary piece near it) is rejected by the cell check
vp_grid_test(start_in_block ARGS plan|--map|${VP_GRID_WORK}/small_p5.yaml|--start|4,2.7|--goal|6.5,4.5|--robot-radius|0.01
             EXIT 2 STATUS invalid STDERR "start: [4, 2.7] is closer than robot.radius 0.01 to the occupied cell"
             FIXTURE grid_cases)
# the tiny hand-written P2 example (comments in the header, maxval 15)
vp_grid_test(tiny ARGS plan|--map|tests/data/grid_tiny.yaml|--start|0.2,0.6|--goal|1.0,0.6|--robot-radius|0.1
             EXIT 0 STATUS ok STDOUT "\"scenario\":\"grid_tiny\""
             PATH tests/data/grid_tiny.yaml PATH_ARGS --clearance|0.1|--start|0.2,0.6|--goal|1.0,0.6)
vp_grid_test(small_svg ARGS plan|--map|${VP_GRID_WORK}/small_p5.yaml|${VP_SMALL_TASK}|--svg|${VP_GRID_WORK}/small_p5.svg
             EXIT 0 STATUS ok SVG ${VP_GRID_WORK}/small_p5.svg FIXTURE grid_cases)
vp_grid_test(closed_svg ARGS plan|--map|${VP_GRID_WORK}/closed.yaml|${VP_SMALL_TASK}|--svg|${VP_GRID_WORK}/closed.svg
             EXIT 3 STATUS no_path SVG ${VP_GRID_WORK}/closed.svg FIXTURE grid_cases)
vp_grid_test(tiny_m2s ARGS map2scenario|tests/data/grid_tiny.yaml|--start|0.2,0.6|--goal|1.0,0.6|--robot-radius|0.1
             EXIT 0 STDERR "tests/data/grid_tiny.yaml: 96 cells, 8 occupied, 1 unknown (occupied), 9 boundary cells -> 3 obstacles"
             STDOUT "\"workspace\": {\"min\": [0,0], \"max\": [1.2,0.8]}|\"robot\": {\"radius\": 0.1, \"safety\": 0}")

# boundary only, counted by hand: the wall (4 x 40 cells less the 4 x 8 gap: 128 cells) has 68 boundary cells
# (its two long sides and the gap's faces; not the map's edge), the 6 x 5 block 18 of 30, the 5 x 6 unknown
# block 18 of 30 (occupied by default, free with --unknown-free)
vp_grid_test(boundary_counts ARGS map2scenario|${VP_GRID_WORK}/small_p5.yaml|${VP_SMALL_TASK} EXIT 0
             STDERR "small_p5.yaml: 2400 cells, 158 occupied, 30 unknown (occupied), 104 boundary cells -> " FIXTURE grid_cases)
vp_grid_test(boundary_counts_unknown_free ARGS map2scenario|${VP_GRID_WORK}/small_p5.yaml|${VP_SMALL_TASK}|--unknown-free
             EXIT 0 STDERR "small_p5.yaml: 2400 cells, 158 occupied, 30 unknown (free), 86 boundary cells -> " FIXTURE grid_cases)

foreach(t boundary_counts boundary_counts_unknown_free)
    set(uf "")
    if(t MATCHES "unknown_free")
        set(uf --unknown-free)
    endif()
    set_tests_properties(app.grid.${t} PROPERTIES FIXTURES_SETUP grid_${t})
    add_test(NAME app.grid.${t}.pieces COMMAND check_gridpath pieces ${VP_GRID_WORK}/small_p5.yaml
             ${VP_APP_WORK}/grid.${t}.out.json 0.05 ${uf})
    set_tests_properties(app.grid.${t}.pieces PROPERTIES FIXTURES_REQUIRED grid_${t})
endforeach()

# bad images: exit 2, the message names the file and the problem
set(VP_GRID_BAD_IMAGES
    "truncated|bad_truncated.pgm: truncated image data: 60 x 40 samples of 1 byte(s) need 2400 bytes, got 2300"
    "extra|bad_extra.pgm: wrong size: more data after the 60 x 40 image"
    "magic|bad_magic.pgm: bad magic (not a PGM image: expected P5 or P2)"
    "absurd|bad_absurd.pgm: header: image is 100000 x 100000 cells (each side must be 1..16384)"
    "maxval0|bad_maxval0.pgm: header: maxval 0 (must be 1..65535)"
    "maxval_big|bad_maxval_big.pgm: header: maxval 70000 (must be 1..65535)"
    "p2_over|bad_p2_over.pgm: sample 2 (column 0, row 1): not a number in 0..maxval 255"
    "p2_short|bad_p2_short.pgm: truncated image data: 2 x 2 = 4 samples expected, got 3"
    "p2_word|bad_p2_word.pgm: sample 1 (column 1, row 0): not a number in 0..maxval 255"
    "header_eof|bad_header_eof.pgm: truncated header: missing height"
)
foreach(c IN LISTS VP_GRID_BAD_IMAGES)
    string(FIND "${c}" "|" bar)
    string(SUBSTRING "${c}" 0 ${bar} file)
    math(EXPR from "${bar} + 1")
    string(SUBSTRING "${c}" ${from} -1 text)
    vp_grid_test(bad_image.${file} ARGS plan|--map|${VP_GRID_WORK}/bad_${file}.yaml|${VP_SMALL_TASK} EXIT 2
                 STATUS invalid STDERR "${text}" FIXTURE grid_cases)
endforeach()
# bad YAML files (hand-written, tests/data/grid_bad_*.yaml): the message names the file, line and key
set(VP_GRID_BAD_YAML
    "nan|:3: resolution: must be a finite number (got 'nan')"
    "missing|: resolution: missing (required)"
    "yaw|:4: origin: yaw 0.5 is not supported (only 0: rotate the image instead)"
    "key|:5: colour: unknown key (map_server keys:"
    "indent|:4: indented line: nested structure is not supported"
    "dup|:6: resolution: given twice (first on line 3)"
    "origin|:4: origin: must be a list [x, y, yaw] of 3 numbers (got 2)"
    "thresh|:6: free_thresh: must be < occupied_thresh (got 0.7 >= 0.65)"
    "negative|:3: resolution: must be > 0 (got -0.05)"
    "mode|:8: mode: 'raw' is not supported (trinary or scale)"
    "image|:2: image: cannot open 'tests/data/no_such.pgm': No such file or directory"
    "syntax|:2: expected 'key: value' (got 'image grid_tiny.pgm')"
)
foreach(c IN LISTS VP_GRID_BAD_YAML)
    string(FIND "${c}" "|" bar)
    string(SUBSTRING "${c}" 0 ${bar} file)
    math(EXPR from "${bar} + 1")
    string(SUBSTRING "${c}" ${from} -1 text)
    vp_grid_test(bad_yaml.${file} ARGS plan|--map|tests/data/grid_bad_${file}.yaml|--start|0.2,0.6|--goal|1.0,0.6|--robot-radius|0.1
                 EXIT 2 STATUS invalid STDERR "tests/data/grid_bad_${file}.yaml${text}")
endforeach()
vp_grid_test(missing_file ARGS plan|--map|tests/data/grid_none.yaml|--start|1,1|--goal|2,2|--robot-radius|0.2 EXIT 2
             STATUS invalid STDERR "tests/data/grid_none.yaml: cannot open: No such file or directory")
# command line
vp_grid_test(cli.no_start ARGS plan|--map|tests/data/grid_tiny.yaml|--goal|3.25,0.75|--robot-radius|0.2 EXIT 2
             STATUS invalid STDERR "tests/data/grid_tiny.yaml: --start: missing (required with a map)")
vp_grid_test(cli.bad_xy ARGS plan|--map|tests/data/grid_tiny.yaml|--start|1|--goal|3.25,0.75|--robot-radius|0.2 EXIT 2
             STATUS invalid STDERR "--start: must be X,Y in metres (got '1')")
vp_grid_test(cli.nan_xy ARGS plan|--map|tests/data/grid_tiny.yaml|--start|nan,1|--goal|3.25,0.75|--robot-radius|0.2 EXIT 2
             STATUS invalid STDERR "--start: must be X,Y in metres, finite numbers (got 'nan,1')")
vp_grid_test(cli.bad_tolerance ARGS plan|--map|tests/data/grid_tiny.yaml|--start|0.2,0.6|--goal|1.0,0.6|--robot-radius|0.1|--tolerance|0
             EXIT 2 STATUS invalid STDERR "--tolerance: must be a number of metres > 0 (got '0')")
# regress_float_positive_underflow's command-line edge: a subnormal radius would be written by map2scenario
# into a file that the scenario parser refuses
vp_grid_test(cli.subnormal_radius ARGS plan|--map|tests/data/grid_tiny.yaml|--start|0.2,0.6|--goal|1.0,0.6|--robot-radius|1e-310
             EXIT 2 STATUS invalid STDERR "--robot-radius: 1e-310 is below the least positive normal number of the planner's double")
vp_grid_test(cli.subnormal_radius.map2scenario
             ARGS map2scenario|tests/data/grid_tiny.yaml|--start|0.2,0.6|--goal|1.0,0.6|--robot-radius|1e-310
             EXIT 2 STDERR "--robot-radius: 1e-310 is below the least positive normal number of the planner's double")
vp_grid_test(cli.tolerance_below_cell ARGS plan|--map|tests/data/grid_tiny.yaml|--start|0.2,0.6|--goal|1.0,0.6|--robot-radius|0.1|--tolerance|0.01
             EXIT 2 STATUS invalid STDERR "tests/data/grid_tiny.yaml: --tolerance 0.01 m: smaller than what one cell's circumscribed circle exceeds the cell by (0.0207106781 m at resolution 0.1 m)")
vp_grid_test(cli.both ARGS plan|tests/data/default.json|--map|tests/data/grid_tiny.yaml EXIT 2 STATUS invalid
             STDERR "a scenario file 'tests/data/default.json' and --map: give one of them")
vp_grid_test(cli.start_without_map ARGS plan|tests/data/default.json|--start|1,1 EXIT 2 STATUS invalid
             STDERR "--start, --goal, --robot-radius go with --map")
vp_grid_test(cli.m2s_no_file ARGS map2scenario EXIT 2 STDERR "map2scenario: missing the map file")
vp_grid_test(cli.m2s_bad_yaml ARGS map2scenario|tests/data/grid_bad_nan.yaml|--start|1,1|--goal|2,2|--robot-radius|0.2
             EXIT 2 STDERR "tests/data/grid_bad_nan.yaml:3: resolution: must be a finite number (got 'nan')")
# more obstacles than the capacity: a tolerance so small that only 1 x 1 pieces fit -> exit 4
vp_grid_test(capacity ARGS plan|--map|${VP_GRID_WORK}/office.yaml|${VP_OFFICE_TASK}|--tolerance|0.011 EXIT 4
             STATUS capacity STDERR "office.yaml: the boundary of the|obstacles at tolerance 0.011 m, more than the planner's capacity VP_MAX_OBSTACLES"
             FIXTURE grid_office)

# ---- issue 8 reproducers: a collision-free path (checked against the true shapes) in both diagrams ----
foreach(map regress_polygon_margin_escape regress_near_collinear_poles regress_join_split_edge)
    foreach(diagram power voronoi)
        # the path kinds the reproducers broke (the shortcut path, the default then, and the roadmap
        # path it shortens); shortest is the default now
        vp_app_test(${map}.${diagram} ARGS plan|tests/data/${map}.json|--diagram|${diagram}|--path|shortcut
                    EXIT 0 STATUS ok PATH tests/data/${map}.json PATH_ARGS --diagram|${diagram})
        vp_app_test(${map}.${diagram}.roadmap ARGS plan|tests/data/${map}.json|--diagram|${diagram}|--path|roadmap
                    EXIT 0 STATUS ok PATH tests/data/${map}.json PATH_ARGS --diagram|${diagram})
        # the shortest-path search obeys the same margin rule (regress_shortest_margin_escape)
        vp_app_test(${map}.${diagram}.shortest ARGS plan|tests/data/${map}.json|--diagram|${diagram}|--path|shortest
                    EXIT 0 STATUS ok PATH tests/data/${map}.json PATH_ARGS --diagram|${diagram})
    endforeach()
endforeach()

# regress_voronoi_merge_out_of_range (issue 8, reproducer 4's symptom in voronoi mode): every inflated circle
# passes the range check, but voronoi mode's merge of the three makes a circle beyond VP_COORD_MAX (G4);
# vp_plan said "coordinate out of range" from the build with exit 1 (internal error). Now exit 2 naming
# obstacles and the cause, in plan and sim; power mode plans the same map.
set(vp_merge_range_msg "tests/data/regress_voronoi_merge_out_of_range.json: obstacles: in voronoi mode overlapping inflated circles merge into their smallest enclosing circle, and a merged circle of this map lies beyond the planner's coordinate range of +-30000 m")
vp_app_test(regress_voronoi_merge_out_of_range.voronoi
            ARGS plan|tests/data/regress_voronoi_merge_out_of_range.json|--diagram|voronoi
            EXIT 2 STATUS invalid STDERR "${vp_merge_range_msg}")
vp_app_test(regress_voronoi_merge_out_of_range.sim_voronoi
            ARGS sim|tests/data/regress_voronoi_merge_out_of_range.json|--diagram|voronoi
            EXIT 2 STATUS invalid STDERR "${vp_merge_range_msg}")
vp_app_test(regress_voronoi_merge_out_of_range.power ARGS plan|tests/data/regress_voronoi_merge_out_of_range.json
            EXIT 0 STATUS ok PATH tests/data/regress_voronoi_merge_out_of_range.json)

# ---- vp_bench ---------------------------------------------------------------------------------------
# a small run of every part (cold/warm, plans in three kinds, local updates): it exits 1 when the
# classical and improved searches disagree, when the shortest path fails where the shortcut path exists,
# or when an updated map differs from a full build
add_test(NAME app.vp_bench.smoke
         COMMAND sh -c "out=$($0 --sizes 50,200 --queries 4 --updates 6 --diagram both) || exit 1; \
echo \"$out\"; echo \"$out\" | grep -q '\"identical_to_rebuild\":false' && exit 1; \
test $(echo \"$out\" | grep -c '\"plan_ms_shortest_median\"') = 4 && \
test $(echo \"$out\" | grep -c '\"identical_to_rebuild\":true') = 4"
                 $<TARGET_FILE:vp_bench>)

# ---- the path kind in the JSON: the exact shortest path is the default of plan and sim --------------
vp_app_test(path_kind.plan_default ARGS plan|tests/data/default.json STDOUT "\"path_kind\":\"shortest\""
            PATH tests/data/default.json)
vp_app_test(path_kind.plan_shortcut ARGS plan|tests/data/default.json|--path|shortcut
            STDOUT "\"path_kind\":\"shortcut\"" PATH tests/data/default.json)
vp_app_test(path_kind.sim_default ARGS sim|tests/data/sim_block.json STDOUT "\"path_kind\":\"shortest\""
            TRAJ tests/data/sim_block.json)
vp_app_test(path_kind.sim_roadmap ARGS sim|tests/data/sim_block.json|--path|roadmap
            STDOUT "\"path_kind\":\"roadmap\"" TRAJ tests/data/sim_block.json)
