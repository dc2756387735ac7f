# Integration tests (integration.*): vp_daemon and vp_fake_sensor as real processes over LCM udpm://
# on a test-specific multicast group and port. tools/test runs ctest inside `unshare -n` with
# `ip link set lo up && ip route add 224.0.0.0/4 dev lo`: the traffic stays on loopback. Outside such
# a namespace without a multicast route LCM cannot start and every test fails fast (timeouts
# everywhere, processes killed on every exit path).
if(NOT VP_HAVE_LCM OR NOT TARGET vp_daemon OR NOT TARGET vp_fake_sensor)
    if(VP_REQUIRE_ALL) # CI: no test may vanish (apps/CMakeLists.txt)
        message(FATAL_ERROR "voroplan: VP_REQUIRE_ALL is ON but the LCM programs are not built: no integration tests")
    endif()
    message(STATUS "voroplan: LCM programs not built: no integration tests")
    return()
endif()
if(VP_REQUIRE_ALL)
    find_program(VP_LCM_LOGGER lcm-logger)
    find_program(VP_LCM_LOGPLAYER lcm-logplayer)
    if(NOT VP_LCM_LOGGER OR NOT VP_LCM_LOGPLAYER)
        message(FATAL_ERROR "voroplan: VP_REQUIRE_ALL is ON and lcm-logger / lcm-logplayer (liblcm-bin) are not "
                            "found: integration.log_replay would be dropped (tools/setup --lcm)")
    endif()
endif()
if(NOT TARGET PkgConfig::CJSON)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
endif()

add_executable(lcm_compare lcm_compare.c)
target_compile_options(lcm_compare PRIVATE ${VP_LIGHT_FLAGS})
target_link_libraries(lcm_compare PRIVATE PkgConfig::CJSON m)

set(VP_INT_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${VP_INT_WORK})
get_filename_component(VP_INT_SRC ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

# one multicast port per test, so that tests running in parallel never hear each other
set(VP_INT_PORT 17801)
function(vp_int_url out)
    set(${out} "udpm://239.255.76.81:${VP_INT_PORT}?ttl=0" PARENT_SCOPE)
    math(EXPR p "${VP_INT_PORT} + 1")
    set(VP_INT_PORT ${p} PARENT_SCOPE)
endfunction()

# scenario diagram expected-exit expected-replans
set(cases
    "default power 0 2" "default voronoi 0 2"
    "sim_block power 0 1" "sim_block voronoi 0 1"
    "sim_inside power 0 1" "sim_inside voronoi 0 1"
    "sim_two power 0 2" "sim_two voronoi 0 2"
    "sim_fov power 0 1" "sim_fov voronoi 0 1"
    "sim_no_path power 3 1"
    "sim_blind power 5 0")
foreach(c IN LISTS cases)
    separate_arguments(f UNIX_COMMAND "${c}")
    list(GET f 0 map)
    list(GET f 1 diagram)
    list(GET f 2 code)
    list(GET f 3 replans)
    if(NOT EXISTS ${VP_INT_SRC}/tests/data/${map}.json)
        continue()
    endif()
    vp_int_url(url)
    add_test(NAME integration.sim.${map}.${diagram}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_sim.sh $<TARGET_FILE:vp_daemon> $<TARGET_FILE:vp_fake_sensor>
                     $<TARGET_FILE:vp_plan> $<TARGET_FILE:lcm_compare> ${VP_INT_WORK} sim.${map}.${diagram}
                     tests/data/${map}.json ${diagram} ${url} ${code} ${replans}
             WORKING_DIRECTORY ${VP_INT_SRC})
    set_tests_properties(integration.sim.${map}.${diagram} PROPERTIES TIMEOUT 90)
endforeach()
# The runs above follow the exact shortest path (the default: the polyline with its arc points); the
# same runs with the string-pulled roadmap path (vp_daemon --path shortcut, vp_plan sim --path
# shortcut), power mode (voronoi's replans differ little).
set(shortcut_cases "default power 0 2" "sim_block power 0 1" "sim_inside power 0 1" "sim_two power 0 2"
    "sim_fov power 0 1")
foreach(c IN LISTS shortcut_cases)
    separate_arguments(f UNIX_COMMAND "${c}")
    list(GET f 0 map)
    list(GET f 1 diagram)
    list(GET f 2 code)
    list(GET f 3 replans)
    vp_int_url(url)
    add_test(NAME integration.sim.${map}.${diagram}.shortcut
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_sim.sh $<TARGET_FILE:vp_daemon> $<TARGET_FILE:vp_fake_sensor>
                     $<TARGET_FILE:vp_plan> $<TARGET_FILE:lcm_compare> ${VP_INT_WORK} sim.${map}.${diagram}.shortcut
                     tests/data/${map}.json ${diagram} ${url} ${code} ${replans}
             WORKING_DIRECTORY ${VP_INT_SRC})
    set_tests_properties(integration.sim.${map}.${diagram}.shortcut PROPERTIES TIMEOUT 90
                         ENVIRONMENT "VP_PLAN_OPTS=--path shortcut")
endforeach()

# Issue 10's length target on PythonRobotics' VoronoiRoadMap demo map (its 322 wall points as circles of
# radius 0.05, robot radius 5, start (10, 10), goal (50, 50)): the default path, <= 112.4 m, checked.
add_test(NAME integration.target.pythonrobotics_length
         COMMAND ${CMAKE_COMMAND} -DVP_PLAN=$<TARGET_FILE:vp_plan> -DCHECK=$<TARGET_FILE:check_path>
                 -DSCENARIO=tests/data/pythonrobotics_voronoi.json -DKIND=shortest -DMAX_LENGTH=112.4
                 -DOUT=${VP_INT_WORK}/pythonrobotics_length.json -P ${CMAKE_CURRENT_SOURCE_DIR}/path_length_target.cmake
         WORKING_DIRECTORY ${VP_INT_SRC})

# lcm_it.c: what the LCM integration tests share (the last status and path, pumping LCM)
add_library(lcm_it STATIC lcm_it.c)
target_compile_options(lcm_it PRIVATE ${VP_APP_FLAGS})
target_link_libraries(lcm_it PUBLIC vp_lcm_common)

# The hostile publisher: bad messages of every kind, floods; the daemon stays up and counts them.
add_executable(lcm_hostile lcm_hostile.c)
target_compile_options(lcm_hostile PRIVATE ${VP_LIGHT_FLAGS})
target_link_libraries(lcm_hostile PRIVATE lcm_it vp_lcm_common)
vp_int_url(url)
add_test(NAME integration.hostile
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_hostile.sh $<TARGET_FILE:vp_daemon> $<TARGET_FILE:lcm_hostile>
                 ${VP_INT_WORK} ${url} tests/data/default.json
         WORKING_DIRECTORY ${VP_INT_SRC})
set_tests_properties(integration.hostile PROPERTIES TIMEOUT 120)

# The log test: a run recorded with lcm-logger, replayed with lcm-logplayer (input channels only)
# into a fresh daemon: the same paths, bit for bit. Needs lcm-logger and lcm-logplayer (liblcm-bin).
find_program(VP_LCM_LOGGER lcm-logger)
find_program(VP_LCM_LOGPLAYER lcm-logplayer)
add_executable(lcm_logpaths lcm_logpaths.c)
target_compile_options(lcm_logpaths PRIVATE ${VP_LIGHT_FLAGS})
target_link_libraries(lcm_logpaths PRIVATE vp_lcm_common)
if(VP_LCM_LOGGER AND VP_LCM_LOGPLAYER)
    vp_int_url(url_record)
    vp_int_url(url_replay)
    add_test(NAME integration.log_replay
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_log_replay.sh $<TARGET_FILE:vp_daemon>
                     $<TARGET_FILE:vp_fake_sensor> $<TARGET_FILE:lcm_logpaths> ${VP_INT_WORK}
                     tests/data/default.json ${url_record} ${url_replay}
             WORKING_DIRECTORY ${VP_INT_SRC})
    set_tests_properties(integration.log_replay PROPERTIES TIMEOUT 90)
else()
    message(STATUS "voroplan: lcm-logger / lcm-logplayer not found (liblcm-bin): no integration.log_replay")
endif()

# regress_stale_request_new_map (issue 8, reproducer 5): corridor.json then default.json against one
# daemon; the second run's first path answers its own request on its own map.
vp_int_url(url)
add_test(NAME integration.regress_stale_request_new_map
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_two_runs.sh $<TARGET_FILE:vp_daemon> $<TARGET_FILE:vp_fake_sensor>
                 $<TARGET_FILE:vp_plan> $<TARGET_FILE:lcm_compare> ${VP_INT_WORK} ${url}
                 tests/data/corridor.json tests/data/default.json
         WORKING_DIRECTORY ${VP_INT_SRC})
set_tests_properties(integration.regress_stale_request_new_map PROPERTIES TIMEOUT 90)

# The journal on its own (CMocka): CRC-32 vectors, truncation at every byte, every bit flipped, the
# order of a replace (write, fsync, rename, fsync of the directory) and replaces whose fsync fails.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
add_executable(test_vp_journal test_vp_journal.c)
target_compile_options(test_vp_journal PRIVATE ${VP_APP_FLAGS})
target_link_libraries(test_vp_journal PRIVATE vp_journal PkgConfig::CMOCKA)
# fsync and rename wrapped: the order of a replace, and replaces whose fsync fails
target_link_options(test_vp_journal PRIVATE -Wl,--wrap=fsync -Wl,--wrap=rename)
add_test(NAME unit.vp_journal COMMAND test_vp_journal)

# Fault tests (issue 13): the daemon killed with SIGKILL 50 times during an LCM run (and again during
# some restarts), restarted on its journal (map and paths checked against the library's fresh build,
# status_t's journal counters), then 100 truncated or bit-flipped copies of the journal replayed (no
# crash, exactly the valid prefix and its state), then the daemon on a torn and on corrupt journals.
add_executable(lcm_faults lcm_faults.c)
target_compile_options(lcm_faults PRIVATE ${VP_LIGHT_FLAGS})
target_link_libraries(lcm_faults PRIVATE lcm_it vp_lcm_common)
vp_int_url(url)
add_test(NAME integration.faults.kill_and_corrupt
         COMMAND $<TARGET_FILE:lcm_faults> $<TARGET_FILE:vp_daemon> ${url} tests/data/default.json ${VP_INT_WORK}
                 50 100 1
         WORKING_DIRECTORY ${VP_INT_SRC})
set_tests_properties(integration.faults.kill_and_corrupt PROPERTIES TIMEOUT 300) # asan: ~2 min

# A 12000-obstacle map (about 400 KB): published once per round, it must arrive and be applied
# (recv_buf_size on the daemon's URL); a request for a map never sent is counted (maps_missed).
add_executable(lcm_bigmap lcm_bigmap.c)
target_compile_options(lcm_bigmap PRIVATE ${VP_LIGHT_FLAGS})
target_link_libraries(lcm_bigmap PRIVATE lcm_it vp_lcm_common)
vp_int_url(url)
add_test(NAME integration.big_map
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_bigmap.sh $<TARGET_FILE:vp_daemon> $<TARGET_FILE:lcm_bigmap>
                 ${VP_INT_WORK} ${url} 3
         WORKING_DIRECTORY ${VP_INT_SRC})
set_tests_properties(integration.big_map PROPERTIES TIMEOUT 180)
# The same map against a daemon whose receive buffer (--recv-buf 16384: 32 KB in the kernel) cannot hold
# one LCM fragment: the map is lost, and the loss is counted (status_t.udp_drops), the request naming it
# in maps_missed.
vp_int_url(url)
add_test(NAME integration.big_map_loss_counted
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_bigmap.sh $<TARGET_FILE:vp_daemon> $<TARGET_FILE:lcm_bigmap>
                 ${VP_INT_WORK}/loss ${url} 0 --recv-buf 16384
         WORKING_DIRECTORY ${VP_INT_SRC})
set_tests_properties(integration.big_map_loss_counted PROPERTIES TIMEOUT 60)

# Packet loss (20%: netem in the test's own namespace, or nftables' random drop where the kernel has
# no netem; neither: the test fails) and a fake sensor killed mid-run and resumed.
vp_int_url(url)
add_test(NAME integration.faults.packet_loss
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_loss.sh $<TARGET_FILE:vp_daemon> $<TARGET_FILE:vp_fake_sensor>
                 $<TARGET_FILE:vp_plan> $<TARGET_FILE:lcm_compare> ${VP_INT_WORK} ${url}
                 tests/data/default.json tests/data/sim_two.json tests/data/sim_block.json tests/data/corridor.json
         WORKING_DIRECTORY ${VP_INT_SRC})
set_tests_properties(integration.faults.packet_loss PROPERTIES TIMEOUT 200)
vp_int_url(url)
add_test(NAME integration.faults.sensor_restart
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_resume.sh $<TARGET_FILE:vp_daemon> $<TARGET_FILE:vp_fake_sensor>
                 ${VP_INT_WORK} ${url} tests/data/default.json
         WORKING_DIRECTORY ${VP_INT_SRC})
set_tests_properties(integration.faults.sensor_restart PROPERTIES TIMEOUT 90)
# the same with --journal-batch 8 (fsync every 8 records): a process kill still loses nothing
vp_int_url(url)
add_test(NAME integration.faults.kill_batch
         COMMAND $<TARGET_FILE:lcm_faults> $<TARGET_FILE:vp_daemon> ${url} tests/data/default.json ${VP_INT_WORK}
                 15 20 2 8
         WORKING_DIRECTORY ${VP_INT_SRC})
set_tests_properties(integration.faults.kill_batch PROPERTIES TIMEOUT 120)
# regress_journal_known_detection: a detection of an obstacle the map held exactly so (a new seq and
# pose) was answered but not journaled: killed after it, the restarted daemon published the older
# path. 20 kills with 40% of the changes such detections.
vp_int_url(url)
add_test(NAME integration.regress_journal_known_detection
         COMMAND $<TARGET_FILE:lcm_faults> $<TARGET_FILE:vp_daemon> ${url} tests/data/default.json ${VP_INT_WORK}
                 20 10 3 1 0.4
         WORKING_DIRECTORY ${VP_INT_SRC})
set_tests_properties(integration.regress_journal_known_detection PROPERTIES TIMEOUT 120)
# regress_fleet_journal_snapshot: a fleet daemon's snapshot held the other robots' discs, which its
# own replay refuses: restarted, it lost its whole journal. Two robots, snapshots, both journals replayed.
vp_int_url(url)
add_test(NAME integration.regress_fleet_journal_snapshot
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_fleet_journal.sh $<TARGET_FILE:vp_daemon>
                 $<TARGET_FILE:vp_fake_sensor> ${VP_INT_WORK} ${url}
                 tests/data/fleet_corridor_r1.json tests/data/fleet_corridor_r2.json
         WORKING_DIRECTORY ${VP_INT_SRC})
set_tests_properties(integration.regress_fleet_journal_snapshot PROPERTIES TIMEOUT 90)

# The fleet (issue 14): robots sharing detections and avoiding each other's discs. fleet_check is
# the independent checker of the tracks (no two discs overlap, no rediscovery, all reached).
add_executable(fleet_check fleet_check.c)
target_compile_options(fleet_check PRIVATE ${VP_LIGHT_FLAGS})
target_link_libraries(fleet_check PRIVATE m)
add_test(NAME integration.fleet.checker
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_fleet_checker.sh $<TARGET_FILE:fleet_check> ${VP_INT_WORK})
set_tests_properties(integration.fleet.checker PROPERTIES TIMEOUT 30)
# name mode min-shared scenarios...: "hosts": one network namespace per robot on a bridge; "one": one
# namespace. min-shared: the sightings of an obstacle another robot had reported that the routes make
# certain (fleet_check --min-shared; every other sighting of a reported obstacle is a rediscovery and
# fails): in the corridor robots 1 and 2 both drive its whole length past both unknown obstacles (each
# detects one and takes the other from the fleet: 2; robot 3 usually adds 2), in the crossing the two
# robots of each street pass that street's obstacle (2).
set(fleet_cases
    "corridor hosts 2 fleet_corridor_r1 fleet_corridor_r2 fleet_corridor_r3"
    "crossing hosts 2 fleet_crossing_r1 fleet_crossing_r2 fleet_crossing_r3 fleet_crossing_r4")
foreach(c IN LISTS fleet_cases)
    separate_arguments(f UNIX_COMMAND "${c}")
    list(POP_FRONT f fname fmode fmin)
    set(files "")
    foreach(s IN LISTS f)
        list(APPEND files tests/data/${s}.json)
    endforeach()
    add_test(NAME integration.fleet.${fname}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_fleet.sh $<TARGET_FILE:vp_daemon> $<TARGET_FILE:vp_fake_sensor>
                     $<TARGET_FILE:fleet_check> ${VP_INT_WORK} ${fname} ${fmode} ${files}
             WORKING_DIRECTORY ${VP_INT_SRC})
    set_tests_properties(integration.fleet.${fname} PROPERTIES TIMEOUT 120 ENVIRONMENT "VP_FLEET_MIN_SHARED=${fmin}")
endforeach()
# regress_fleet_orbit_ratchet: two robots meet in the open at right angles at the same time. With exact
# shortest paths each one hugged the other's disc (shrunk off it at every pose) and both went round the
# same way, closing in pose by pose until their bodies overlapped and neither had a path (vp_daemon_fleet.c
# fleet_fit_discs: now the higher id yields while inside a moving lower-id robot's disc). No obstacle to
# share here: --min-shared 0.
add_test(NAME integration.fleet.regress_fleet_orbit_ratchet
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_fleet.sh $<TARGET_FILE:vp_daemon> $<TARGET_FILE:vp_fake_sensor>
                 $<TARGET_FILE:fleet_check> ${VP_INT_WORK} orbit hosts tests/data/fleet_orbit_r1.json
                 tests/data/fleet_orbit_r2.json
         WORKING_DIRECTORY ${VP_INT_SRC})
set_tests_properties(integration.fleet.regress_fleet_orbit_ratchet PROPERTIES TIMEOUT 120
                     ENVIRONMENT "VP_FLEET_MIN_SHARED=0")
# The soak: ten robots in one namespace (lo), five lanes with two robots head-on in each, for the
# fixed trips of their scenarios (about 30 simulated seconds, at 2x: 16 s): all reached, no overlap,
# every pose received by every other daemon (no loss, nothing left queued), no replan waiting 1 s for
# its path (no backlog), the daemons' VmRSS sampled every 0.5 s flat (lcm_fleet.sh; these two not
# checked under AddressSanitizer).
set(files "")
foreach(i RANGE 1 10)
    list(APPEND files tests/data/fleet_soak_r${i}.json)
endforeach()
add_test(NAME integration.fleet.soak
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_fleet.sh $<TARGET_FILE:vp_daemon> $<TARGET_FILE:vp_fake_sensor>
                 $<TARGET_FILE:fleet_check> ${VP_INT_WORK} soak one ${files}
         WORKING_DIRECTORY ${VP_INT_SRC})
# min-shared 5: the two robots of each lane both pass its one unknown obstacle.
set_tests_properties(integration.fleet.soak PROPERTIES TIMEOUT 180 ENVIRONMENT "VP_FLEET_SPEEDUP=2;VP_FLEET_MIN_SHARED=5")
# Bad and good messages on the fleet channels, the daemon's counters checked exactly.
add_executable(lcm_fleet_hostile lcm_fleet_hostile.c)
target_compile_options(lcm_fleet_hostile PRIVATE ${VP_LIGHT_FLAGS})
target_link_libraries(lcm_fleet_hostile PRIVATE lcm_it vp_lcm_common)
vp_int_url(url)
add_test(NAME integration.fleet.hostile
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_fleet_hostile.sh $<TARGET_FILE:vp_daemon>
                 $<TARGET_FILE:lcm_fleet_hostile> ${VP_INT_WORK} ${url}
         WORKING_DIRECTORY ${VP_INT_SRC})
set_tests_properties(integration.fleet.hostile PROPERTIES TIMEOUT 60)
# The control: the same corridor with the fleet cut; fleet_check must find overlaps and rediscoveries.
vp_int_url(url)
add_test(NAME integration.fleet.isolated_control
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_fleet_isolated.sh $<TARGET_FILE:vp_daemon>
                 $<TARGET_FILE:vp_fake_sensor> $<TARGET_FILE:fleet_check> ${VP_INT_WORK} ${url}
                 tests/data/fleet_corridor_r1.json tests/data/fleet_corridor_r2.json
         WORKING_DIRECTORY ${VP_INT_SRC})
set_tests_properties(integration.fleet.isolated_control PROPERTIES TIMEOUT 60)
# A robot that joins late gets the fleet's obstacles from a snapshot (no rediscovery).
vp_int_url(url)
add_test(NAME integration.fleet.late_join
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_fleet_late.sh $<TARGET_FILE:vp_daemon>
                 $<TARGET_FILE:vp_fake_sensor> $<TARGET_FILE:fleet_check> ${VP_INT_WORK} ${url}
                 tests/data/fleet_corridor_r1.json tests/data/fleet_corridor_r3.json
         WORKING_DIRECTORY ${VP_INT_SRC})
set_tests_properties(integration.fleet.late_join PROPERTIES TIMEOUT 90)
# Every robot's detections, moves and forgets reach every daemon's map (two daemons, exact contents).
add_executable(lcm_fleet_spread lcm_fleet_spread.c)
target_compile_options(lcm_fleet_spread PRIVATE ${VP_LIGHT_FLAGS})
target_link_libraries(lcm_fleet_spread PRIVATE lcm_it vp_lcm_common m)
vp_int_url(url)
add_test(NAME integration.fleet.spread
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_fleet_spread.sh $<TARGET_FILE:vp_daemon>
                 $<TARGET_FILE:lcm_fleet_spread> ${VP_INT_WORK} ${url}
         WORKING_DIRECTORY ${VP_INT_SRC})
set_tests_properties(integration.fleet.spread PROPERTIES TIMEOUT 60)
# Another robot's pose on a map of 841 circles: every pose applied and answered (checked); the daemon's
# update + replan per pose and a full build + plan of the same map printed (docs/lcm-protocol.md).
add_executable(lcm_fleet_cost lcm_fleet_cost.c)
target_compile_options(lcm_fleet_cost PRIVATE ${VP_LIGHT_FLAGS})
target_link_libraries(lcm_fleet_cost PRIVATE lcm_it vp_lcm_common)
vp_int_url(url)
add_test(NAME integration.fleet.pose_cost
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_fleet_cost.sh $<TARGET_FILE:vp_daemon>
                 $<TARGET_FILE:lcm_fleet_cost> ${VP_INT_WORK} ${url} 30
         WORKING_DIRECTORY ${VP_INT_SRC})
set_tests_properties(integration.fleet.pose_cost PROPERTIES TIMEOUT 90)

# vp_daemon's planner options on the command line: a bad value is one line naming the option, exit 2.
foreach(c "path_bad|--path|bogus|--path: shortest, shortcut or roadmap \\(got 'bogus'\\)"
          "path_missing|--path||--path needs a value \\(see --help\\)"
          "clearance_negative|--clearance|-1|--clearance: metres in 0..1e6 \\(got '-1'\\)"
          "clearance_nan|--clearance|nan|--clearance: metres in 0..1e6 \\(got 'nan'\\)"
          "model_bad|--model|disc|--model: cover or circumscribed \\(got 'disc'\\)"
          "model_missing|--model||--model needs a value \\(see --help\\)"
          "tolerance_zero|--tolerance|0|--tolerance: metres in \\(0, 1000\\] \\(got '0'\\)"
          "tolerance_junk|--tolerance|0.1m|--tolerance: metres in \\(0, 1000\\] \\(got '0.1m'\\)")
    string(REPLACE "|" ";" f "${c}")
    list(GET f 0 name)
    list(GET f 1 opt)
    list(GET f 2 val)
    list(GET f 3 msg)
    add_test(NAME integration.daemon_cli.${name}
             COMMAND sh -c "\"$0\" \"$1\" $2 2>&1; echo \"rc=$?\"" $<TARGET_FILE:vp_daemon> ${opt} "${val}")
    set_tests_properties(integration.daemon_cli.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${msg}\nrc=2" TIMEOUT 10)
endforeach()

# ---- issue 11 (h-cover7): walls over LCM ---------------------------------------------------------------
# (1) tests/data/lcm_walls.json: known walls (a flat segment, a capsule,
# a non-convex polygon) and two unknown walls across the route (a flat 6.8 m wall as in issue 11's
# corridor, a capsule behind it). vp_fake_sensor sends the walls as walls (obstacle_t SHAPE_SEGMENT /
# SHAPE_CAPSULE) in the map and in its detections; vp_daemon covers them (cover model); the robot goes
# round both to the goal, with no collision with the true shapes (libccd, walls whole), and its
# trajectory is vp_plan sim's to 1e-6 m (3 replans: the capsule's end disc is a piece of its own, seen
# later and answered as a repeat). Sending the pieces instead (the old sensor) gives another trajectory.
# The LCM run's trajectory is also checked by check_path traj (tests/apps) against the true shapes.
foreach(kind shortcut shortest)
    vp_int_url(url)
    add_test(NAME integration.sim.lcm_walls.power.${kind}
             COMMAND sh -c "sh \"$0\" \"$1\" \"$2\" \"$3\" \"$4\" \"$5\" \"$6\" \"$7\" power \"$8\" 0 3 && \
\"$9\" traj \"$7\" \"$5/$6/lcm.json\" --status reached --diagram power --replans 3 --events no"
                     ${CMAKE_CURRENT_SOURCE_DIR}/lcm_sim.sh $<TARGET_FILE:vp_daemon> $<TARGET_FILE:vp_fake_sensor>
                     $<TARGET_FILE:vp_plan> $<TARGET_FILE:lcm_compare> ${VP_INT_WORK} sim.lcm_walls.power.${kind}
                     tests/data/lcm_walls.json ${url} $<TARGET_FILE:check_path>
             WORKING_DIRECTORY ${VP_INT_SRC})
    set_tests_properties(integration.sim.lcm_walls.power.${kind} PROPERTIES TIMEOUT 90
                         ENVIRONMENT "VP_PLAN_OPTS=--path ${kind}")
endforeach()
# (2) Walls through the daemon: maps and detections of walls planned as the library plans them, a repeat
# answered, a thicker wall with the id in use rejected (regress_wall_thickness_repeat), a bad wall counted.
add_executable(lcm_walls_daemon lcm_walls_daemon.c)
target_compile_options(lcm_walls_daemon PRIVATE ${VP_LIGHT_FLAGS})
target_link_libraries(lcm_walls_daemon PRIVATE lcm_it vp_lcm_common)
vp_int_url(url)
add_test(NAME integration.walls_daemon
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_walls_daemon.sh $<TARGET_FILE:vp_daemon>
                 $<TARGET_FILE:lcm_walls_daemon> ${VP_INT_WORK} ${url}
         WORKING_DIRECTORY ${VP_INT_SRC})
set_tests_properties(integration.walls_daemon PROPERTIES TIMEOUT 60)

# The obstacle model of the daemon's maps (vp_daemon --model, --tolerance; map_t carries none): a scenario
# with its own model field, the daemon given the same, plans what vp_plan sim plans (the trajectories to
# 1e-6 m). regress_daemon_model: before the options the daemon planned every map in the default cover
# model at 0.05 m, so both runs differed from vp_plan sim's (lcm_compare: DIFFERENT).
foreach(c "lcm_walls_tol|--model cover --tolerance 0.15|0|3" "lcm_walls_circumscribed|--model circumscribed|3|1")
    string(REPLACE "|" ";" f "${c}")
    list(GET f 0 map)
    list(GET f 1 dopts)
    list(GET f 2 want)
    list(GET f 3 replans)
    vp_int_url(url)
    add_test(NAME integration.sim.regress_daemon_model.${map}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/lcm_sim.sh $<TARGET_FILE:vp_daemon> $<TARGET_FILE:vp_fake_sensor>
                     $<TARGET_FILE:vp_plan> $<TARGET_FILE:lcm_compare> ${VP_INT_WORK} sim.regress_daemon_model.${map}
                     tests/data/${map}.json power ${url} ${want} ${replans}
             WORKING_DIRECTORY ${VP_INT_SRC})
    set_tests_properties(integration.sim.regress_daemon_model.${map} PROPERTIES TIMEOUT 90
                         ENVIRONMENT "VP_DAEMON_OPTS=${dopts}")
endforeach()
