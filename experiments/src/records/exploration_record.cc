#include "records/exploration_record.h"

#include <limits>
#include <set>

namespace grasp::cli {

void to_json(nlohmann::json& j, const ExplorationRecord& record) {
  j = nlohmann::json::object();
  WriteLineHeader(record.header, j);
  j["num_candidates"] = record.num_candidates;
  nlohmann::json grasps = nlohmann::json::array();
  for (const ExplorationGraspRecord& g : record.grasps) {
    grasps.push_back({{"X_WH", PoseRecordJson(g.X_WA)},
                      {"opening_m", g.opening_m},
                      {"grasp_type", ToString(g.grasp_type)},
                      {"wrist_travel_m", g.wrist_travel_m},
                      {"outcome", sim::ToString(g.outcome)}});
  }
  j["grasps"] = std::move(grasps);
}

ExplorationRecord ReadExplorationRecord(const nlohmann::json& line, const std::string& where) {
  const JsonField file(line, where);
  ExplorationRecord record;
  record.header = ReadLineHeader(file);
  const JsonField f(line, where + ": trial '" + record.header.key + "'");
  std::set<std::string> known(std::begin(kLineHeaderKeys), std::end(kLineHeaderKeys));
  known.insert({"num_candidates", "grasps"});
  f.OnlyKeys(known);
  if (record.header.status != "ok") return record;
  record.num_candidates =
      static_cast<std::size_t>(f.At("num_candidates").Integer(0, std::numeric_limits<int>::max()));
  for (const JsonField& g : f.At("grasps").Items()) {
    g.OnlyKeys({"X_WH", "opening_m", "grasp_type", "wrist_travel_m", "outcome"});
    ExplorationGraspRecord grasp;
    grasp.X_WA = ReadPose(g.At("X_WH"));
    grasp.opening_m = g.At("opening_m").Number();
    grasp.grasp_type = ReadGraspType(g.At("grasp_type"));
    grasp.wrist_travel_m = g.At("wrist_travel_m").Number();
    grasp.outcome = ReadGraspStatus(g.At("outcome"));
    record.grasps.push_back(grasp);
  }
  return record;
}

}  // namespace grasp::cli
