#include "synth/cli/synthesize_command.h"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "synth/config/design_config.h"
#include "synth/design/evaluation.h"
#include "synth/design/synthesis.h"
#include "synth/io/input_error.h"
#include "synth/io/json.h"
#include "synth/report/evaluation_report.h"

namespace ftc::cli {
namespace {

std::string GainsYaml(const control::GainSchedule& s, const std::string& config_name) {
  std::string out = "# Gains tuned by ftcsynth for " + config_name +
                    ": each row is a coefficient K_j = [K_1 ... K_n, K_i] of\n"
                    "# K(gamma) = sum_j K_j gamma^j (u = -K x + K_i e_I).\n";
  out += "name: " + config_name + "\nloops:\n";
  for (const auto& l : s.loops) {
    out += "  " + l.loop + ":\n";
    for (const auto& c : l.coefficients) {
      out += "    - [";
      for (Eigen::Index i = 0; i < c.size(); ++i) {
        out += (i ? ", " : "") + io::FormatDouble(c[i]);
      }
      out += "]\n";
    }
  }
  return out;
}

void WriteAtomically(const std::string& path, const std::string& text) {
  const std::filesystem::path target(path);
  const std::filesystem::path tmp = target.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw io::InputError(path, 0, "", "", "cannot write file");
    out << text;
    out.flush();
    if (!out) {
      std::filesystem::remove(tmp);
      throw io::InputError(path, 0, "", "", "cannot write file");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw io::InputError(path, 0, "", "", "cannot replace file: " + ec.message());
  }
}

}  // namespace

SynthesizeOutcome RunSynthesizeCommand(const SynthesizeOptions& o) {
  const config::DesignConfig config = config::LoadDesignConfig(o.config_path);
  tuner::TunerOptions t;
  if (o.random_starts >= 0) t.random_starts = o.random_starts;
  if (o.seed >= 0) t.seed = static_cast<std::uint64_t>(o.seed);
  t.threads = o.threads;
  if (o.solver == "ipopt") {
    t.inner.solver = tuner::Solver::kIpopt;
  } else if (o.solver != "slsqp") {
    throw io::InputError("<command line>", 0, "--solver", o.solver, "expected slsqp or ipopt");
  }
  if (!o.quiet) t.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  const design::SynthesisResult s = design::Synthesize(config, t);
  const design::Evaluation e = design::EvaluateDesign(config, s.schedule);
  SynthesizeOutcome out;
  out.feasible = s.feasible;
  if (o.json) {
    io::Json j = report::EvaluationJson(e);
    j["feasible"] = s.feasible;
    j["seconds"] = s.seconds;
    out.text = j.Dump(2) + "\n";
  } else {
    out.text = report::FormatEvaluation(e);
    for (const auto& l : s.loops) {
      out.text += fmt::format("{}: {} starts, best {}, certified worst soft {:.4g}, {:.2f} s\n",
                              l.loop, l.result.starts.size(), l.result.best_start,
                              l.result.certified.worst_soft, l.seconds);
    }
    out.text += fmt::format("synthesis {} in {:.2f} s\n", s.feasible ? "feasible" : "INFEASIBLE",
                            s.seconds);
  }
  if (!o.gains_out.empty()) WriteAtomically(o.gains_out, GainsYaml(s.schedule, config.name));
  return out;
}

}  // namespace ftc::cli
