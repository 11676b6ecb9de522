// Writes the seed corpora of the fuzz targets: small valid files made by the
// project's own writers (so no binary blob is committed) and text samples.
//   make_fuzz_seeds OUT_DIR    -> OUT_DIR/<fuzzer>/seed_NNN
// The first byte of cornell, image and option seeds selects the parser, as
// in the fuzz targets.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "algorithms/core/frame.h"
#include "algorithms/core/label_image.h"
#include "datasets/cornell.h"
#include "datasets/image_io.h"
#include "datasets/pcd_io.h"
#include "datasets/wrgbd.h"

namespace fs = std::filesystem;

namespace {

int g_failures = 0;

class Corpus {
 public:
  Corpus(const fs::path& root, const std::string& name) : dir_(root / name) {
    fs::create_directories(dir_);
  }
  void Add(const std::string& bytes) {
    char name[32];
    std::snprintf(name, sizeof(name), "seed_%03d", next_++);
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
  }
  // Adds the file at `path`, prefixed by `selector` when it is >= 0.
  void AddFile(const std::string& path, int selector = -1) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes{std::istreambuf_iterator<char>(in),
                      std::istreambuf_iterator<char>()};
    if (bytes.empty()) {
      std::fprintf(stderr, "make_fuzz_seeds: %s missing\n", path.c_str());
      ++g_failures;
      return;
    }
    if (selector >= 0) bytes.insert(bytes.begin(), static_cast<char>(selector));
    Add(bytes);
  }

 private:
  fs::path dir_;
  int next_ = 0;
};

void Check(const sg::Status& s) {
  if (!s.ok()) {
    std::fprintf(stderr, "make_fuzz_seeds: %s\n", s.ToString().c_str());
    ++g_failures;
  }
}

// A 6 x 4 frame: a tilted plane with one hole, varied colours.
sg::Frame SmallFrame(int width, int height) {
  sg::Frame f = sg::Frame::Allocate("seed", width, height);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      if (i == 5) continue;  // an invalid pixel
      const float z = 0.8f + 0.01f * u;
      f.points[i] = {(u - width / 2.0f) * z / 525, (v - height / 2.0f) * z / 525,
                     z};
      f.colors[i] = {static_cast<std::uint8_t>(40 * u),
                     static_cast<std::uint8_t>(60 * v), 200};
    }
  }
  return f;
}

void PcdSeeds(const fs::path& root, const fs::path& tmp) {
  Corpus c(root, "pcd_fuzzer");
  const sg::Frame organized = SmallFrame(6, 4);
  const sg::Frame row = SmallFrame(8, 1);
  sg::LabelImage labels(6, 4);
  for (std::size_t i = 0; i < labels.size(); ++i) labels[i] = i % 3 ? 11 : 1;
  for (auto enc : {sg::PcdEncoding::kAscii, sg::PcdEncoding::kBinary,
                   sg::PcdEncoding::kBinaryCompressed}) {
    for (auto color : {sg::PcdColorField::kRgba, sg::PcdColorField::kRgb}) {
      const std::string p = (tmp / "seed.pcd").string();
      Check(sg::WritePcd(p, organized, {enc, color}));
      c.AddFile(p);
    }
    const std::string p = (tmp / "seed.pcd").string();
    Check(sg::WritePcd(p, organized, enc, &labels));
    c.AddFile(p);
    Check(sg::WritePcd(p, row, enc));
    c.AddFile(p);
  }
}

void CornellSeeds(const fs::path& root) {
  Corpus c(root, "cornell_fuzzer");
  c.Add(std::string(1, '\0') +
        "253 319.7\n309 324\n307 350\n251 345.7\n"
        "266.8 316\n302 316\n302 333\n266.8 333\n");
  c.Add(std::string(1, '\0') + "NaN NaN\nNaN NaN\nNaN NaN\nNaN NaN\n");
  c.Add(std::string(1, '\0'));
  c.Add(std::string(1, '\1') +
        "# .PCD v.7 - Point Cloud Data file format\nFIELDS x y z rgb index\n"
        "SIZE 4 4 4 4 4\nTYPE F F F F U\nCOUNT 1 1 1 1 1\nWIDTH 3\nHEIGHT 1\n"
        "POINTS 3\nDATA ascii\n"
        "10.5 -20.25 700 4.2108e+06 70\n11 -20 701 4.2108e+06 71\n"
        "12 -19 702 4.2108e+06 135\n");
}

void ImageSeeds(const fs::path& root, const fs::path& tmp) {
  Corpus c(root, "image_fuzzer");
  sg::LabelImage labels(5, 4);
  for (std::size_t i = 0; i < labels.size(); ++i) labels[i] = i * 997 % 70000;
  const std::string png = (tmp / "labels.png").string();
  Check(sg::WriteLabelPng(png, labels));
  c.AddFile(png, 0);
  sg::DepthImage depth{5, 4, std::vector<float>(20, 0.75f)};
  depth.depth_m[3] = NAN;
  const std::string tiff = (tmp / "depthd.tiff").string();
  Check(sg::WriteDepthImage(tiff, depth, sg::DepthUnits::kMetres));
  c.AddFile(tiff, 1);
  const std::string dpng = (tmp / "depth.png").string();
  Check(sg::WriteDepthImage(dpng, depth, sg::DepthUnits::kMillimetres));
  c.AddFile(dpng, 2);
  const std::string rgb = (tmp / "rgb.png").string();
  Check(sg::WriteRgbPng(rgb, SmallFrame(5, 4)));
  c.AddFile(rgb, 3);
  sg::DepthMap map{"seed", 5, 4, std::vector<float>(20, 1.2f)};
  const std::string ctiff = (tmp / "cornelld.tiff").string();
  Check(sg::WriteCornellDepthTiff(ctiff, map));
  c.AddFile(ctiff, 4);
}

void WrgbdSeeds(const fs::path& root, const fs::path& tmp) {
  Corpus c(root, "wrgbd_fuzzer");
  const std::string mat = (tmp / "scene.mat").string();
  sg::WrgbdSceneBoxes boxes(3);
  boxes[0].push_back({"soda_can", 1, 10, 40, 20, 50});
  boxes[0].push_back({"bowl", 2, 100, 180, 300, 420});
  boxes[2].push_back({"cap", 4, 0, 479, 0, 639});
  Check(sg::WriteWrgbdBoxes(mat, boxes));
  c.AddFile(mat);
  Check(sg::WriteWrgbdBoxes(mat, sg::WrgbdSceneBoxes(1)));
  c.AddFile(mat);
}

void OptionSeeds(const fs::path& root) {
  Corpus c(root, "option_fuzzer");
  const std::string yaml(1, '\0');
  c.Add(yaml + "surfels.sigma_px: 7\nrefinement: annealing\n");
  c.Add(yaml + "surfels:\n  sigma_px: 5\n  comparator: {threshold: 0.5}\n"
               "refinement: {method: none}\ngrasping:\n  run: true\n");
  c.Add(yaml + "run_grasping: false\nnormals: {}\n");
  c.Add(yaml + "[1, 2, 3]\n");
  // `--set` arguments; the fuzzer also feeds the value to a key chosen by
  // the first byte, so every key is reached from these.
  for (const char* set :
       {"surfels.sigma_px=5", "refinement=annealing", "refinement=ceres",
        "run_grasping=false", "surfels.comparator.threshold=1e-3",
        "grouping.convexity.num_lines=12", "refinement.seed=18446744073709551615"}) {
    c.Add(std::string(1, '\1') + set);
  }
  c.Add(std::string(1, '\1') + "\x05" + "0.25");
}

// The experiment readers: every shipped config (selector 0), a result.json
// of each kind of frame (1) and the committed report's experiment.json
// files (2), all from the source tree or written out here.
void ExperimentSeeds(const fs::path& root) {
  Corpus c(root, "experiment_fuzzer");
  const fs::path source = SG_FUZZ_SOURCE_DIR;
  for (const char* config :
       {"fig6", "table1_wrgbd", "table2_osd", "table3_cornell",
        "ablation_refinement", "ablation_grouping"}) {
    c.AddFile((source / "experiments/configs" / config).string() + ".yaml", 0);
  }
  const std::string head =
      "{\n  \"format\": 1,\n  \"frame\": \"learn0\",\n  \"index\": 3,\n"
      "  \"category\": \"stacked\",\n  \"status\": \"ok\",\n"
      "  \"error\": \"\",\n  \"time_ms\": 41.250,\n  \"cpu_ms\": 40.125,\n"
      "  \"load_ms\": 3.500,\n  \"eval_ms\": 1.000,\n"
      "  \"stages_ms\": {\"normals\": 8.400, \"surfels\": 12.000},\n"
      "  \"segments\": 12,\n  \"objects\": 3,\n  \"grasps\": 2,\n";
  c.Add(std::string(1, '\1') + head +
        "  \"metrics\": {\"boundary_recall_3d\": 0.931, "
        "\"osd_object_precision\": 0.96, \"osd_object_gt_objects\": 3},\n"
        "  \"notes\": [\"a note\"],\n"
        "  \"osd_objects\": [{\"level\": \"part\", \"gt_label\": 2, "
        "\"segment\": 5, \"gt_pixels\": 1200, \"segment_pixels\": 1100, "
        "\"overlap_pixels\": 1000, \"precision\": 0.91, \"recall\": 0.83}],\n"
        "  \"wrgbd_boxes\": [{\"category\": \"bowl\", \"instance\": 2, "
        "\"best_iou\": 0.61, \"detected\": true}],\n"
        "  \"cornell\": {\"has_prediction\": true, \"center_distance_px\": 12.5, "
        "\"best_iou\": 0.3, \"point\": true, \"orientation\": false, "
        "\"rectangle\": false, \"object_id\": \"12\"}\n}\n");
  c.Add(std::string(1, '\1') +
        "{\"format\": 1, \"frame\": \"pcd0100\", \"index\": 0, "
        "\"status\": \"failed\", \"error\": \"no valid point\", "
        "\"metrics\": {\"cornell_point\": null}, \"cornell\": null}\n");
  for (const char* run : {"table1_wrgbd", "table3_cornell"}) {
    c.AddFile((source / "paper/report/provenance" / run / "experiment.json")
                  .string(),
              2);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_fuzz_seeds OUT_DIR\n");
    return 2;
  }
  const fs::path root = argv[1];
  const fs::path tmp = root / ".tmp";
  fs::remove_all(root);
  fs::create_directories(tmp);
  PcdSeeds(root, tmp);
  CornellSeeds(root);
  ImageSeeds(root, tmp);
  WrgbdSeeds(root, tmp);
  OptionSeeds(root);
  ExperimentSeeds(root);
  fs::remove_all(tmp);
  return g_failures == 0 ? 0 : 1;
}
