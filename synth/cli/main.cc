// ftcsynth: the command-line front end. Parses arguments and calls the libraries; all work
// happens in synth/. Exit status: 0 success, 1 synthesis failed its goals or stability,
// 2 bad input (file, value or command line).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <string>

#include "synth/cli/lti_command.h"
#include "synth/io/input_error.h"

#ifndef FTC_VERSION
#define FTC_VERSION "0.0.0"
#endif

namespace {
constexpr int kExitBadInput = 2;
}

int main(int argc, char** argv) {
  CLI::App app{"ftcsynth: structured H-infinity synthesis of fault-tolerant multicopter control"};
  app.set_version_flag("--version", std::string("ftcsynth ") + FTC_VERSION);
  app.require_subcommand(0, 1);

  std::string system_path;
  bool json = false;
  CLI::App* lti = app.add_subcommand("lti", "Analyse a linear system: poles, H-infinity norm, margins");
  lti->add_option("--system", system_path, "YAML or JSON file with A, B, C, D (lists of rows)")
      ->required();
  lti->add_flag("--json", json, "Print one JSON object instead of text");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "ftcsynth: error: %s (see --help)\n", e.what());
    return kExitBadInput;
  }

  try {
    if (lti->parsed()) {
      std::fputs(ftc::cli::RunLtiCommand(system_path, json).c_str(), stdout);
      return 0;
    }
    std::fputs(app.help().c_str(), stdout);
    return 0;
  } catch (const ftc::io::InputError& e) {
    std::fprintf(stderr, "ftcsynth: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ftcsynth: internal error: %s\n", e.what());
    return 3;
  }
}
