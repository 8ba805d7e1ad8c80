// libFuzzer harness: a trial-results file (experiments: ReadTrialLines -> ReadTrialLog, the JSON
// lines reader of trials.jsonl and of every stage log), then the typed trial records
// (ParsePairedTrialRecords) and ComputeSummary on what it accepted, as `grasp summarize` does.
//
// A rejection of the file must be an InputError naming the file; a rejection by the summary must
// be an InputError (it names the trial key, not the file): `grasp summarize` reports only those
// as bad input, so a raw JSON exception escaping ComputeSummary is a finding here.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <typeinfo>
#include <vector>

#include <nlohmann/json.hpp>

#include "batch/trial_log.h"
#include "fuzz_support.h"
#include "summary/summary.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = grasp::fuzz::WriteScratchFile(grasp::fuzz::AsText(data, size), ".trials.jsonl");
  std::vector<nlohmann::json> lines;
  if (!grasp::fuzz::AcceptsOrRejectsCleanly([&] { lines = grasp::cli::ReadTrialLines(path); },
                                            path.string())) {
    return 0;
  }
  try {
    (void)grasp::cli::ComputeSummary(grasp::cli::ParsePairedTrialRecords(lines), 0.5).dump();
  } catch (const grasp::InputError&) {
    // A clean rejection of a line's content.
  } catch (const std::exception& e) {
    grasp::fuzz::Finding(std::string("ComputeSummary: escaped ") + typeid(e).name() + ": " +
                         e.what());
  }
  return 0;
}
