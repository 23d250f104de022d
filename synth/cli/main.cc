// ftcsynth: the command-line front end. Parses arguments and calls the libraries; all work
// happens in synth/. Exit status (synth/io/exit_codes.h): 0 success, 1 synthesis failed its
// goals or stability or a numerical method failed on the user's model, 2 bad input (file, value
// or command line), 3 an internal error.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>

#include "ftc_version.h"
#include "synth/cli/evaluate_command.h"
#include "synth/cli/lti_command.h"
#include "synth/cli/sof_command.h"
#include "synth/cli/synthesize_command.h"
#include "synth/io/exit_codes.h"
#include "synth/io/input_error.h"

using ftc::io::kExitBadInput;
using ftc::io::kExitFailed;
using ftc::io::kExitSuccess;

int main(int argc, char** argv) {
  CLI::App app{"ftcsynth: structured H-infinity synthesis of fault-tolerant multicopter control"};
  app.set_version_flag("--version", std::string("ftcsynth ") + FTC_VERSION);
  app.require_subcommand(0, 1);

  ftc::cli::SynthesizeOptions synth;
  app.add_option("--config", synth.config_path,
                 "Design configuration to synthesise, e.g. models/hexa.yaml");
  app.add_flag("--quiet", synth.quiet, "No progress on stderr");
  app.add_option("--starts", synth.random_starts, "Random starts per loop (default 3)");
  app.add_option("--seed", synth.seed, "Seed of the random starts (default 1)");
  app.add_option("--lexicographic-stages", synth.lexicographic_stages,
                 "Stages after the min-max one that drive the other goals down with the worst "
                 "held (default: the configuration's, 4; 0: off)")
      ->check(CLI::Range(0, 20));
  app.add_option("--threads", synth.threads, "Threads (default: all cores)");
  app.add_option("--solver", synth.solver, "Inner solver: slsqp (default) or ipopt");
  app.add_option("--max-evaluations", synth.max_evaluations,
                 "Inner solver evaluation budget per refinement round (default 400)");
  app.add_option("--gains-out", synth.gains_out, "Write the tuned gains (YAML) there");
  app.add_option("--output-dir", synth.output_dir,
                 "Write the header and report into this folder instead of the config's paths");
  app.add_option("--report", synth.report_dir,
                 "Write plots (PNG and SVG) of the synthesised design into this folder");
  app.add_flag("--skip-flights", synth.skip_flights,
               "Write the header without flying the verification fault set first");
  bool synth_json = false;
  app.add_flag("--json", synth_json, "Print one JSON object instead of tables");

  std::string system_path;
  bool json = false;
  CLI::App* lti =
      app.add_subcommand("lti", "Analyse a linear system: poles, H-infinity norm, margins");
  lti->add_option("--system", system_path, "YAML or JSON file with A, B, C, D (lists of rows)")
      ->required();
  lti->add_flag("--json", json, "Print one JSON object instead of text");

  std::string config_path, gains_path;
  CLI::App* evaluate = app.add_subcommand(
      "evaluate", "Score gains against a design configuration (the paper's Tables 2 and 3)");
  evaluate->add_option("--config", config_path, "Design configuration, e.g. models/hexa.yaml")
      ->required();
  evaluate->add_option("--gains", gains_path, "Gains file, e.g. models/paper_gains.yaml")
      ->required();
  evaluate->add_flag("--json", json, "Print one JSON object instead of text");
  std::string evaluate_report;
  evaluate->add_option("--report", evaluate_report,
                       "Write plots (PNG and SVG) of the evaluated gains into this folder");

  ftc::cli::SofCommandOptions sof;
  CLI::App* sof_cmd = app.add_subcommand(
      "sof", "Static-output-feedback (or order-K) H-infinity synthesis on LFT plants (COMPleib)");
  sof_cmd->add_option("--plants", sof.plants_path, "Plants JSON file, e.g. compleib/plants.json")
      ->required();
  sof_cmd->add_option("--plant", sof.plant, "Only the plant of this name");
  sof_cmd->add_option("--order", sof.order, "Controller order (default 0: static)");
  sof_cmd->add_flag("--json", sof.json, "Print one JSON list instead of a table");
  sof_cmd->add_option(
      "--starts", sof.random_starts,
      "Random starts besides K = 0 (default 4; on the sparse path 1 above 600 states)");
  sof_cmd->add_option("--seed", sof.seed, "Seed of the random starts (default 1)");
  sof_cmd->add_option("--threads", sof.threads, "Threads (default: all cores)");
  sof_cmd->add_option(
      "--solver", sof.solver,
      "Inner solver of the dense rounds and the sparse epigraph step: slsqp (default) or ipopt");
  sof_cmd->add_option("--reference", sof.reference_path,
                      "Reference results (e.g. bench/compleib/data/hifoo_reference.txt): print "
                      "a table of ours against them");
  sof_cmd->add_option("--path", sof.path,
                      "auto (default: the sparse solver for plants in triplet form), dense or "
                      "sparse");
  CLI::Option* sof_time_limit = sof_cmd->add_option(
      "--time-limit", sof.time_limit,
      "Sparse path: wall seconds per plant after which the search stops and keeps its best "
      "stable K (default 480; 0: no limit; plants on the dense path have none)");
  sof_cmd->add_option("--checkpoint", sof.checkpoint,
                      "Dense path, one plant: record every evaluation in this file; run again "
                      "on it to resume a stopped run with the same result");
  bool sof_quiet = false, sof_progress = false;
  sof_cmd->add_flag("--quiet", sof_quiet, "No progress lines on stderr");
  sof_cmd->add_flag("--progress", sof_progress,
                    "Progress lines on stderr (the default; kept for older scripts)");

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
      return kExitSuccess;
    }
    if (sof_cmd->parsed()) {
      sof.quiet = sof_quiet;
      sof.time_limit_given = sof_time_limit->count() > 0;
      const ftc::cli::SofOutcome r = ftc::cli::RunSofCommand(sof);
      std::fputs(r.text.c_str(), stdout);
      return kExitSuccess;
    }
    if (evaluate->parsed()) {
      std::fputs(
          ftc::cli::RunEvaluateCommand(config_path, gains_path, json, evaluate_report).c_str(),
          stdout);
      return kExitSuccess;
    }
    if (!synth.config_path.empty()) {
      synth.json = synth_json;
      const ftc::cli::SynthesizeOutcome r = ftc::cli::RunSynthesizeCommand(synth);
      std::fputs(r.text.c_str(), stdout);
      if (!r.feasible) std::fprintf(stderr, "ftcsynth: %s\n", r.failure.c_str());
      return r.feasible ? kExitSuccess : kExitFailed;
    }
    std::fputs(app.help().c_str(), stdout);
    return kExitSuccess;
  } catch (...) {
    const ftc::io::ErrorReport r = ftc::io::ReportException("ftcsynth", std::current_exception());
    std::fprintf(stderr, "%s\n", r.line.c_str());
    return r.status;
  }
}
