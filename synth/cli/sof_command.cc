#include "synth/cli/sof_command.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include "synth/benchmark/lft_plant.h"
#include "synth/benchmark/reference_results.h"
#include "synth/benchmark/sof.h"
#include "synth/benchmark/sparse_lft_plant.h"
#include "synth/benchmark/sparse_sof.h"
#include "synth/goals/evaluation_memo.h"
#include "synth/io/input_error.h"
#include "synth/io/json.h"

namespace ftc::cli {
namespace {

constexpr const char* kCommandLine = "<command line>";
constexpr double kInf = std::numeric_limits<double>::infinity();

io::Json MatrixJson(const Eigen::MatrixXd& M) {
  io::Json rows = io::Json::MakeArray();
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    io::Json row = io::Json::MakeArray();
    for (Eigen::Index c = 0; c < M.cols(); ++c) row.push_back(M(r, c));
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string MatrixText(const Eigen::MatrixXd& M) {
  std::string out = "[";
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    out += r == 0 ? "[" : "; [";
    for (Eigen::Index c = 0; c < M.cols(); ++c) {
      out += fmt::format("{}{}", c == 0 ? "" : ", ", io::FormatDouble(M(r, c)));
    }
    out += "]";
  }
  return out + "]";
}

}  // namespace

namespace {

// One plant of the file, read for the path that will tune it.
struct AnyPlant {
  std::string name;
  bool sparse = false;
  benchmark::LftPlant dense;
  benchmark::SparseLftPlant sparse_plant;
};

io::Json SparseItem(const benchmark::SparseLftPlant& plant, const benchmark::SparseSofResult& r) {
  io::Json item = io::Json::MakeObject();
  item["name"] = plant.name;
  item["nx"] = plant.nx();
  item["nonzeros"] = plant.nonzeros();
  item["order"] = 0;
  item["path"] = "sparse";
  // lti::SparseHinfNorm of lft(P, K), recomputed from the plant and K: certified by the dense
  // Hamiltonian up to its state threshold, else a sampled value of sigma_max(T_zw(jw)) attained
  // at peak_frequency (a lower bound on the norm).
  item["norm"] = r.norm;
  item["peak_frequency"] = r.peak_frequency;
  item["certified"] = r.certified;
  item["norm_kind"] = r.certified ? "certified" : "sampled lower bound";
  item["upper_bound"] = r.hinf.upper_bound;
  item["stable"] = r.stable;
  item["stability_check"] = r.hinf.stability_checked ? "dense certificate" : "argument principle";
  item["open_loop_unstable"] = r.open_loop_unstable;
  item["closed_loop_unstable"] = r.closed_loop_unstable;
  item["abscissa"] = r.abscissa_eigenvalue.real();
  item["objective"] = r.objective;
  item["best_start"] = r.best_start;
  item["evaluations"] = r.evaluations;
  item["factorizations"] = r.factorizations;
  item["time_limit_reached"] = r.time_limit_reached;
  item["seconds"] = r.seconds;
  item["K"] = MatrixJson(r.K);
  return item;
}

// --reference with --json: the reference's norm and seconds in the plant's item.
void AddReference(io::Json& item, const benchmark::ReferenceResult* ref) {
  if (ref == nullptr) return;
  item["reference_norm"] = ref->norm;
  item["reference_seconds"] = ref->seconds;
}

// The Markdown table of --reference (docs/benchmarks.md, "COMPleib"): one row per plant, then
// the totals: the plants within 1 % of a finite reference norm (or below it), the seconds.
class ReferenceTable {
 public:
  static std::string Header() {
    return "| plant | nx | reference norm | ours | ratio | reference s | ours s |\n"
           "|---|---:|---:|---:|---:|---:|---:|\n";
  }
  // norm: +inf for an unstable result.
  std::string Row(const std::string& name, int nx, double norm, double seconds,
                  const benchmark::ReferenceResult* ref) {
    std::string ref_norm = "-", ratio = "-", ref_seconds = "-";
    if (ref != nullptr) {
      ref_norm = fmt::format("{:.8g}", ref->norm);
      ref_seconds = fmt::format("{:.2f}", ref->seconds);
      reference_seconds_ += ref->seconds;
      if (std::isfinite(ref->norm)) {
        ++compared_;
        const double q = norm / ref->norm;
        ratio = fmt::format("{:.4f}", q);
        if (q <= 1.01) ++within_;
      }
    }
    seconds_ += seconds;
    return fmt::format(
        "| {} | {} | {} | {} | {} | {} | {:.3f} |\n", name, nx, ref_norm,
        std::isinf(norm) ? std::string("inf (unstable)") : fmt::format("{:.8g}", norm), ratio,
        ref_seconds, seconds);
  }
  std::string Total() const {
    return fmt::format(
        "| total | | | | {} of {} within 1% | {:.2f} | {:.3f} |\n\n"
        "speed-up (reference total / ours): {:.1f}x\n",
        within_, compared_, reference_seconds_, seconds_, reference_seconds_ / seconds_);
  }

 private:
  int within_ = 0, compared_ = 0;
  double reference_seconds_ = 0.0, seconds_ = 0.0;
};

// A failure of the --checkpoint file as a bad input: the option, the file and the reason.
io::InputError CheckpointError(const std::string& path, const goals::EvaluationMemoError& e) {
  return io::InputError(kCommandLine, 0, "--checkpoint", path, e.reason());
}

}  // namespace

SofOutcome RunSofCommand(const SofCommandOptions& o) {
  benchmark::SofOptions options;
  benchmark::SparseSofOptions sparse_options;
  if (o.order < 0) {
    throw io::InputError(kCommandLine, 0, "--order", std::to_string(o.order), "must be >= 0");
  }
  if (o.path != "auto" && o.path != "dense" && o.path != "sparse") {
    throw io::InputError(kCommandLine, 0, "--path", o.path, "expected auto, dense or sparse");
  }
  if (o.path == "sparse" && o.order != 0) {
    throw io::InputError(kCommandLine, 0, "--order", std::to_string(o.order),
                         "the sparse path tunes static output feedback only (order 0)");
  }
  if (!(o.time_limit >= 0.0) || std::isinf(o.time_limit)) {
    throw io::InputError(kCommandLine, 0, "--time-limit", io::FormatDouble(o.time_limit),
                         "expected seconds > 0, or 0 for no limit");
  }
  if (o.time_limit_given && (o.path == "dense" || o.order != 0)) {
    throw io::InputError(kCommandLine, 0, "--time-limit", io::FormatDouble(o.time_limit),
                         "the time limit is the sparse path's (--path dense and --order > 0 "
                         "have none)");
  }
  if (o.time_limit_given) {
    sparse_options.time_limit_seconds = o.time_limit > 0.0 ? o.time_limit : kInf;
  }
  options.order = o.order;
  if (o.random_starts >= 0) {
    options.random_starts = o.random_starts;
    sparse_options.random_starts = o.random_starts;
  }
  if (o.seed >= 0) {
    options.seed = static_cast<std::uint64_t>(o.seed);
    sparse_options.seed = options.seed;
  }
  if (o.threads < 0) {
    throw io::InputError(kCommandLine, 0, "--threads", std::to_string(o.threads), "must be >= 0");
  }
  options.threads = o.threads;
  sparse_options.threads = o.threads;
  if (o.solver == "slsqp") {
    options.inner.solver = tuner::Solver::kSlsqp;
  } else if (o.solver == "ipopt") {
    options.inner.solver = tuner::Solver::kIpopt;
  } else {
    throw io::InputError(kCommandLine, 0, "--solver", o.solver, "expected slsqp or ipopt");
  }
  sparse_options.deep.epigraph.solver = options.inner.solver;  // the epigraph step's solver
  sparse_options.shallow.epigraph.solver = options.inner.solver;
  if (!o.quiet) {
    options.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
    sparse_options.progress = options.progress;
  }

  // Triplet-form plants go to the sparse path under --path auto (and order 0).
  const io::Node root = io::Node::LoadFile(o.plants_path);
  std::vector<AnyPlant> plants =
      benchmark::ParsePlantList<AnyPlant>(root, [&](const io::Node& node) {
        AnyPlant p;
        const bool coo = benchmark::ParsePlantHeader(node).coo;
        p.sparse = o.path == "sparse" || (o.path == "auto" && coo && o.order == 0);
        if (p.sparse) {
          p.sparse_plant = benchmark::ParseSparsePlant(node);
          p.name = p.sparse_plant.name;
        } else {
          p.dense = benchmark::ParsePlant(node);
          p.name = p.dense.name;
        }
        return p;
      });
  if (!o.plant.empty()) {
    std::vector<AnyPlant> chosen;
    for (auto& p : plants) {
      if (p.name == o.plant) chosen.push_back(std::move(p));
    }
    if (chosen.empty()) {
      throw io::InputError(o.plants_path, 0, "--plant", o.plant,
                           "no plant of that name in the file");
    }
    plants = std::move(chosen);
  }

  if (!o.checkpoint.empty()) {
    if (plants.size() != 1) {
      throw io::InputError(kCommandLine, 0, "--checkpoint", o.checkpoint,
                           fmt::format("a checkpoint is of one plant, and {} has {} (choose one "
                                       "with --plant)",
                                       o.plants_path, plants.size()));
    }
    if (plants[0].sparse) {
      throw io::InputError(kCommandLine, 0, "--checkpoint", o.checkpoint,
                           "the checkpoint is the dense path's (add --path dense)");
    }
    options.checkpoint = o.checkpoint;  // opened (or refused) as the run starts
  }

  std::vector<benchmark::ReferenceResult> references;
  if (!o.reference_path.empty()) references = benchmark::LoadReferenceResults(o.reference_path);
  const bool compare = !o.reference_path.empty();
  ReferenceTable table;

  SofOutcome out;
  out.all_stable = true;
  io::Json list = io::Json::MakeArray();
  std::string text;
  if (!o.json) {
    text += compare ? ReferenceTable::Header()
                    : fmt::format("{:<8} {:>3} {:>5} {:>14} {:>9}  {}\n", "plant", "nx", "order",
                                  "norm", "seconds", "K");
  }
  double total = 0.0;
  for (const auto& any : plants) {
    const benchmark::ReferenceResult* ref = benchmark::FindReference(references, any.name);
    if (any.sparse) {
      const benchmark::SparseSofResult r =
          benchmark::SolveSparseSof(any.sparse_plant, sparse_options);
      out.all_stable = out.all_stable && r.stable;
      total += r.seconds;
      if (o.json) {
        io::Json item = SparseItem(any.sparse_plant, r);
        AddReference(item, ref);
        list.push_back(std::move(item));
      } else if (compare) {
        text +=
            table.Row(any.name, any.sparse_plant.nx(), r.stable ? r.norm : kInf, r.seconds, ref);
      } else {
        text += fmt::format(
            "{:<8} {:>3} {:>5} {:>14} {:>9.3f}  {}  (sparse path, {}{})\n", any.name,
            any.sparse_plant.nx(), 0,
            !r.stable ? std::string("inf (unstable)") : fmt::format("{:.8g}", r.norm), r.seconds,
            MatrixText(r.K),
            r.certified
                ? "certified"
                : fmt::format("sampled lower bound at w = {}", io::FormatDouble(r.peak_frequency)),
            r.time_limit_reached ? "; time limit reached" : "");
      }
      continue;
    }
    const benchmark::LftPlant& plant = any.dense;
    benchmark::SofResult r;
    try {
      r = benchmark::SolveSof(plant, options);
    } catch (const goals::EvaluationMemoError& e) {  // e.g. a record of another build
      throw CheckpointError(o.checkpoint, e);
    }
    out.all_stable = out.all_stable && r.stable;
    total += r.seconds;
    if (o.json) {
      io::Json item = io::Json::MakeObject();
      item["name"] = plant.name;
      item["nx"] = plant.nx();
      item["order"] = o.order;
      // The exact norm of the returned closed loop lft(P, K), recomputed from the plant and K
      // outside the tuner (lti::LowerLft, lti::HinfNorm), with the frequency where sigma_max
      // attains it; tuner_norm is the tuner's own certified value.
      item["norm"] = r.norm;
      item["peak_frequency"] = r.peak_frequency;
      item["stable"] = r.stable;
      item["tuner_norm"] = r.tuner_norm;
      item["seconds"] = r.seconds;
      if (!options.checkpoint.empty()) {
        item["replayed"] = r.replayed;
        item["computed"] = r.computed;
      }
      item["K"] = MatrixJson(r.K);
      if (o.order > 0) {
        io::Json c = io::Json::MakeObject();
        c["A"] = MatrixJson(r.controller.A);
        c["B"] = MatrixJson(r.controller.B);
        c["C"] = MatrixJson(r.controller.C);
        c["D"] = MatrixJson(r.controller.D);
        item["controller"] = std::move(c);
      }
      AddReference(item, ref);
      list.push_back(std::move(item));
    } else if (compare) {
      text += table.Row(plant.name, plant.nx(), r.norm, r.seconds, ref);
    } else {
      text += fmt::format(
          "{:<8} {:>3} {:>5} {:>14} {:>9.3f}  {}\n", plant.name, plant.nx(), o.order,
          std::isinf(r.norm) ? std::string("inf (unstable)") : fmt::format("{:.8g}", r.norm),
          r.seconds, MatrixText(r.K));
    }
  }
  if (o.json) {
    out.text = list.Dump(2) + "\n";
  } else if (compare) {
    out.text = std::move(text) + table.Total();
  } else {
    text += fmt::format("total {:.3f} s for {} plant(s)\n", total, plants.size());
    out.text = std::move(text);
  }
  return out;
}

}  // namespace ftc::cli
