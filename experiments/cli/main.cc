// surfelgrasp: model-free segmentation and grasp selection of unknown stacked
// objects (Asif, Bennamoun & Sohel, ECCV 2014). Exit codes: 0 success,
// 1 failure (message on stderr), 2 usage error.
#include <cstdio>
#include <exception>
#include <iostream>

#include "algorithms/core/version.h"
#include "algorithms/pipeline.h"
#include "datasets/pcl_console.h"
#include "experiments/cli/commands.h"

namespace sg::cli {

int Fail(const std::string& message) {
  std::string line = message;
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::fprintf(stderr, "error: %s\n", line.c_str());
  return 1;
}

}  // namespace sg::cli

int main(int argc, char** argv) {
  sg::QuietPclConsole();  // one line on stderr per failure, not PCL's chatter
  sg::KeepFreedMemoryForReuse();  // frame after frame without re-faulting
  CLI::App app{
      "surfelgrasp: model-free segmentation and grasp selection of unknown "
      "stacked objects from single organized RGB-D frames.",
      "surfelgrasp"};
  app.set_version_flag("--version", std::string("surfelgrasp ") + sg::kVersion);
  app.require_subcommand(1);
  int exit_code = 0;  // set by the subcommands' callbacks
  sg::cli::AddInfoCommand(&app, &exit_code);
  sg::cli::AddDemoCommand(&app, &exit_code);
  sg::cli::AddProcessCommand(&app, &exit_code);
  sg::cli::AddSynthCommand(&app, &exit_code);
  sg::cli::AddExperimentCommand(&app, &exit_code);
  sg::cli::AddMergeCommand(&app, &exit_code);
  sg::cli::AddReportCommand(&app, &exit_code);
  sg::cli::AddReproduceCommand(&app, &exit_code);
  sg::cli::AddStreamCommand(&app, &exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, version or the usage error
    return code == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    return sg::cli::Fail(e.what());
  }
  return exit_code;
}
