#include "experiments/reproduce.h"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "experiments/results_io.h"
#include "experiments/subprocess.h"

namespace sg::experiments::report {
namespace {

namespace fs = std::filesystem;

YAML::Node Thin(const YAML::Node& list, int points) {
  const int n = static_cast<int>(list.size());
  if (n <= points) return list;
  YAML::Node thinned(YAML::NodeType::Sequence);
  for (int k = 0; k < points; ++k) {
    const int i = static_cast<int>(
        std::lround(static_cast<double>(k) * (n - 1) / (points - 1)));
    thinned.push_back(list[i]);
  }
  return thinned;
}

Status ReadText(const fs::path& path, std::string* text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return NotFoundError(path.string() + ": config not found");
  text->assign(std::istreambuf_iterator<char>(in),
               std::istreambuf_iterator<char>());
  return Status::Ok();
}

// The config file one experiment runs: the original, or with --quick its
// thinned copy under DIR/quick-configs/.
Status ConfigFor(const ReproduceOptions& o, const std::string& name,
                 std::string* path) {
  const fs::path original = fs::path(o.configs_dir) / (name + ".yaml");
  if (!fs::is_regular_file(original)) {
    return NotFoundError(original.string() + ": config not found");
  }
  if (!o.quick) {
    *path = original.string();
    return Status::Ok();
  }
  std::string text, thinned;
  SG_RETURN_IF_ERROR(ReadText(original, &text));
  SG_RETURN_IF_ERROR(
      ThinSweeps(text, original.string(), o.quick_sweep_points, &thinned));
  const fs::path quick =
      fs::path(o.out_dir) / "quick-configs" / (name + ".yaml");
  std::error_code ec;
  fs::create_directories(quick.parent_path(), ec);
  SG_RETURN_IF_ERROR(WriteFileAtomic(
      quick.string(),
      "# --quick copy of " + original.string() + ": sweeps thinned to " +
          std::to_string(o.quick_sweep_points) + " points\n" + thinned + "\n"));
  *path = quick.string();
  return Status::Ok();
}

Status RunExperimentChild(const ReproduceOptions& o, const std::string& name,
                          std::ostream& log, double* seconds) {
  std::string config;
  SG_RETURN_IF_ERROR(ConfigFor(o, name, &config));
  const std::string out = (fs::path(o.out_dir) / name).string();
  std::vector<std::string> argv = {o.binary,
                                   "experiment",
                                   config,
                                   "--out",
                                   out,
                                   "--jobs",
                                   std::to_string(o.jobs),
                                   "--skip-unavailable"};
  if (o.quick) {
    argv.push_back("--max-frames");
    argv.push_back(std::to_string(QuickMaxFrames(name)));
  }
  if (!o.data_root.empty()) {
    argv.push_back("--data-root");
    argv.push_back(o.data_root);
  }
  std::string command;
  for (const std::string& a : argv) command += (command.empty() ? "" : " ") + a;
  log << "reproduce: " << command << "\n" << std::flush;
  const auto start = std::chrono::steady_clock::now();
  const int code = RunProgram(argv, "", /*child_handles_interrupt=*/true);
  const double s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  if (code != 0) {
    return InternalError("reproduce: experiment " + name + " (" + config +
                         ") failed with exit code " + std::to_string(code) +
                         (code == 130 || code == 143 ? " (interrupted)" : "") +
                         "; rerun the same command to resume");
  }
  log << "reproduce: " << name << " done in " << std::lround(s) << " s\n";
  *seconds = s;
  return Status::Ok();
}

// Copies `from` to `to` (parents created); fails naming both.
Status CopyInto(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_directories(to.parent_path(), ec);
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec) {
    return InternalError("reproduce: cannot copy " + from.string() + " to " +
                         to.string() + ": " + ec.message());
  }
  return Status::Ok();
}

// What the report was made from, beside it in DIR/report/provenance/: each
// experiment's resolved config (config.yaml), its experiment.json (git
// revision, runs, skipped methods, fallbacks) and every run's run.json
// (the fully resolved options), plus reproduce.json with --quick, --jobs
// and each experiment's wall time in this invocation (a resumed run counts
// only the frames it ran). No per-frame output.
Status WriteProvenance(const ReproduceOptions& o,
                       const std::vector<double>& seconds) {
  const fs::path dir = fs::path(o.out_dir) / "report" / "provenance";
  std::string json = "{\n  \"format\": 1,\n  \"quick\": " +
                     std::string(o.quick ? "true" : "false") +
                     ",\n  \"jobs\": " + std::to_string(o.jobs) +
                     ",\n  \"experiments\": [";
  const auto& names = ReproduceConfigs();
  for (std::size_t k = 0; k < names.size(); ++k) {
    const fs::path exp = fs::path(o.out_dir) / names[k];
    SG_RETURN_IF_ERROR(CopyInto(exp / "config.yaml",
                                dir / names[k] / "config.yaml"));
    SG_RETURN_IF_ERROR(CopyInto(exp / "experiment.json",
                                dir / names[k] / "experiment.json"));
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(exp, ec)) {
      const fs::path run_json = entry.path() / "run.json";
      if (entry.is_directory() && fs::is_regular_file(run_json)) {
        SG_RETURN_IF_ERROR(CopyInto(
            run_json, dir / names[k] / "runs" /
                          (entry.path().filename().string() + ".json")));
      }
    }
    json += std::string(k ? "," : "") + "\n    {\"config\": \"" + names[k] +
            "\", \"wall_s\": " + std::to_string(std::lround(seconds[k])) +
            "}";
  }
  json += "\n  ]\n}\n";
  return WriteFileAtomic((dir / "reproduce.json").string(), json);
}

}  // namespace

const std::vector<std::string>& ReproduceConfigs() {
  static const std::vector<std::string> kConfigs = {
      "fig6", "table1_wrgbd", "table2_osd", "table3_cornell"};
  return kConfigs;
}

int QuickMaxFrames(const std::string& config) {
  // Frames are picked evenly over the dataset (experiment_plan.cc), so 9 of
  // the 45 osd-learn frames span all four OSD categories.
  if (config == "table3_cornell") return 15;  // 3 images per fold
  if (config == "table1_wrgbd") return 6;     // the whole generated set
  if (config == "table2_osd") return 15;
  if (config == "fig6") return 9;
  return 9;
}

bool ReproduceOptions::IsValid(std::string* why) const {
  if (binary.empty()) {
    *why = "no surfelgrasp binary to run experiments with";
  } else if (configs_dir.empty()) {
    *why = "no configs directory";
  } else if (out_dir.empty()) {
    *why = "no output directory given";
  } else if (jobs < 1) {
    *why = "--jobs must be at least 1";
  } else if (quick_sweep_points < 2) {
    *why = "quick_sweep_points must be at least 2";
  } else {
    return true;
  }
  return false;
}

Status ThinSweeps(const std::string& yaml, const std::string& source,
                  int points, std::string* thinned) {
  if (points < 2) return InvalidArgumentError("ThinSweeps: points < 2");
  try {
    YAML::Node root = YAML::Load(yaml);
    YAML::Node methods = root["methods"];
    if (methods && methods.IsSequence()) {
      for (YAML::Node method : methods) {
        YAML::Node sweep = method["sweep"];
        if (!sweep || !sweep.IsMap()) continue;
        for (auto kv : sweep) {
          if (kv.second.IsSequence()) {
            sweep[kv.first.Scalar()] = Thin(kv.second, points);
          }
        }
      }
    }
    YAML::Emitter out;
    out << root;
    *thinned = out.c_str();
  } catch (const std::exception& e) {
    return DataLossError(source + ": " + e.what());
  }
  return Status::Ok();
}

Status Reproduce(const ReproduceOptions& options, std::ostream& log,
                 ReportSummary* summary) {
  std::string why;
  if (!options.IsValid(&why)) return InvalidArgumentError("reproduce: " + why);
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) {
    return InternalError(options.out_dir + ": cannot create: " + ec.message());
  }
  ReportOptions report = options.report;
  report.results_dirs.clear();
  std::vector<double> seconds;
  for (const std::string& name : ReproduceConfigs()) {
    seconds.push_back(0.0);
    SG_RETURN_IF_ERROR(RunExperimentChild(options, name, log, &seconds.back()));
    report.results_dirs.push_back((fs::path(options.out_dir) / name).string());
  }
  report.out_dir = (fs::path(options.out_dir) / "report").string();
  log << "reproduce: report -> " << report.out_dir << "\n";
  SG_RETURN_IF_ERROR(WriteReport(report, summary));
  return WriteProvenance(options, seconds);
}

}  // namespace sg::experiments::report
