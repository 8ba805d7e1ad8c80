#include <iostream>

#include "commands.h"
#include "grasp_sim/world.h"

namespace grasp::cli {

void RegisterTrialCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("trial", "Run one simulated grasp and print a JSON line");
  cmd->callback([] {
    sim::World world;
    std::cout << "{\"status\":\"not_implemented\",\"time_step_s\":" << world.time_step_s() << "}\n";
  });
}

}  // namespace grasp::cli
