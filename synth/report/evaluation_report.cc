#include "synth/report/evaluation_report.h"

#include <fmt/format.h>

#include <cmath>

namespace ftc::report {
namespace {

std::string Value(double v) {
  if (std::isinf(v)) return "inf";
  if (std::isnan(v)) return "-";
  return fmt::format("{:.2f}", v);
}

std::string Gamma(double g) { return fmt::format("{:g}", g); }

}  // namespace

std::string FormatEvaluation(const design::Evaluation& e) {
  std::string out;
  for (const auto& loop : e.loops) {
    out += fmt::format("loop {} ({} design models, gamma {}..{})\n", loop.loop,
                       loop.design_gammas.size(),
                       loop.design_gammas.empty() ? "-" : Gamma(loop.design_gammas.front()),
                       loop.design_gammas.empty() ? "-" : Gamma(loop.design_gammas.back()));
    // Table 2: worst normalised value of each goal over the design models.
    std::string head = fmt::format("  {:<24}", "Requirement");
    std::string vals = fmt::format("  {:<24}", "H-infinity norm");
    for (const auto& g : loop.goals) {
      head += fmt::format(" {:>7}", g.id + (g.hard ? "(h)" : ""));
      vals += fmt::format(" {:>7}", Value(g.worst));
    }
    out += "  Table 2: worst goal value over the design models (<= 1: met)\n";
    out += head + "\n" + vals + "\n";
    if (loop.has_first_stage) {
      std::string first = fmt::format("  {:<24}", "  min-max stage");
      for (const auto& g : loop.goals) first += fmt::format(" {:>7}", Value(g.first_stage_worst));
      out += first + "\n";
    }
    for (const auto& g : loop.goals) {
      out += fmt::format("    {:>5} {:<10} {:>7} at gamma {:<5} {}\n", g.id,
                         goals::GoalTypeName(g.type), Value(g.worst), Gamma(g.worst_gamma),
                         g.description);
    }
    // Table 3: combined objective against gamma.
    out += "  Table 3: combined objective (largest goal value) against gamma\n";
    std::string gl = fmt::format("  {:<10}", "gamma");
    std::string nl = fmt::format("  {:<10}", "Nominal");
    std::string sl = fmt::format("  {:<10}", "FTC");
    for (const auto& t : loop.table3) {
      gl += fmt::format(" {:>6}", Gamma(t.gamma));
      nl += fmt::format(" {:>6}", Value(t.nominal));
      sl += fmt::format(" {:>6}", Value(t.scheduled));
    }
    out += gl + "\n" + nl + "\n" + sl + "\n";
    if (loop.has_first_stage) {
      std::string fl = fmt::format("  {:<10}", "FTC minmax");
      for (const auto& t : loop.table3) fl += fmt::format(" {:>6}", Value(t.first_stage_scheduled));
      out += fl + "\n";
    }
    out += "\n";
  }
  return out;
}

io::Json EvaluationJson(const design::Evaluation& e) {
  io::Json root = io::Json::MakeObject();
  root["config"] = e.config_name;
  io::Json loops = io::Json::MakeObject();
  for (const auto& loop : e.loops) {
    io::Json l = io::Json::MakeObject();
    io::Json t3 = io::Json::MakeArray();
    for (const auto& t : loop.table3) {
      io::Json row = io::Json::MakeObject();
      row["gamma"] = t.gamma;
      row["nominal"] = t.nominal;
      row["scheduled"] = t.scheduled;
      if (loop.has_first_stage) row["scheduled_min_max_stage"] = t.first_stage_scheduled;
      t3.push_back(std::move(row));
    }
    l["table3"] = std::move(t3);
    io::Json goals = io::Json::MakeObject();
    for (const auto& g : loop.goals) {
      io::Json j = io::Json::MakeObject();
      j["type"] = goals::GoalTypeName(g.type);
      j["hard"] = g.hard;
      j["description"] = g.description;
      j["worst"] = g.worst;
      if (loop.has_first_stage) j["worst_min_max_stage"] = g.first_stage_worst;
      j["worst_gamma"] = g.worst_gamma;
      j["worst_frequency"] = g.worst_frequency;
      io::Json per = io::Json::MakeArray();
      for (std::size_t k = 0; k < g.per_point.size(); ++k) {
        io::Json p = io::Json::MakeObject();
        p["gamma"] = loop.design_gammas[k];
        p["value"] = g.per_point[k];
        per.push_back(std::move(p));
      }
      j["per_model"] = std::move(per);
      goals[g.id] = std::move(j);
    }
    l["goals"] = std::move(goals);
    l["worst_soft"] = loop.worst_soft;
    l["worst_hard"] = loop.worst_hard;
    loops[loop.loop] = std::move(l);
  }
  root["loops"] = std::move(loops);
  return root;
}

}  // namespace ftc::report
