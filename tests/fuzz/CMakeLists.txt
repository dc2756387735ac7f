# libFuzzer harnesses of voroplan (docs/fuzzing.md). A standalone project: tools/fuzz configures it
# in build/fuzz with CC=clang; it is not part of the main tree's build.
#
#   scenario_{small,host}_{d,f}  scenario bytes -> apps/common/vp_scenario.c -> build + plan, both modes
#   api_{d,f}                    the library API as an operation sequence, with an independent checker
#   lcm                          LCM bytes -> decode -> validation -> conversion (apps/common/vp_lcm_convert.c)
#   gen_lcm_seeds                writes the LCM seed corpus and tests/fuzz/lcm.dict (not a fuzzer)
cmake_minimum_required(VERSION 3.20)
project(voroplan_fuzz LANGUAGES C)

if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "tests/fuzz needs clang (libFuzzer): configure with CC=clang (tools/fuzz does)")
endif()

get_filename_component(VP_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

# lib/'s strict flags, as the main tree sets them (lib/voroplan.cmake reads VP_STRICT_FLAGS).
set(VP_STRICT_FLAGS -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wmissing-prototypes
    -Wdouble-promotion -Werror -ffp-contract=off)
set(FZ_FLAGS -std=c99 -Wall -Wextra -Werror -ffp-contract=off)

# Everything (library, parser, converter, harness) is instrumented for coverage and sanitized; any
# UBSan report aborts (a finding). Only the harness executables link libFuzzer's main.
add_compile_options(-g -O2 -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=all)
add_link_options(-fsanitize=address,undefined)

include(${VP_ROOT}/lib/voroplan.cmake)

find_package(PkgConfig REQUIRED)
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)

set(FZ_SMALL_CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_config.h)
set(FZ_HOST_CONFIG ${VP_ROOT}/apps/common/vp_host_config.h)

# the library variants: capacities x number type
vp_add_library(fz_vp_small_d CONFIG_FILE ${FZ_SMALL_CONFIG})
vp_add_library(fz_vp_small_f FLOAT CONFIG_FILE ${FZ_SMALL_CONFIG})
vp_add_library(fz_vp_host_d CONFIG_FILE ${FZ_HOST_CONFIG})
vp_add_library(fz_vp_host_f FLOAT CONFIG_FILE ${FZ_HOST_CONFIG})

# The library without libFuzzer's comparison tracing (-fsanitize-coverage=trace-cmp, part of
# -fsanitize=fuzzer-no-link): its integer comparisons are loop bounds, indices and grid coordinates
# computed from the decoded doubles, never input bytes, so the values they record cannot be spliced
# into an input; the callbacks (one per compare, e.g. per iteration of the loops that clear the
# capacity-sized arrays in vp_planner_init / vp_tri_init) took about a third of the API harness's time.
# Edge coverage (inline 8-bit counters) stays. FZ_LIB_TRACE_CMP=ON restores it (to compare).
option(FZ_LIB_TRACE_CMP "trace comparisons in the library too" OFF)
if(NOT FZ_LIB_TRACE_CMP)
    foreach(v small_d small_f host_d host_f)
        target_compile_options(fz_vp_${v} PRIVATE -fno-sanitize-coverage=trace-cmp)
    endforeach()
endif()

# the harness's own geometry (tests/apps/check_util.c and fuzz_check.c: nothing from lib/)
add_library(fz_check STATIC ${VP_ROOT}/tests/apps/check_util.c fuzz_check.c)
target_include_directories(fz_check PUBLIC ${VP_ROOT}/tests/apps ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(fz_check PRIVATE ${FZ_FLAGS})
target_link_libraries(fz_check PUBLIC PkgConfig::CJSON m)

foreach(v small_d small_f host_d host_f)
    # the scenario parser, compiled against this library variant (its capacity check and vp_real)
    add_library(fz_scn_${v} STATIC ${VP_ROOT}/apps/common/vp_scenario.c ${VP_ROOT}/apps/common/vp_json_out.c)
    target_include_directories(fz_scn_${v} PUBLIC ${VP_ROOT}/apps/common)
    target_compile_options(fz_scn_${v} PRIVATE ${FZ_FLAGS})
    target_link_libraries(fz_scn_${v} PUBLIC fz_vp_${v} PkgConfig::CJSON m)

    add_executable(scenario_${v} fuzz_scenario.c)
    target_compile_options(scenario_${v} PRIVATE ${FZ_FLAGS})
    target_link_options(scenario_${v} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(scenario_${v} PRIVATE fz_scn_${v} fz_check)
endforeach()

foreach(v small_d small_f)
    string(REPLACE "small_" "" suffix ${v})
    add_executable(api_${suffix} fuzz_api.c)
    target_compile_options(api_${suffix} PRIVATE ${FZ_FLAGS})
    target_link_options(api_${suffix} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(api_${suffix} PRIVATE fz_vp_${v} fz_check)
endforeach()

# LCM: the generated types (lcmtypes/CMakeLists.txt, into this build tree) and the converter, against
# the host capacities as in the daemon (apps/CMakeLists.txt)
add_subdirectory(${VP_ROOT}/lcmtypes ${CMAKE_BINARY_DIR}/lcmtypes)
add_library(fz_lcm_convert STATIC ${VP_ROOT}/apps/common/vp_lcm_convert.c)
target_include_directories(fz_lcm_convert PUBLIC ${VP_ROOT}/apps/common)
target_compile_options(fz_lcm_convert PRIVATE ${FZ_FLAGS})
target_link_libraries(fz_lcm_convert PUBLIC fz_vp_host_d voroplan_lcmtypes PkgConfig::LCM m)

add_executable(lcm fuzz_lcm.c)
target_compile_options(lcm PRIVATE ${FZ_FLAGS})
target_link_options(lcm PRIVATE -fsanitize=fuzzer)
target_link_libraries(lcm PRIVATE fz_lcm_convert)

add_executable(gen_lcm_seeds gen_lcm_seeds.c)
target_compile_options(gen_lcm_seeds PRIVATE ${FZ_FLAGS})
target_link_libraries(gen_lcm_seeds PRIVATE voroplan_lcmtypes)
