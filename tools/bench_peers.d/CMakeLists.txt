# tools/bench_peers: voroplan's triangulation against CGAL's (optional dependency libcgal-dev), not in CI.
cmake_minimum_required(VERSION 3.20)
project(voroplan_bench_peers LANGUAGES C CXX)
set(VP_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
set(VP_STRICT_FLAGS -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wmissing-prototypes
    -Wdouble-promotion -Werror -ffp-contract=off)
include(${VP_ROOT}/lib/voroplan.cmake)
find_package(CGAL REQUIRED)
vp_add_library(voroplan_bench100k CONFIG_FILE ${CMAKE_CURRENT_SOURCE_DIR}/bench_config.h)
vp_add_library(voroplan_bench_host CONFIG_FILE ${VP_ROOT}/apps/common/vp_host_config.h)
add_executable(bench_tri bench_tri.cpp)
target_link_libraries(bench_tri PRIVATE voroplan_bench100k CGAL::CGAL)
add_executable(bench_planner bench_planner.c)
target_link_libraries(bench_planner PRIVATE voroplan_bench_host)
