// The perception section of the schema (PerceptionParams): detector choice and block fusion.
#include "sim/scenario/fields.hpp"

namespace ab {

Table perceptionFields(PerceptionParams& p) {
  return {
      textField("perception.detector", p.detector),  // a registered name, checked after parsing
      componentParamsField("perception.params", p.params),
      intField("perception.min_blob_px", p.min_blob_px, closed(1, 1000000)),
      realField("perception.fuse_radius_m", p.fuse_radius_m, positive()),
      realField("perception.block_size_m", p.block_size_m, positive()),
      realField("perception.max_range_m", p.max_range_m, positive()),
  };
}

}  // namespace ab
