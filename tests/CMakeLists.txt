find_package(GTest REQUIRED)
find_package(PNG REQUIRED)  # the drawing tests look at the pictures (tests/support/png_image.h)
include(GoogleTest)

file(GLOB_RECURSE ATB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(atb_tests ${ATB_TEST_SOURCES})
target_include_directories(atb_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(atb_tests PRIVATE atbcore GTest::gtest_main PNG::PNG)
# The checkout's and the atb executable's paths (and mpirun's, for tests/study_mpi_test.cpp), in a
# generated header rather than on every compile line, so that the other test objects do not
# depend on where the checkout is.
string(CONCAT ATB_TEST_PATHS
  "#pragma once\n"
  "#define ATB_SOURCE_DIR \"${PROJECT_SOURCE_DIR}\"\n"
  "#define ATB_EXECUTABLE \"$<TARGET_FILE:atb>\"\n"
  "#define ATB_MPIEXEC \"${MPIEXEC_EXECUTABLE}\"\n")
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/atb_test_paths.h CONTENT "${ATB_TEST_PATHS}")
target_include_directories(atb_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(atb_tests atb)
gtest_discover_tests(atb_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
