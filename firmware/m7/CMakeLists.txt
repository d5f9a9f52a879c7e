# mdock_child_m7.elf: the child's vision on a Cortex-M7 (see features_main.cpp), linked
# without exceptions, RTTI or a heap after start-up; the build fails when the image breaks
# any of that (tools/firmware_link_check.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(MDOCK_FIRMWARE_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld)
# -u _printf_float: newlib-nano's printf formats doubles only when asked (start-up error
# messages name the bad value).
set(MDOCK_FIRMWARE_WRAPS -u _printf_float -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc
    -Wl,--wrap=_malloc_r)

# Objects, not an archive: any library linked after them may call into them.
add_library(mdock_m7_board OBJECT startup.cpp runtime.cpp semihosting.cpp)
add_library(mdock_m7_no_exceptions OBJECT no_exceptions.cpp)
target_compile_options(mdock_m7_board PRIVATE ${MDOCK_WARNINGS})

# mdock_firmware(NAME SOURCES... [ROOTS symbol...]): an image for the board, checked after
# linking: no exception or RTTI symbol, and no allocator reachable from the per-frame
# functions ROOTS (their call graph, from the disassembly).
function(mdock_firmware name)
  cmake_parse_arguments(ARG "UNCHECKED;WITH_EXCEPTIONS" "" "SOURCES;ROOTS;LIBS" ${ARGN})
  if(ARG_UNCHECKED)
    add_executable(${name} EXCLUDE_FROM_ALL ${ARG_SOURCES})
  else()
    add_executable(${name} ${ARG_SOURCES})
  endif()
  set_target_properties(${name} PROPERTIES OUTPUT_NAME ${name}.elf SUFFIX "")
  target_link_libraries(${name} PRIVATE mdock_m7_board ${ARG_LIBS})
  if(NOT ARG_WITH_EXCEPTIONS)
    target_link_libraries(${name} PRIVATE mdock_m7_no_exceptions)
  endif()
  target_link_options(${name} PRIVATE -T${MDOCK_FIRMWARE_LINKER_SCRIPT} ${MDOCK_FIRMWARE_WRAPS}
    -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map)
  set_target_properties(${name} PROPERTIES LINK_DEPENDS ${MDOCK_FIRMWARE_LINKER_SCRIPT})
  set(roots "")
  foreach(r ${ARG_ROOTS})
    list(APPEND roots --root "${r}")
  endforeach()
  if(ARG_UNCHECKED)
    return()
  endif()
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/firmware_link_check.py
      --objdump ${CMAKE_OBJDUMP} --nm ${CMAKE_NM} $<TARGET_FILE:${name}> ${roots}
    VERBATIM)
endfunction()

mdock_firmware(mdock_child_m7 SOURCES features_main.cpp replay.cpp frame_file.cpp LIBS mdock::robot mdock::core
  ROOTS "mdock::vision::StreamingDetector::CommitRow" "mdock::vision::StreamingDetector::RowBuffer"
        "mdock::vision::StreamingDetector::EndFrame" "mdock::robot::ChildRobot::Step"
        "mdock::robot::ParseReplayInputs" "mdock::robot::FormatReplayOutputs"
        "mdock::vision::StreamingDetector::BeginFrame" "mdock::control::FeaturesFromDetection")
# nlohmann/json's number formatting (header only, arch-independent), as the host's dump()
# writes numbers: its directory alone, linked in (the host's /usr/include would shadow
# newlib's headers).
find_path(MDOCK_NLOHMANN_DIR nlohmann/detail/conversions/to_chars.hpp PATHS /usr/include
  NO_CMAKE_FIND_ROOT_PATH REQUIRED)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/include)
file(CREATE_LINK ${MDOCK_NLOHMANN_DIR}/nlohmann ${CMAKE_CURRENT_BINARY_DIR}/include/nlohmann
  SYMBOLIC)
target_include_directories(mdock_child_m7 SYSTEM PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/include)

# Two deliberately bad images, built only when asked (make embedded): the link check must
# refuse each (an allocation reachable per frame; exception code).
mdock_firmware(link_check_bad_heap UNCHECKED SOURCES link_check_bad/heap_per_frame.cpp)
mdock_firmware(link_check_bad_throw UNCHECKED WITH_EXCEPTIONS SOURCES link_check_bad/throws.cpp)
set_source_files_properties(link_check_bad/throws.cpp PROPERTIES COMPILE_OPTIONS "-fexceptions")
