# A project that takes voroplan in with add_subdirectory (as FetchContent does): it must get the
# library targets and vp_add_library, and none of voroplan's programs or tests.
cmake_minimum_required(VERSION 3.21)
project(voroplan_subdir_consumer LANGUAGES C)
enable_testing()
add_subdirectory(${VOROPLAN_SOURCE_DIR} voroplan)
foreach(v VP_BUILD_APPS VP_BUILD_TESTS VP_INSTALL)
    if(${v})
        message(FATAL_ERROR "${v} is ON in a voroplan that is not the top-level project")
    endif()
endforeach()
add_executable(consumer ${CMAKE_CURRENT_SOURCE_DIR}/../consumer/consumer.c)
target_compile_definitions(consumer PRIVATE VP_EXPECT_VERSION=${VP_EXPECT_VERSION})
target_link_libraries(consumer PRIVATE voroplan::voroplan)
