// libFuzzer harness: the PNG reader (sim: ReadPng, through libpng's simplified API).
// Every rejection must be an InputError naming the file; an accepted image must hold exactly
// 3 bytes per pixel.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "grasp_sim/render/png_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = grasp::fuzz::WriteScratchFile(grasp::fuzz::AsText(data, size), ".png");
  grasp::sim::RgbImage image;
  if (grasp::fuzz::AcceptsOrRejectsCleanly([&] { image = grasp::sim::ReadPng(path); },
                                           path.string())) {
    grasp::fuzz::Check(image.width > 0 && image.height > 0 &&
                           image.data.size() == 3 * static_cast<std::size_t>(image.width) *
                                                    static_cast<std::size_t>(image.height),
                       "ReadPng: inconsistent image " + std::to_string(image.width) + " x " +
                           std::to_string(image.height));
  }
  return 0;
}
