# mdock::world_node - the simulated world as its own DDS process: sim::DockingWorld with its
# camera, odometry and platform on the robots' topics.
add_library(mdock_world_node world_node.cpp team_world_node.cpp)
add_library(mdock::world_node ALIAS mdock_world_node)
target_link_libraries(mdock_world_node PUBLIC mdock::sim mdock::transport nlohmann_json::nlohmann_json)
target_compile_options(mdock_world_node PRIVATE ${MDOCK_WARNINGS})
