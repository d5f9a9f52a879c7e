# tools/plot_experiment.py on small inputs of every experiment type.
add_test(NAME experiments.plot_experiment
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plot_experiment_test.sh ${PROJECT_SOURCE_DIR})
