# The journal (vp_journal.c) is its own library: the daemon and its CMocka test
# (tests/integration/test_vp_journal.c) link it.
add_library(vp_journal STATIC vp_journal.c)
target_include_directories(vp_journal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(vp_journal PRIVATE ${VP_APP_FLAGS})

add_executable(vp_daemon vp_daemon.c vp_daemon_journal.c vp_daemon_fleet.c)
target_compile_options(vp_daemon PRIVATE ${VP_APP_FLAGS})
target_link_libraries(vp_daemon PRIVATE vp_lcm_common vp_journal)
if(VP_INSTALL)
    install(TARGETS vp_daemon RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
# the systemd unit, when there is one (Debian: /usr/lib/systemd/system)
if(VP_INSTALL AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/vp_daemon.service)
    install(FILES vp_daemon.service DESTINATION lib/systemd/system)
endif()
