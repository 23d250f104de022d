#include "synth/cli/synthesize_command.h"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "synth/io/atomic_write.h"
#include "codegen/generate_header.h"
#include "synth/config/design_config.h"
#include "synth/design/evaluation.h"
#include "synth/design/synthesis.h"
#include "synth/io/input_error.h"
#include "synth/io/json.h"
#include "synth/report/evaluation_report.h"
#include "synth/report/plots.h"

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

io::Json GainsJson(const control::GainSchedule& s) {
  io::Json j = io::Json::MakeObject();
  for (const auto& l : s.loops) {
    io::Json rows = io::Json::MakeArray();
    for (const auto& c : l.coefficients) {
      io::Json row = io::Json::MakeArray();
      for (Eigen::Index i = 0; i < c.size(); ++i) row.push_back(c[i]);
      rows.push_back(std::move(row));
    }
    j[l.loop] = std::move(rows);
  }
  return j;
}

// Atomic write (temporary file, then rename); a failure is reported as bad output path.
void Write(const std::string& path, const std::string& text) {
  std::error_code ec;
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  try {
    io::WriteFileAtomically(path, text);
  } catch (const std::exception& ex) {
    throw io::InputError(path, 0, "", "", std::string("cannot write: ") + ex.what());
  }
}

}  // namespace

SynthesizeOutcome RunSynthesizeCommand(const SynthesizeOptions& o) {
  config::DesignConfig config = config::LoadDesignConfig(o.config_path);
  if (!o.output_dir.empty()) {
    const std::filesystem::path dir(o.output_dir);
    if (!config.header_path.empty()) {
      config.header_path = (dir / std::filesystem::path(config.header_path).filename()).string();
    }
    if (!config.report_path.empty()) {
      config.report_path = (dir / std::filesystem::path(config.report_path).filename()).string();
    }
  }
  if (!config.header_path.empty() && !config.has_airframe) {
    throw io::InputError(config.file, 1, "airframe", "",
                         "output.header needs an airframe (missing key)");
  }
  if (!codegen::IsIdentifier(config.name)) {
    throw io::InputError(config.file, 1, "name", config.name,
                         "expected a C++ identifier (it names the header's namespace)");
  }
  // A bad --report folder is bad input: rejected before the synthesis runs.
  if (!o.report_dir.empty()) report::PrepareOutputFolder(o.report_dir);
  tuner::TunerOptions t;
  t.random_starts = config.starts;
  t.seed = config.seed;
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
  // Files are written only for a feasible design (stable at every design point, hard goals
  // met): never a header with gains that fail the stability check. Each write is atomic.
  // What was written is listed after the tables (not in --json mode, whose output is one
  // JSON object).
  auto wrote = [&](const std::string& what) {
    if (!o.json) out.text += "wrote " + what + "\n";
  };
  if (s.feasible) {
    if (!o.gains_out.empty()) Write(o.gains_out, GainsYaml(s.schedule, config.name));
    if (!config.header_path.empty()) {
      std::string header;
      try {
        header = codegen::GenerateHeader(config.name, "", config.gravity, config.airframe,
                                         s.schedule, FTC_VERSION_STRING);
      } catch (const std::invalid_argument& e) {
        throw io::InputError(config.file, 0, "", "", std::string("cannot generate the header: ") + e.what());
      }
      Write(config.header_path, header);
      wrote(config.header_path);
    }
    if (!config.report_path.empty()) {
      io::Json j = report::EvaluationJson(e);
      j["feasible"] = s.feasible;
      j["gains"] = GainsJson(s.schedule);
      Write(config.report_path, j.Dump(2) + "\n");
      wrote(config.report_path);
    }
    if (!o.report_dir.empty()) {
      const auto stems = report::WriteReportPlots(config, s.schedule, o.report_dir);
      wrote(fmt::format("{} plots (PNG and SVG) to {}", stems.size(), o.report_dir));
    }
  } else if (!o.json) {
    out.text += "no files written: the design is not feasible\n";
  }
  return out;
}

}  // namespace ftc::cli
