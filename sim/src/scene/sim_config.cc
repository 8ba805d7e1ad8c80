#include "grasp_sim/scene/sim_config.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/yaml_fields.h"
#include "grasp/common/random.h"

namespace grasp::sim {
namespace {

using internal::Field;
using internal::PositiveField;

PhysicsConfig ReadPhysics(const YAML::Node& n, const std::filesystem::path& file) {
  const std::string s = "physics";
  PhysicsConfig p;
  p.time_step_s = PositiveField(n, "time_step_s", file, s);
  p.solver_iterations = Field<int>(n, "solver_iterations", file, s);
  p.gravity_m_s2 = Field<double>(n, "gravity_m_s2", file, s);
  p.erp = PositiveField(n, "erp", file, s);
  p.mimic_erp = Field<double>(n, "mimic_erp", file, s);
  const auto half = Field<std::vector<double>>(n, "table_half_extents_m", file, s);
  if (half.size() != 3)
    throw InputError(file.string() + ": field 'physics.table_half_extents_m' needs 3 numbers");
  p.table_half_extents_m = Eigen::Vector3d(half[0], half[1], half[2]);
  p.table_friction = Field<double>(n, "table_friction", file, s);
  p.table_spinning_friction_m = Field<double>(n, "table_spinning_friction_m", file, s);
  p.object_rolling_friction_m = Field<double>(n, "object_rolling_friction_m", file, s);
  p.fault_max_speed_m_s = PositiveField(n, "fault_max_speed_m_s", file, s);
  p.fault_min_z_m = Field<double>(n, "fault_min_z_m", file, s);
  try {
    p.Validate();
  } catch (const InputError& e) {
    throw InputError(file.string() + ": " + e.what());
  }
  return p;
}

ExecutorConfig ReadExecutor(const YAML::Node& n, const std::filesystem::path& file) {
  const std::string s = "executor";
  ExecutorConfig e;
  e.pregrasp_distance_m = PositiveField(n, "pregrasp_distance_m", file, s);
  e.approach_speed_m_s = PositiveField(n, "approach_speed_m_s", file, s);
  e.hand_max_force_n = PositiveField(n, "hand_max_force_n", file, s);
  e.preshape_time_s = PositiveField(n, "preshape_time_s", file, s);
  e.close_timeout_s = PositiveField(n, "close_timeout_s", file, s);
  e.settle_time_s = PositiveField(n, "settle_time_s", file, s);
  e.lift_height_m = PositiveField(n, "lift_height_m", file, s);
  e.lift_speed_m_s = PositiveField(n, "lift_speed_m_s", file, s);
  e.hold_time_s = PositiveField(n, "hold_time_s", file, s);
  e.shake_amplitude_m = Field<double>(n, "shake_amplitude_m", file, s);
  e.shake_frequency_hz = PositiveField(n, "shake_frequency_hz", file, s);
  e.shake_cycles = Field<int>(n, "shake_cycles", file, s);
  if (e.shake_amplitude_m < 0 || e.shake_cycles < 0) {
    throw InputError(file.string() + ": executor.shake_amplitude_m and shake_cycles must be >= 0");
  }
  e.post_shake_time_s = PositiveField(n, "post_shake_time_s", file, s);
  e.success_max_displacement_m = PositiveField(n, "success_max_displacement_m", file, s);
  e.contact_distance_m = PositiveField(n, "contact_distance_m", file, s);
  e.adapt_speed_m_s = PositiveField(n, "adapt_speed_m_s", file, s);
  return e;
}

}  // namespace

SimConfig LoadSimConfig(const std::filesystem::path& file) {
  const YAML::Node root = internal::LoadYamlFile(file);
  if (!root["physics"]) throw InputError(file.string() + ": missing section 'physics'");
  if (!root["executor"]) throw InputError(file.string() + ": missing section 'executor'");
  SimConfig config;
  config.physics = ReadPhysics(root["physics"], file);
  config.executor = ReadExecutor(root["executor"], file);
  std::ifstream in(file, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx",
                static_cast<unsigned long long>(HashString(bytes.str())));
  config.hash = hex;
  return config;
}

}  // namespace grasp::sim
