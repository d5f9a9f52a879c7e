# Fuzz targets (libFuzzer). Each <name>_fuzz.cpp defines LLVMFuzzerTestOneInput; corpus/<name>/
# holds its seeds and every finding, kept as a regression input.
#  - The fuzz preset (clang, ASan + UBSan, MDOCK_BUILD_FUZZ): fuzz_<name>, run by
#    `make fuzz SECONDS=N` (tools/fuzz.sh).
#  - Every build with tests: fuzz_<name>_replay runs the target on its corpus, without
#    libFuzzer, as a test (fuzz.<name>.replay): a finding fixed stays fixed.
if(MDOCK_BUILD_FUZZ)
  add_custom_target(fuzz_targets)
endif()

# NO_TRACE_CMP: without libFuzzer's comparison tracing (a target whose work is per-pixel
# loops, where it costs more than it finds; src/CMakeLists.txt drops it for the core too).
function(mdock_add_fuzz name)
  cmake_parse_arguments(ARG "NO_TRACE_CMP" "" "LIBS" ${ARGN})
  if(MDOCK_BUILD_FUZZ)
    add_executable(fuzz_${name} ${name}_fuzz.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS})
    if(ARG_NO_TRACE_CMP)
      target_compile_options(fuzz_${name} PRIVATE -fno-sanitize-coverage=trace-cmp)
    endif()
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_targets fuzz_${name})
  endif()
  if(MDOCK_BUILD_TESTS)
    add_executable(fuzz_${name}_replay ${name}_fuzz.cpp replay_main.cpp)
    target_link_libraries(fuzz_${name}_replay PRIVATE ${ARG_LIBS})
    add_test(NAME fuzz.${name}.replay
      COMMAND fuzz_${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
endfunction()

mdock_add_fuzz(detector NO_TRACE_CMP LIBS mdock::core)
if(TARGET mdock_config AND TARGET mdock_sim)
  mdock_add_fuzz(config LIBS mdock::config mdock::sim)
endif()
if(TARGET mdock_io)
  mdock_add_fuzz(image LIBS mdock::io)
endif()
if(TARGET mdock_transport)
  mdock_add_fuzz(conversions LIBS mdock::transport)
  mdock_add_fuzz(dds_messages LIBS mdock::transport mdock::config)
endif()
