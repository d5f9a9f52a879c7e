# fastdds_peer: the Fast DDS side of issue 5's wire cross-check, built from the C++ that
# fastddsgen generates at build time from the same IDL as our Cyclone types.
set(idl_dir ${PROJECT_SOURCE_DIR}/idl)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(idl_types
  builtin_interfaces/msg/Time
  std_msgs/msg/Header
  geometry_msgs/msg/Vector3
  geometry_msgs/msg/Twist
  mdock_msgs/msg/ImageFeatures)
set(idl_files)
foreach(type IN LISTS idl_types)
  list(APPEND idl_files ${idl_dir}/${type}.idl)
endforeach()

set(gen_sources)
foreach(type IN LISTS idl_types)
  get_filename_component(pkg_dir ${type} DIRECTORY)
  get_filename_component(name ${type} NAME)
  # fastddsgen also regenerates every included type next to the one asked for; it runs in a
  # scratch directory of its own and only the asked-for files are kept, so that parallel runs
  # never write the same file. The generated headers include "pkg/msg/Name.h", hence the tree.
  set(scratch ${gen_dir}/scratch/${name})
  set(out ${gen_dir}/${pkg_dir})
  set(files ${name}.h ${name}.cxx ${name}PubSubTypes.h ${name}PubSubTypes.cxx)
  list(TRANSFORM files PREPEND ${scratch}/ OUTPUT_VARIABLE scratch_files)
  list(TRANSFORM files PREPEND ${out}/ OUTPUT_VARIABLE out_files)
  # No -typeros2: our IDL already spells the dds_ modules and the trailing underscores, and
  # -typeros2 would add them a second time (geometry_msgs::msg::dds_::dds_::Twist__).
  add_custom_command(OUTPUT ${out_files}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${scratch}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${scratch}/tmp ${out}
    COMMAND ${FASTDDSGEN} -replace -I ${idl_dir} -t ${scratch}/tmp -d ${scratch} ${idl_dir}/${type}.idl
    COMMAND ${CMAKE_COMMAND} -E copy ${scratch_files} ${out}
    DEPENDS ${idl_files}
    COMMENT "fastddsgen ${type}.idl"
    VERBATIM)
  list(APPEND gen_sources ${out}/${name}.cxx ${out}/${name}PubSubTypes.cxx)
endforeach()

add_executable(fastdds_peer fastdds_peer.cpp ${gen_sources})
target_include_directories(fastdds_peer PRIVATE ${gen_dir})
target_link_libraries(fastdds_peer PRIVATE fastrtps fastcdr)
# Our warnings on our code only, not on the generated code.
set_source_files_properties(fastdds_peer.cpp PROPERTIES COMPILE_OPTIONS "${MDOCK_WARNINGS}")

# Under AddressSanitizer the peer's process starts from tools/sanitizers/fastdds_peer.asan_options
# (a Fast DDS report that no suppressions file can name; the file says which and why).
set(asan_options_file ${PROJECT_SOURCE_DIR}/tools/sanitizers/fastdds_peer.asan_options)
file(STRINGS ${asan_options_file} asan_options REGEX "^[^#]")
list(JOIN asan_options ":" asan_options)
target_sources(fastdds_peer PRIVATE asan_default_options.cpp)
target_compile_definitions(fastdds_peer PRIVATE MDOCK_ASAN_DEFAULT_OPTIONS="${asan_options}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${asan_options_file})
