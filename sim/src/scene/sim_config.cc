#include "grasp_sim/scene/sim_config.h"

#include <cstdio>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp/common/random.h"
#include "grasp_sim/common/yaml_map.h"

namespace grasp::sim {
namespace {

PhysicsConfig ReadPhysics(YamlMap n) {
  PhysicsConfig p;
  p.time_step_s = n.GetPositive("time_step_s");
  p.solver_iterations = n.Get<int>("solver_iterations");
  p.articulated_warmstarting = n.Get<double>("articulated_warmstarting");
  p.gravity_m_s2 = n.Get<double>("gravity_m_s2");
  p.erp = n.GetPositive("erp");
  p.mimic_erp = n.Get<double>("mimic_erp");
  p.table_half_extents_m = n.GetVector3("table_half_extents_m");
  p.table_friction = n.Get<double>("table_friction");
  p.table_spinning_friction_m = n.Get<double>("table_spinning_friction_m");
  p.object_rolling_friction_m = n.Get<double>("object_rolling_friction_m");
  p.fault_max_speed_m_s = n.GetPositive("fault_max_speed_m_s");
  p.fault_min_z_m = n.Get<double>("fault_min_z_m");
  n.RejectUnknownKeys();
  try {
    p.Validate();
  } catch (const InputError& e) {
    throw InputError(n.source() + ": " + e.what());
  }
  return p;
}

ExecutorConfig ReadExecutor(YamlMap n) {
  ExecutorConfig e;
  e.pregrasp_distance_m = n.GetPositive("pregrasp_distance_m");
  e.approach_speed_m_s = n.GetPositive("approach_speed_m_s");
  e.hand_max_force_n = n.GetPositive("hand_max_force_n");
  e.preshape_time_s = n.GetPositive("preshape_time_s");
  e.close_timeout_s = n.GetPositive("close_timeout_s");
  e.settle_time_s = n.GetPositive("settle_time_s");
  e.lift_height_m = n.GetPositive("lift_height_m");
  e.lift_speed_m_s = n.GetPositive("lift_speed_m_s");
  e.hold_time_s = n.GetPositive("hold_time_s");
  e.hold_rest_window_s = n.Get<double>("hold_rest_window_s");
  e.hold_rest_speed_m_s = n.GetPositive("hold_rest_speed_m_s");
  e.hold_rest_angular_speed_rad_s = n.GetPositive("hold_rest_angular_speed_rad_s");
  if (!(e.hold_rest_window_s >= 0 && e.hold_rest_window_s <= e.hold_time_s)) {
    throw InputError(n.source() + ": executor.hold_rest_window_s must be in [0, hold_time_s]");
  }
  e.shake_amplitude_m = n.Get<double>("shake_amplitude_m");
  e.shake_frequency_hz = n.GetPositive("shake_frequency_hz");
  e.shake_cycles = n.Get<int>("shake_cycles");
  if (e.shake_amplitude_m < 0 || e.shake_cycles < 0) {
    throw InputError(n.source() + ": executor.shake_amplitude_m and shake_cycles must be >= 0");
  }
  e.post_shake_time_s = n.GetPositive("post_shake_time_s");
  e.success_max_displacement_m = n.GetPositive("success_max_displacement_m");
  e.contact_distance_m = n.GetPositive("contact_distance_m");
  e.adapt_speed_m_s = n.GetPositive("adapt_speed_m_s");
  n.RejectUnknownKeys();
  return e;
}

}  // namespace

SimConfig LoadSimConfig(const std::filesystem::path& file) {
  YamlMap root = YamlMap::LoadFile(file);
  SimConfig config;
  config.physics = ReadPhysics(root.Map("physics"));
  config.executor = ReadExecutor(root.Map("executor"));
  root.RejectUnknownKeys();
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx",
                static_cast<unsigned long long>(HashString(ReadWholeFile(file))));
  config.hash = hex;
  return config;
}

}  // namespace grasp::sim
