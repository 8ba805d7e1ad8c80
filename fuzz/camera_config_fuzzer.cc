// libFuzzer harness: the camera config YAML (sim: LoadCameraConfig, through yaml-cpp).
// Every rejection must be an InputError (or std::invalid_argument) naming the file.

#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "grasp_sim/render/camera_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = grasp::fuzz::WriteScratchFile(grasp::fuzz::AsText(data, size), ".camera.yaml");
  grasp::fuzz::AcceptsOrRejectsCleanly([&] { (void)grasp::sim::LoadCameraConfig(path); },
                                       path.string());
  return 0;
}
