// The arm section of the schema (ArmParams).
#include "core/scenario/fields.hpp"

namespace ab {

Table armFields(ArmParams& a) {
  return {
      enumField("arm.strategy", a.strategy, {{"preset", ArmStrategy::Preset}, {"ik", ArmStrategy::Ik}}),
  };
}

}  // namespace ab
