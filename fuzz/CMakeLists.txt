# libFuzzer targets for the input readers (docs/fuzzing.md). Configured instead of the program
# by -DATB_FUZZ=ON with clang++, in a build folder of its own (build-fuzz): the readers' sources
# are compiled again here with the fuzzer's coverage and AddressSanitizer +
# UndefinedBehaviorSanitizer, which abort on the first fault.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ATB_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(ATB_SANITIZERS address,undefined)
set(ATB_FUZZ_FLAGS -fsanitize=fuzzer-no-link,${ATB_SANITIZERS} -fno-sanitize-recover=all
    -fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer_ignorelist.txt
    -fno-omit-frame-pointer -g)

# Only what the loaders, the deck reader and converter, and the writers the targets check need:
# not the simulation.
file(GLOB ATB_FUZZ_LIB_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/lib/io/*.cpp
  ${PROJECT_SOURCE_DIR}/lib/deck/*.cpp
  ${PROJECT_SOURCE_DIR}/lib/model/*.cpp)
# The output-size limits the experiment loader checks (sim/run_budget.h).
list(APPEND ATB_FUZZ_LIB_SOURCES ${PROJECT_SOURCE_DIR}/lib/body/posture.cpp
  ${PROJECT_SOURCE_DIR}/lib/sim/run_budget.cpp)
# The reference tables an experiment's `references:` names, read at load time (io/reference_loader.h).
list(APPEND ATB_FUZZ_LIB_SOURCES ${PROJECT_SOURCE_DIR}/lib/compare/reference_table.cpp
  ${PROJECT_SOURCE_DIR}/lib/compare/column_pairing.cpp ${PROJECT_SOURCE_DIR}/lib/compare/column_unit.cpp)
# The study and fit files' keys, which the input-kind detection reads (io/input_kind.h).
list(APPEND ATB_FUZZ_LIB_SOURCES ${PROJECT_SOURCE_DIR}/lib/study/study_keys.cpp
  ${PROJECT_SOURCE_DIR}/lib/study/design_keys.cpp ${PROJECT_SOURCE_DIR}/lib/fit/fit_keys.cpp)
add_library(atbinput_fuzz STATIC ${ATB_FUZZ_LIB_SOURCES})
target_include_directories(atbinput_fuzz PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(atbinput_fuzz PUBLIC SimTKsimbody yaml-cpp)
# Debian's Simbody was built without NDEBUG (see the top-level CMakeLists.txt).
target_compile_options(atbinput_fuzz PUBLIC -UNDEBUG ${ATB_FUZZ_FLAGS})

foreach(target experiment_loader set_override deck_reader)
  add_executable(${target}_fuzzer ${target}_fuzzer.cpp)
  target_link_libraries(${target}_fuzzer PRIVATE atbinput_fuzz)
  target_compile_definitions(${target}_fuzzer PRIVATE ATB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer,${ATB_SANITIZERS})
endforeach()
