// The subcommands of the mdock tool; each registers its options and its run callback.
#pragma once

#include <CLI/CLI.hpp>

namespace mdock::app {

void AddFeaturesCommand(CLI::App& app, int& exit_code);
void AddPrecisionCommand(CLI::App& app, int& exit_code);
void AddSynthCommand(CLI::App& app, int& exit_code);
void AddAccuracyCommand(CLI::App& app, int& exit_code);
void AddCalibrateCommand(CLI::App& app, int& exit_code);
// `calibrate colours`, under the calibrate command; returns it.
CLI::App* AddCalibrateColoursCommand(CLI::App& calibrate, int& exit_code);
void AddSimulateCommand(CLI::App& app, int& exit_code);
void AddTeamCommand(CLI::App& app, int& exit_code);
void AddExperimentCommand(CLI::App& app, int& exit_code);
void AddConfigCommand(CLI::App& app, int& exit_code);
#ifdef MDOCK_HAVE_DDS
// The three processes over DDS.
void AddWorldCommand(CLI::App& app, int& exit_code);
void AddChildCommand(CLI::App& app, int& exit_code);
void AddMotherCommand(CLI::App& app, int& exit_code);
void AddTopicsCommand(CLI::App& app, int& exit_code);
void AddRequestCommand(CLI::App& app, int& exit_code);
#endif

}  // namespace mdock::app
