// Fuzzes the experiment runner's readers (experiments/): the experiment
// config YAML (ParseExperimentConfig), a frame's result.json as resume and
// merge read it back (ParseFrameRecord), and experiment.json as merge reads
// it (ReadExperimentJson). The first byte picks the reader. Any Status is
// fine; a crash, leak, hang or oversized allocation is a finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "experiments/experiment_config.h"
#include "experiments/experiment_outputs.h"
#include "experiments/frame_record.h"
#include "tests/fuzz/fuzz_support.h"

namespace ex = sg::experiments;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  switch (data[0] % 3) {
    case 0: {
      ex::ExperimentConfig config;
      (void)ex::ParseExperimentConfig(text, "fuzz.yaml", &config);
      break;
    }
    case 1: {
      ex::FrameRecord record;
      // A record that parses is written again as resume would rewrite the
      // derived files from it; that must not crash either.
      if (ex::ParseFrameRecord(text, "result.json", &record).ok()) {
        (void)ex::FrameRecordJson(record);
      }
      break;
    }
    default: {
      const std::string path =
          sg::fuzz::WriteInput(data + 1, size - 1, "experiment.json");
      std::string experiment;
      std::vector<ex::RunEntry> runs;
      ex::ExperimentMeta meta;
      (void)ex::ReadExperimentJson(path, &experiment, &runs, &meta);
      break;
    }
  }
  return 0;
}
