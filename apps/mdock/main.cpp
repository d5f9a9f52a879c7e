// mdock: coordinated docking of a marsupial robot team from embedded vision.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "commands.hpp"
#ifdef MDOCK_HAVE_DDS
#include "mdock/transport/node_runtime.hpp"
#endif
#include "mdock/io/image_source.hpp"

namespace {

std::vector<std::string> CommandNames(CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* c : app.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(c->get_name());
  return names;
}

bool IsCommand(CLI::App& app, const std::string& word) {
  const std::vector<std::string> names = CommandNames(app);
  return std::find(names.begin(), names.end(), word) != names.end();
}

// Levenshtein's distance between two short words.
std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// The command a mistyped word most likely meant: one it begins, or one within two edits.
std::string NearestCommand(CLI::App& app, const std::string& word) {
  std::string best;
  std::size_t best_distance = 3;
  for (const std::string& name : CommandNames(app)) {
    const std::size_t d = name.rfind(word, 0) == 0 ? 0 : EditDistance(word, name);
    if (d < best_distance) {
      best_distance = d;
      best = name;
    }
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
#ifdef MDOCK_HAVE_DDS
  // The processes that run until a signal catch it from the first instruction on: one
  // sent while they load their configuration must not be lost.
  if (argc > 1 && (std::strcmp(argv[1], "world") == 0 || std::strcmp(argv[1], "child") == 0 ||
                   std::strcmp(argv[1], "mother") == 0)) {
    mdock::transport::InstallStopSignals();
  }
#endif
  mdock::io::ConfigureOpenCvDecoding();
  CLI::App app{"mdock: coordinated docking of a marsupial robot team from embedded vision"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mdock " MDOCK_VERSION);
  // Every option's default in --help ("[1]"), inherited by the subcommands made below.
  app.option_defaults()->always_capture_default();
  int exit_code = 0;
  mdock::app::AddFeaturesCommand(app, exit_code);
  mdock::app::AddPrecisionCommand(app, exit_code);
  mdock::app::AddSynthCommand(app, exit_code);
  mdock::app::AddAccuracyCommand(app, exit_code);
  mdock::app::AddCalibrateCommand(app, exit_code);
  mdock::app::AddSimulateCommand(app, exit_code);
  mdock::app::AddTeamCommand(app, exit_code);
  mdock::app::AddExperimentCommand(app, exit_code);
  mdock::app::AddConfigCommand(app, exit_code);
#ifdef MDOCK_HAVE_DDS
  mdock::app::AddWorldCommand(app, exit_code);
  mdock::app::AddChildCommand(app, exit_code);
  mdock::app::AddMotherCommand(app, exit_code);
  mdock::app::AddTopicsCommand(app, exit_code);
  mdock::app::AddRequestCommand(app, exit_code);
#endif
  // A command that is not one: named, with the nearest that is (CLI11 says only that a
  // subcommand is required).
  if (argc > 1 && argv[1][0] != '-' && !IsCommand(app, argv[1])) {
    const std::string suggestion = NearestCommand(app, argv[1]);
    std::fprintf(stderr, "mdock: unknown command '%s'%s (see mdock --help)\n", argv[1],
                 suggestion.empty() ? "" : (" (did you mean '" + suggestion + "'?)").c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, and the exit code of every other bad input.
    std::fprintf(stderr, "mdock: %s (see mdock --help)\n", e.what());
    return 2;
  }
  return exit_code;
}
