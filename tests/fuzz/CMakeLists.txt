# libFuzzer targets (PDAMP_FUZZ=ON, clang; scripts/fuzz.sh builds and runs them in build-fuzz/).
# The libraries get -fsanitize=fuzzer-no-link,address,undefined through pdamp_warnings (top-level
# CMakeLists.txt); each target here adds libFuzzer's main. Only the restart target links pdamp_io
# and with it VTK: the deck, table and CSV targets do without.
function(pdamp_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE ${ARG_LINK} pdamp_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  # Every input that once crashed the target runs again (-runs=0: the given inputs only, no fuzzing).
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  if(EXISTS ${regressions})
    add_test(NAME "fuzz replay: ${name}" COMMAND ${name} -runs=0 ${regressions})
    if(ARG_ENVIRONMENT)
      set_tests_properties("fuzz replay: ${name}" PROPERTIES ENVIRONMENT "${ARG_ENVIRONMENT}")
    endif()
  endif()
  add_dependencies(pdamp_fuzz_targets ${name})
endfunction()

add_custom_target(pdamp_fuzz_targets)
pdamp_fuzz_target(fuzz_deck LINK pdamp_deck pdamp_solver)
# As scripts/fuzz.sh runs it: libhdf5's own allocation failures and leaks on damaged files are its own.
pdamp_fuzz_target(fuzz_restart LINK pdamp_io ENVIRONMENT
  "ASAN_OPTIONS=allocator_may_return_null=1:fast_unwind_on_malloc=0;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_restart.supp")
pdamp_fuzz_target(fuzz_measured_csv LINK pdamp_post)
# src/app is compiled into the executable only, so the table reader comes in as a source.
set(app_root ${PROJECT_BINARY_DIR}/include_roots/app)
pdamp_fuzz_target(fuzz_batch_table SOURCES ${PROJECT_SOURCE_DIR}/src/app/batch_table.cpp LINK pdamp_deck pdamp_contact)
target_include_directories(fuzz_batch_table PRIVATE ${app_root})
