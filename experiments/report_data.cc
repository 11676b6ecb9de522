#include "experiments/report_data.h"

#include <yaml-cpp/yaml.h>

#include <exception>
#include <filesystem>
#include <set>
#include <utility>

#include "experiments/csv_table.h"

namespace sg::experiments::report {
namespace {

namespace fs = std::filesystem;

// yaml-cpp reads JSON (a YAML 1.2 subset); its exceptions become a Status.
Status LoadJson(const fs::path& path, YAML::Node* root) {
  if (!fs::is_regular_file(path)) {
    return NotFoundError(path.string() + ": file not found");
  }
  try {
    *root = YAML::LoadFile(path.string());
  } catch (const std::exception& e) {
    return DataLossError(path.string() + ": malformed JSON: " + e.what());
  }
  if (!root->IsMap()) {
    return DataLossError(path.string() + ": not a JSON object");
  }
  const YAML::Node format = (*root)["format"];
  if (!format || format.Scalar() != "1") {
    return DataLossError(path.string() + ": \"format\" is not 1 (" +
                         (format ? format.Scalar() : std::string("absent")) +
                         "); this report reads format 1");
  }
  return Status::Ok();
}

template <typename T>
Status Get(const YAML::Node& node, const char* key, const fs::path& file,
           T* value, bool required = true) {
  const YAML::Node v = node[key];
  if (!v || v.IsNull()) {
    if (!required) return Status::Ok();
    return DataLossError(file.string() + ": missing key \"" + key + "\"");
  }
  try {
    *value = v.as<T>();
  } catch (const std::exception& e) {
    return DataLossError(file.string() + ": key \"" + key +
                         "\" has the wrong type: " + e.what());
  }
  return Status::Ok();
}

Status ParseRunJson(const fs::path& file, RunData* run) {
  YAML::Node root;
  SG_RETURN_IF_ERROR(LoadJson(file, &root));
  SG_RETURN_IF_ERROR(Get(root, "experiment", file, &run->experiment));
  SG_RETURN_IF_ERROR(Get(root, "run", file, &run->run));
  SG_RETURN_IF_ERROR(Get(root, "method", file, &run->method));
  SG_RETURN_IF_ERROR(Get(root, "label", file, &run->label));
  SG_RETURN_IF_ERROR(
      Get(root, "git_revision", file, &run->git_revision, false));
  const YAML::Node d = root["dataset"];
  if (!d || !d.IsMap()) {
    return DataLossError(file.string() + ": missing object \"dataset\"");
  }
  RunDataset& ds = run->dataset;
  SG_RETURN_IF_ERROR(Get(d, "kind", file, &ds.kind));
  SG_RETURN_IF_ERROR(Get(d, "name", file, &ds.name));
  SG_RETURN_IF_ERROR(Get(d, "split", file, &ds.split));
  SG_RETURN_IF_ERROR(Get(d, "level", file, &ds.level, false));
  SG_RETURN_IF_ERROR(Get(d, "root", file, &ds.root, false));
  SG_RETURN_IF_ERROR(Get(d, "fallback", file, &ds.fallback));
  SG_RETURN_IF_ERROR(
      Get(d, "fallback_reason", file, &ds.fallback_reason, false));
  SG_RETURN_IF_ERROR(Get(d, "frames_total", file, &ds.frames_total, false));
  SG_RETURN_IF_ERROR(
      Get(d, "frames_selected", file, &ds.frames_selected, false));
  ds.generated = ds.fallback || ds.kind == "synthetic" ||
                 (d["generated"] && d["generated"].IsMap());
  const YAML::Node sweep = root["sweep"];
  if (sweep && sweep.IsMap()) {
    for (const auto& kv : sweep) {
      run->sweep[kv.first.Scalar()] = kv.second.Scalar();
    }
  }
  return Status::Ok();
}

const std::vector<std::string> kAggregateColumns = {
    "metric", "group",  "over",    "n",   "n_failed", "mean",
    "std",    "ci_low", "ci_high", "min", "max"};

Status ParseAggregate(const fs::path& file, RunData* run) {
  CsvTable t;
  SG_RETURN_IF_ERROR(CsvTable::Read(file.string(), &t));
  SG_RETURN_IF_ERROR(t.RequireColumns(kAggregateColumns));
  for (std::size_t r = 0; r < t.rows(); ++r) {
    AggregateRow row;
    row.metric = t.Cell(r, "metric");
    row.group = t.Cell(r, "group");
    row.over = t.Cell(r, "over");
    double n = 0;
    SG_RETURN_IF_ERROR(t.Number(r, "n", &n));
    row.n = static_cast<int>(n);
    SG_RETURN_IF_ERROR(t.Number(r, "mean", &row.mean));
    SG_RETURN_IF_ERROR(t.Number(r, "std", &row.std));
    SG_RETURN_IF_ERROR(t.Number(r, "min", &row.min));
    SG_RETURN_IF_ERROR(t.Number(r, "max", &row.max));
    if (!t.Cell(r, "ci_low").empty() || !t.Cell(r, "ci_high").empty()) {
      double lo = 0, hi = 0;
      SG_RETURN_IF_ERROR(t.Number(r, "ci_low", &lo));
      SG_RETURN_IF_ERROR(t.Number(r, "ci_high", &hi));
      row.ci_low = lo;
      row.ci_high = hi;
    }
    run->aggregate.push_back(std::move(row));
  }
  return Status::Ok();
}

Status ParseFrames(const fs::path& file, RunData* run) {
  CsvTable t;
  SG_RETURN_IF_ERROR(CsvTable::Read(file.string(), &t));
  SG_RETURN_IF_ERROR(t.RequireColumns({"frame", "status"}));
  run->frames = static_cast<int>(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const bool ok = t.Cell(r, "status") == "ok";
    if (!ok) ++run->frames_failed;
    for (const char* column :
         {"osd_part_gt_objects", "osd_object_gt_objects", "wrgbd_gt_boxes"}) {
      if (!ok || !t.HasColumn(column) || t.Cell(r, column).empty()) continue;
      double count = 0;
      SG_RETURN_IF_ERROR(t.Number(r, column, &count));
      run->gt_objects[column] += static_cast<long long>(count);
    }
  }
  return Status::Ok();
}

// Distinct Cornell object ids over frames/<id>/result.json.
Status CountCornellObjects(const fs::path& run_dir, RunData* run) {
  const fs::path frames = run_dir / "frames";
  if (!fs::is_directory(frames)) return Status::Ok();
  std::set<std::string> ids;
  for (const auto& entry : fs::directory_iterator(frames)) {
    const fs::path file = entry.path() / "result.json";
    if (!fs::is_regular_file(file)) continue;
    YAML::Node root;
    SG_RETURN_IF_ERROR(LoadJson(file, &root));
    const YAML::Node id = root["cornell"]["object_id"];
    if (id && id.IsScalar() && !id.Scalar().empty()) ids.insert(id.Scalar());
  }
  run->cornell_objects = static_cast<int>(ids.size());
  return Status::Ok();
}

// The bootstrap confidence of an experiment tree (config.yaml), if given;
// a single run directory looks in its experiment tree, the parent.
double ReadConfidence(const fs::path& dir) {
  fs::path config = dir / "config.yaml";
  if (!fs::is_regular_file(config)) config = dir.parent_path() / "config.yaml";
  if (!fs::is_regular_file(config)) return 0.95;
  try {
    const YAML::Node c = YAML::LoadFile(config.string())["bootstrap"];
    if (c && c["confidence"]) return c["confidence"].as<double>();
  } catch (const std::exception&) {
    // The runner validated this file; an unreadable copy keeps the default.
  }
  return 0.95;
}

// The run directories of `dir`; for an experiment tree also the methods it
// skipped (experiment.json "skipped_methods"), as "<experiment>: <entry>".
Status RunDirsOf(const fs::path& dir, std::vector<fs::path>* run_dirs,
                 std::vector<std::string>* skipped) {
  if (!fs::exists(dir)) {
    return NotFoundError(dir.string() + ": results directory not found");
  }
  if (!fs::is_directory(dir)) {
    return InvalidArgumentError(dir.string() + ": not a directory");
  }
  if (fs::is_regular_file(dir / "run.json")) {
    run_dirs->push_back(dir);
    return Status::Ok();
  }
  const fs::path file = dir / "experiment.json";
  if (!fs::is_regular_file(file)) {
    return NotFoundError(dir.string() +
                         ": not a results directory (neither "
                         "experiment.json nor run.json; run `surfelgrasp "
                         "experiment CONFIG --out DIR` first)");
  }
  YAML::Node root;
  SG_RETURN_IF_ERROR(LoadJson(file, &root));
  const YAML::Node runs = root["runs"];
  if (!runs || !runs.IsSequence()) {
    return DataLossError(file.string() + ": missing list \"runs\"");
  }
  for (const YAML::Node& r : runs) {
    std::string name;
    SG_RETURN_IF_ERROR(Get(r, "run", file, &name));
    run_dirs->push_back(dir / name);
  }
  const YAML::Node list = root["skipped_methods"];
  if (list && !list.IsSequence()) {
    return DataLossError(file.string() + ": \"skipped_methods\" is not a list");
  }
  if (!list) return Status::Ok();
  std::string experiment;
  SG_RETURN_IF_ERROR(Get(root, "experiment", file, &experiment, false));
  for (const YAML::Node& m : list) {
    if (!m.IsScalar()) {
      return DataLossError(file.string() +
                           ": \"skipped_methods\" has a non-string entry");
    }
    skipped->push_back((experiment.empty() ? dir.filename().string()
                                           : experiment) +
                       ": " + m.Scalar());
  }
  return Status::Ok();
}

}  // namespace

const AggregateRow* RunData::Find(const std::string& metric,
                                  const std::string& group,
                                  const std::string& over) const {
  for (const AggregateRow& row : aggregate) {
    if (row.metric == metric && row.group == group &&
        (over.empty() || row.over == over)) {
      return &row;
    }
  }
  return nullptr;
}

std::vector<std::string> RunData::Categories(const std::string& metric,
                                             const std::string& over) const {
  std::set<std::string> names;
  const std::string prefix = "category:";
  for (const AggregateRow& row : aggregate) {
    if (row.metric == metric && row.over == over &&
        row.group.compare(0, prefix.size(), prefix) == 0) {
      names.insert(row.group.substr(prefix.size()));
    }
  }
  return {names.begin(), names.end()};
}

Status LoadRun(const std::string& run_dir, RunData* run) {
  const fs::path dir(run_dir);
  RunData r;
  r.dir = run_dir;
  if (!fs::is_directory(dir)) {
    return NotFoundError(run_dir + ": run directory not found");
  }
  SG_RETURN_IF_ERROR(ParseRunJson(dir / "run.json", &r));
  SG_RETURN_IF_ERROR(ParseFrames(dir / "frames.csv", &r));
  SG_RETURN_IF_ERROR(ParseAggregate(dir / "aggregate.csv", &r));
  if (r.Find("cornell_point")) {
    SG_RETURN_IF_ERROR(CountCornellObjects(dir, &r));
  }
  *run = std::move(r);
  return Status::Ok();
}

Status LoadResults(const std::vector<std::string>& dirs, ResultsData* data) {
  if (dirs.empty()) return InvalidArgumentError("no results directory given");
  ResultsData out;
  std::map<std::pair<std::string, std::string>, std::string> seen;
  for (const std::string& d : dirs) {
    std::vector<fs::path> run_dirs;
    SG_RETURN_IF_ERROR(RunDirsOf(d, &run_dirs, &out.skipped_methods));
    const double confidence = ReadConfidence(d);
    for (const fs::path& rd : run_dirs) {
      RunData run;
      SG_RETURN_IF_ERROR(LoadRun(rd.string(), &run));
      run.confidence = confidence;
      const auto key = std::make_pair(run.experiment, run.run);
      const auto [it, fresh] = seen.emplace(key, rd.string());
      if (!fresh) {
        return InvalidArgumentError(
            "run " + run.run + " of experiment " + run.experiment +
            " appears twice (" + it->second + " and " + rd.string() +
            "); combine shards with `surfelgrasp merge` first");
      }
      bool known = false;
      for (const auto& e : out.experiments)
        known = known || e == run.experiment;
      if (!known) out.experiments.push_back(run.experiment);
      out.runs.push_back(std::move(run));
    }
    out.sources.push_back(d);
  }
  *data = std::move(out);
  return Status::Ok();
}

}  // namespace sg::experiments::report
