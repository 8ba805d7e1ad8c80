#include "records/stage_line.h"

#include <limits>

namespace grasp::cli {

void WriteLineHeader(const LineHeader& header, nlohmann::json& line) {
  line["key"] = header.key;
  line["object"] = header.object;
  line["seed_index"] = header.seed_index;
  line["seed"] = header.seed;
  line["status"] = header.status;
  if (header.config_hash) line["config_hash"] = *header.config_hash;
}

LineHeader ReadLineHeader(const JsonField& line) {
  LineHeader header;
  header.key = line.At("key").String();
  header.object = line.At("object").String();
  header.seed_index =
      static_cast<int>(line.At("seed_index").Integer(0, std::numeric_limits<int>::max()));
  header.seed = line.At("seed").Unsigned();
  header.status = line.At("status").String();
  if (line.Has("config_hash")) header.config_hash = line.At("config_hash").String();
  return header;
}

sim::GraspStatus ReadGraspStatus(const JsonField& field) {
  const std::string name = field.String();
  for (const sim::GraspStatus s :
       {sim::GraspStatus::kStable, sim::GraspStatus::kSlipped, sim::GraspStatus::kDropped,
        sim::GraspStatus::kNoContact, sim::GraspStatus::kSimFault}) {
    if (sim::ToString(s) == name) return s;
  }
  field.Fail("unknown lift outcome '" + name + "'");
}

}  // namespace grasp::cli
