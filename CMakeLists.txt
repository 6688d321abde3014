cmake_minimum_required(VERSION 3.16)
project(sixdof LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SIXDOF_TESTS "Build the GoogleTest suite" ON)
option(SIXDOF_FUZZ "Build the libFuzzer target (clang only)" OFF)
option(SIXDOF_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

# fast_float is header-only (Debian: libfast-float-dev, /usr/include/fast_float).
find_path(FAST_FLOAT_INCLUDE_DIR fast_float/fast_float.h REQUIRED)

if(SIXDOF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The reader: portable C++, no Emscripten, no I/O beyond bytes.
set(SIXDOF_CORE_SOURCES
  cpp/src/capture.cpp
  cpp/src/errors.cpp
  cpp/src/numbers.cpp
  cpp/src/text.cpp
  cpp/src/reader.cpp
  cpp/src/reader/build.cpp
  cpp/src/reader/diagnostics.cpp
  cpp/src/reader/keys.cpp
  cpp/src/reader/layout.cpp
  cpp/src/reader/lines.cpp
  cpp/src/reader/rows.cpp
  cpp/src/c3d/c3d.cpp
  cpp/src/c3d/frames.cpp
  cpp/src/c3d/parameters.cpp
  cpp/src/c3d/plates.cpp
)
function(sixdof_core_library name)
  add_library(${name} STATIC ${SIXDOF_CORE_SOURCES})
  target_include_directories(${name} PUBLIC cpp/include PRIVATE cpp/src ${FAST_FLOAT_INCLUDE_DIR})
  if(NOT MSVC)
    target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
  endif()
endfunction()
sixdof_core_library(sixdof_core)

# The analysis (cpp/include/sixdof/analysis.h): rotations, angles, kinematics, SPEC strings.
# Eigen is header-only; SIXDOF_EIGEN_INCLUDE_DIR points the wasm build at it (build-wasm.sh).
set(SIXDOF_ANALYSIS_SOURCES
  cpp/src/analysis/rotation.cpp
  cpp/src/analysis/euler.cpp
  cpp/src/analysis/kinematics.cpp
  cpp/src/analysis/angular_velocity.cpp
  cpp/src/analysis/series.cpp
  cpp/src/analysis/spec.cpp
  cpp/src/analysis/spec_kinds.cpp
  cpp/src/analysis/spec_parse.cpp
  cpp/src/analysis/segments.cpp
  cpp/src/analysis/marker_segments.cpp
  cpp/src/analysis/lower_body.cpp
  cpp/src/analysis/spec_filled.cpp
  cpp/src/analysis/events.cpp
  cpp/src/analysis/cycles.cpp
  cpp/src/analysis/crossings.cpp
  cpp/src/analysis/gait_markers.cpp
  cpp/src/analysis/marker_events.cpp
  cpp/src/analysis/plates.cpp
  cpp/src/analysis/spec_plates.cpp
  cpp/src/analysis/emg.cpp
  cpp/src/analysis/spec_emg.cpp
)
if(SIXDOF_EIGEN_INCLUDE_DIR)
  add_library(sixdof_eigen INTERFACE)
  target_include_directories(sixdof_eigen SYSTEM INTERFACE ${SIXDOF_EIGEN_INCLUDE_DIR})
else()
  find_package(Eigen3 REQUIRED NO_MODULE)
  add_library(sixdof_eigen INTERFACE)
  target_link_libraries(sixdof_eigen INTERFACE Eigen3::Eigen)
endif()
add_library(sixdof_analysis STATIC ${SIXDOF_ANALYSIS_SOURCES})
target_include_directories(sixdof_analysis PUBLIC cpp/include PRIVATE cpp/src/analysis)
target_link_libraries(sixdof_analysis PRIVATE sixdof_eigen)
# In the wasm build each module links its own core (SIMD or scalar): not this one.
if(NOT EMSCRIPTEN)
  target_link_libraries(sixdof_analysis PUBLIC sixdof_core)
endif()
if(NOT MSVC)
  target_compile_options(sixdof_analysis PRIVATE -Wall -Wextra -Wpedantic)
endif()

if(EMSCRIPTEN)
  # The wasm module, twice: with SIMD128 (Emscripten's SSE2 headers turn the reader's SSE2 field
  # parse, cpp/src/numbers.h, into wasm SIMD: about 1.25x the scalar reader), and without, for
  # browsers before wasm SIMD (Safari before 16.4). web/lib/loader.js picks one. The one Embind
  # bindings file; the output goes next to the JS API that loads it.
  sixdof_core_library(sixdof_core_scalar)
  # The analysis twice too: with SIMD128 its two-frame code (cpp/src/analysis/pairs.h) is wasm SIMD.
  add_library(sixdof_analysis_scalar STATIC ${SIXDOF_ANALYSIS_SOURCES})
  target_include_directories(sixdof_analysis_scalar PUBLIC cpp/include PRIVATE cpp/src/analysis)
  target_link_libraries(sixdof_analysis_scalar PRIVATE sixdof_eigen)
  target_compile_options(sixdof_analysis PRIVATE -msimd128)
  function(sixdof_wasm_module target output core analysis)
    add_executable(${target} cpp/wasm/bindings.cpp cpp/wasm/convert.cpp cpp/wasm/js_analysis.cpp cpp/wasm/js_events.cpp cpp/wasm/js_plates.cpp cpp/wasm/js_segments.cpp cpp/wasm/js_emg.cpp)
    target_link_libraries(${target} PRIVATE ${core} ${analysis})
    set_target_properties(${target} PROPERTIES
      OUTPUT_NAME ${output}
      SUFFIX ".mjs"
      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_SOURCE_DIR}/web/lib/wasm)
    target_link_options(${target} PRIVATE
      --bind -O3
      -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createSixdofModule
      -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=4GB
      # No "node": Emscripten 3.1.6's Node path uses __dirname and require() (absent in an ES
      # module) and installs process-wide uncaughtException/unhandledRejection handlers.
      # web/lib/loader.js compiles the .wasm itself (fetch, or the file in Node) and hands the
      # WebAssembly.Module to instantiateWasm, in the page and in each Worker.
      -sENVIRONMENT=web,worker
      -sINCOMING_MODULE_JS_API=instantiateWasm,wasmBinary,locateFile
      -sFILESYSTEM=0 -sDYNAMIC_EXECUTION=0)
    target_compile_options(${target} PRIVATE -O3 ${ARGN})
    target_compile_options(${core} PRIVATE -O3 ${ARGN})
  endfunction()
  sixdof_wasm_module(sixdof_wasm sixdof sixdof_core sixdof_analysis -msimd128 -msse2)
  sixdof_wasm_module(sixdof_wasm_scalar sixdof-scalar sixdof_core_scalar sixdof_analysis_scalar)
  return()
endif()

# The command-line tool.
add_executable(sixdof cpp/cli/main.cpp cpp/cli/bench.cpp cpp/cli/derive.cpp cpp/cli/events.cpp cpp/cli/contacts.cpp cpp/cli/cycles.cpp cpp/cli/read_file.cpp cpp/cli/report.cpp
  cpp/cli/synth.cpp cpp/cli/strtod_baseline.cpp)
target_link_libraries(sixdof PRIVATE sixdof_core sixdof_analysis)
target_include_directories(sixdof PRIVATE cpp/cli)
set_target_properties(sixdof PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(SIXDOF_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(nlohmann_json REQUIRED)  # reads the fixtures' expected.json
  add_executable(sixdof_tests
    tests/cpp/numbers_test.cpp
    tests/cpp/reader_header_test.cpp
    tests/cpp/reader_6d_test.cpp
    tests/cpp/reader_3d_test.cpp
    tests/cpp/reader_kinds_test.cpp
    tests/cpp/reader_chunks_test.cpp
    tests/cpp/reader_malformed_test.cpp
    tests/cpp/reader_measurement_test.cpp
    tests/cpp/samples_test.cpp
    tests/cpp/report_test.cpp
    tests/cpp/analysis_rotation_test.cpp
    tests/cpp/analysis_euler_test.cpp
    tests/cpp/analysis_convention_test.cpp
    tests/cpp/analysis_kinematics_test.cpp
    tests/cpp/analysis_spec_test.cpp
    tests/cpp/analysis_spec_structure_test.cpp
    tests/cpp/analysis_uses_test.cpp
    tests/cpp/analysis_filled_test.cpp
    tests/cpp/analysis_events_test.cpp
    tests/cpp/analysis_joints_test.cpp
    tests/cpp/analysis_marker_events_test.cpp
    tests/cpp/analysis_plates_test.cpp
    tests/cpp/c3d_samples_test.cpp
    tests/cpp/c3d_fixtures_test.cpp
    tests/cpp/c3d_malformed_test.cpp
    tests/cpp/analysis_emg_test.cpp
  )
  target_link_libraries(sixdof_tests PRIVATE sixdof_core sixdof_analysis GTest::gtest GTest::gtest_main
    nlohmann_json::nlohmann_json Eigen3::Eigen)
  target_include_directories(sixdof_tests PRIVATE cpp/cli cpp/src tests/cpp)
  target_sources(sixdof_tests PRIVATE cpp/cli/report.cpp cpp/cli/synth.cpp)
  # The tests' own code is the harness, not what is checked or measured: at -O1 a test file
  # compiles in about 70 % of -O3's time, and the libraries keep the build type's flags.
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(sixdof_tests PRIVATE -O1)
  endif()
  target_compile_definitions(sixdof_tests PRIVATE
    SIXDOF_SAMPLES_DIR="${CMAKE_SOURCE_DIR}/tests/data/samples"
    SIXDOF_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
  include(GoogleTest)
  gtest_discover_tests(sixdof_tests DISCOVERY_TIMEOUT 60)
  # The malformed corpus through the CLI (exit code 2, the sentence on stderr).
  find_program(NODE_EXECUTABLE node)
  if(NODE_EXECUTABLE)
    add_test(NAME cli_malformed_corpus
      COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/cli/malformed.mjs $<TARGET_FILE:sixdof>)
    add_test(NAME cli_derive
      COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/cli/derive.mjs $<TARGET_FILE:sixdof>)
    add_test(NAME cli_events
      COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/cli/events.mjs $<TARGET_FILE:sixdof>)
    add_test(NAME cli_c3d
      COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/cli/c3d.mjs $<TARGET_FILE:sixdof>)
    add_test(NAME cli_emg
      COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/cli/emg.mjs $<TARGET_FILE:sixdof>)
    add_test(NAME cli_cycles
      COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/cli/cycles.mjs $<TARGET_FILE:sixdof>)
    add_test(NAME cli_contacts
      COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/cli/contacts.mjs $<TARGET_FILE:sixdof>)
  endif()
endif()

if(SIXDOF_FUZZ)
  add_executable(sixdof_fuzz tests/fuzz/reader_fuzz.cpp)
  target_link_libraries(sixdof_fuzz PRIVATE sixdof_core)
  target_compile_options(sixdof_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_options(sixdof_core PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_link_options(sixdof_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  add_executable(sixdof_c3d_fuzz tests/fuzz/c3d_fuzz.cpp)
  target_link_libraries(sixdof_c3d_fuzz PRIVATE sixdof_core)
  target_compile_options(sixdof_c3d_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(sixdof_c3d_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  add_executable(sixdof_analysis_fuzz tests/fuzz/analysis_fuzz.cpp)
  target_link_libraries(sixdof_analysis_fuzz PRIVATE sixdof_analysis)
  target_compile_options(sixdof_analysis_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_options(sixdof_analysis PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_link_options(sixdof_analysis_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
