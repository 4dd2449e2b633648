// The robot's arm software (arm.*): how it finds grasp configurations (the seed's joint presets
// or inverse kinematics).
#pragma once

namespace ab {

enum class ArmStrategy { Preset, Ik };

struct ArmParams {
  ArmStrategy strategy = ArmStrategy::Preset;
};

}  // namespace ab
