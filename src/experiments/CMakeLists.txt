# mdock::experiments - the paper's section 4 experiments as many seeded trials of the
# simulator, run on a thread pool, their table, summary and report.
find_package(Threads REQUIRED)
add_library(mdock_experiments
  experiment_plan.cpp
  trial_table.cpp
  trial_runner.cpp
  experiment_report.cpp
  experiment_outputs.cpp
  team_experiment.cpp
)
add_library(mdock::experiments ALIAS mdock_experiments)
target_link_libraries(mdock_experiments PUBLIC mdock::sim nlohmann_json::nlohmann_json Threads::Threads)
target_compile_options(mdock_experiments PRIVATE ${MDOCK_WARNINGS})
