// grasps.json and report.json (results_io.h), written by hand: the formats
// are small and fixed, and byte-stable output matters more than a JSON
// library's convenience.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "experiments/option_set.h"
#include "experiments/results_io.h"

namespace sg::experiments {
namespace {

constexpr int kMetres = 6;
constexpr int kPixels = 3;
constexpr int kMs = 3;

template <typename Vec>
std::string JsonVector(const Vec& v, int decimals) {
  std::string out = "[";
  for (int i = 0; i < v.size(); ++i) {
    out += (i ? ", " : "") + JsonNumber(v[i], decimals);
  }
  return out + "]";
}

std::string GraspJson(const Grasp& g, const std::string& pad) {
  std::ostringstream o;
  const std::string in = pad + "  ";
  o << pad << "{\n";
  o << in << "\"object\": " << g.object << ",\n";
  o << in << "\"surfel\": " << g.surfel << ",\n";
  o << in << "\"score\": " << JsonNumber(g.score, kMetres) << ",\n";
  o << in << "\"p_g\": " << JsonVector(g.p_g, kMetres) << ",\n";
  o << in << "\"q_g\": " << JsonVector(g.q_g, kMetres) << ",\n";
  o << in << "\"approach_point\": " << JsonVector(g.approach_point_m, kMetres)
    << ",\n";
  o << in << "\"approach_dir\": " << JsonVector(g.approach_dir, kMetres)
    << ",\n";
  o << in << "\"width_m\": " << JsonNumber(g.width_m, kMetres) << ",\n";
  o << in
    << "\"pregrasp_opening_m\": " << JsonNumber(g.pregrasp_opening_m, kMetres)
    << ",\n";
  const Eigen::Matrix4f t = g.T_camera_gripper.matrix();
  o << in << "\"T_camera_gripper\": [";
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      o << (r || c ? ", " : "") << JsonNumber(t(r, c), kMetres);
    }
  }
  o << "],\n";
  o << in << "\"pixel_g\": " << JsonVector(g.pixel_g, kPixels) << ",\n";
  o << in << "\"pixel_q\": " << JsonVector(g.pixel_q, kPixels) << ",\n";
  o << in << "\"rect_px\": [";
  for (int k = 0; k < 4; ++k)
    o << (k ? ", " : "") << JsonVector(g.rect_px[k], kPixels);
  o << "]\n" << pad << "}";
  return o.str();
}

std::string JsonList(const std::vector<double>& v, int decimals) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + JsonNumber(v[i], decimals);
  return out + "]";
}

// The refinement's cost per iteration (annealing: C(S) of Eq. 7) or per
// round (ceres: E), its termination and diagnostics, on one line.
std::string RefinementJson(const RefinementSummary& r) {
  std::ostringstream o;
  o << "{\"refiner\": " << JsonString(r.refiner)
    << ", \"termination\": " << JsonString(r.termination)
    << ", \"initial_cost\": " << JsonNumber(r.initial_cost, kMetres)
    << ", \"final_cost\": " << JsonNumber(r.final_cost, kMetres)
    << ", \"iterations\": " << r.iterations << ", \"accepted\": " << r.accepted
    << ", \"cost_history\": " << JsonList(r.cost_history, kMetres)
    << ", \"iteration_ms\": " << JsonList(r.iteration_ms, kMs) << ", \"diagnostics\": [";
  for (std::size_t i = 0; i < r.diagnostics.size(); ++i) {
    o << (i ? ", " : "") << JsonString(r.diagnostics[i]);
  }
  o << "]}";
  return o.str();
}

// The noise-adaptive normal window's coefficient and where it came from:
// "option" (normals.axial_noise_per_m), "estimate" (this frame's), or
// "fallback" (estimate asked for but not possible: the option's value).
std::string NormalsNoiseJson(const PipelineResult& r) {
  const auto& e = r.depth_noise;
  std::ostringstream o;
  o << "{\"axial_noise_per_m\": " << JsonNumber(r.normals_axial_noise_per_m, 9)
    << ", \"source\": " << JsonString(!e ? "option" : (e->ok ? "estimate" : "fallback"));
  if (e) {
    o << ", \"estimate_per_m\": " << JsonNumber(e->axial_noise_per_m, 9)
      << ", \"samples\": " << e->samples << ", \"candidates\": " << e->candidates
      << ", \"zero_fraction\": " << JsonNumber(e->zero_fraction, 4)
      << ", \"message\": " << JsonString(e->message);
  }
  o << "}";
  return o.str();
}

}  // namespace

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          out += buf;
        } else {
          out.push_back(ch);
        }
    }
  }
  return out + "\"";
}

std::string JsonNumber(double value, int decimals) {
  if (!std::isfinite(value)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, value);
  // "-0.000000" and "0.000000" are the same number; print it one way.
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos)
    s.erase(0, 1);
  return s;
}

std::string GraspsJson(const std::string& frame_id,
                       const std::vector<Grasp>& grasps) {
  std::ostringstream o;
  o << "{\n  \"frame\": " << JsonString(frame_id) << ",\n  \"grasps\": [";
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    o << (i ? ",\n" : "\n") << GraspJson(grasps[i], "    ");
  }
  o << (grasps.empty() ? "]\n}\n" : "\n  ]\n}\n");
  return o.str();
}

std::string ReportJson(const RunInfo& info, const PipelineResult& result) {
  const SegmentationResult& seg = result.segmentation;
  std::size_t support = 0;
  for (const ObjectHypothesis& h : seg.objects) support += h.is_support ? 1 : 0;
  std::ostringstream o;
  o << "{\n";
  o << "  \"method\": " << JsonString(info.method) << ",\n";
  o << "  \"input\": " << JsonString(info.input) << ",\n";
  o << "  \"frame\": " << JsonString(info.frame_id) << ",\n";
  o << "  \"stages_ms\": {";
  for (std::size_t i = 0; i < result.timings.size(); ++i) {
    o << (i ? ", " : "") << JsonString(result.timings[i].stage) << ": "
      << JsonNumber(result.timings[i].ms, kMs);
  }
  o << "},\n  \"stages_cpu_ms\": {";
  for (std::size_t i = 0; i < result.timings.size(); ++i) {
    o << (i ? ", " : "") << JsonString(result.timings[i].stage) << ": "
      << JsonNumber(result.timings[i].cpu_ms, kMs);
  }
  o << "},\n";
  o << "  \"total_ms\": " << JsonNumber(result.total_ms(), kMs) << ",\n";
  o << "  \"total_cpu_ms\": " << JsonNumber(result.total_cpu_ms(), kMs)
    << ",\n";
  o << "  \"surfels\": " << seg.surfels.size() << ",\n";
  o << "  \"objects\": " << seg.objects.size() << ",\n";
  o << "  \"support_objects\": " << support << ",\n";
  o << "  \"grasps\": " << result.grasps.size() << ",\n";
  o << "  \"segmentation_message\": " << JsonString(seg.message) << ",\n";
  o << "  \"grasp_message\": " << JsonString(result.grasp_message) << ",\n";
  o << "  \"summary\": " << JsonString(result.Summary()) << ",\n";
  o << "  \"refinement\": " << RefinementJson(result.refinement) << ",\n";
  // Only with the noise window on: the default report is unchanged.
  if (result.normals_axial_noise_per_m > 0 || result.depth_noise) {
    o << "  \"normals_noise\": " << NormalsNoiseJson(result) << ",\n";
  }
  o << "  \"options\": " << ResolvedOptionsJson(info.options, info.method, 2) << "\n";
  o << "}\n";
  return o.str();
}

}  // namespace sg::experiments
