# A project outside voroplan, configured against an installed tree by tests/install:
#   host (default): find_package(voroplan CONFIG) -> voroplan::voroplan, voroplan::voroplan_host, and
#                   vp_add_library(small ...) for its own capacities (small_config.h), float
#   firmware (a cross toolchain): no imported targets (the installed archives are host code), the
#                   library built from the installed sources with vp_add_library for the target
# VP_EXPECT_VERSION: the version the consumer must see in vp_version.h and in the package version.
cmake_minimum_required(VERSION 3.21)
project(voroplan_consumer LANGUAGES C)

find_package(voroplan ${VP_EXPECT_VERSION} EXACT CONFIG REQUIRED)
if(NOT voroplan_VERSION STREQUAL VP_EXPECT_VERSION)
    message(FATAL_ERROR "find_package found voroplan ${voroplan_VERSION}, expected ${VP_EXPECT_VERSION}")
endif()
if(NOT COMMAND vp_add_library)
    message(FATAL_ERROR "find_package(voroplan) gave no vp_add_library")
endif()

if(CMAKE_CROSSCOMPILING)
    # VP_EXPECT_IMPORTED: the prefix holds a firmware install for this very target (cmake --install
    # build/arm-m4f): its archive is imported too (consumer_fw_imported)
    set(fw_targets consumer_fw)
    if(VP_EXPECT_IMPORTED)
        if(NOT voroplan_HAS_TARGETS OR NOT TARGET voroplan::voroplan)
            message(FATAL_ERROR "the firmware install's voroplan::voroplan was not imported")
        endif()
        list(APPEND fw_targets consumer_fw_imported)
    elseif(voroplan_HAS_TARGETS OR TARGET voroplan::voroplan)
        message(FATAL_ERROR "host archives imported into a cross build")
    endif()
    vp_add_library(vp_fw FLOAT NO_ASSERT)
    foreach(t IN LISTS fw_targets)
        add_executable(${t} consumer.c fw_main.c)
        set_target_properties(${t} PROPERTIES SUFFIX ".elf")
        target_compile_definitions(${t} PRIVATE VP_CONSUMER_NO_STDIO)
        target_link_options(${t} PRIVATE --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections
            -Wl,--no-warn-rwx-segments -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${t}.map)
    endforeach()
    target_link_libraries(consumer_fw PRIVATE vp_fw m)
    if(TARGET consumer_fw_imported)
        target_link_libraries(consumer_fw_imported PRIVATE voroplan::voroplan m)
    endif()
    return()
endif()

if(NOT voroplan_HAS_TARGETS OR NOT TARGET voroplan::voroplan OR NOT TARGET voroplan::voroplan_host)
    message(FATAL_ERROR "find_package(voroplan) gave no voroplan::voroplan / voroplan::voroplan_host")
endif()
foreach(v default host small)
    add_executable(consumer_${v} consumer.c)
    target_compile_definitions(consumer_${v} PRIVATE VP_EXPECT_VERSION=${VP_EXPECT_VERSION})
endforeach()
target_link_libraries(consumer_default PRIVATE voroplan::voroplan)
target_link_libraries(consumer_host PRIVATE voroplan::voroplan_host)
vp_add_library(vp_small FLOAT CONFIG_FILE ${CMAKE_CURRENT_SOURCE_DIR}/small_config.h)
target_link_libraries(consumer_small PRIVATE vp_small)
