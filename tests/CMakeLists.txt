find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE ATB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(atb_tests ${ATB_TEST_SOURCES})
target_link_libraries(atb_tests PRIVATE atbcore GTest::gtest_main)
target_compile_definitions(atb_tests PRIVATE ATB_EXECUTABLE="$<TARGET_FILE:atb>")
add_dependencies(atb_tests atb)
gtest_discover_tests(atb_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
