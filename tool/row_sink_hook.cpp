// The test builds' row sink wrapper; see row_sink_hook.hpp.
#include "tool/row_sink_hook.hpp"

namespace ab::cli {

RowSinkWrapper test_row_sink_wrapper = nullptr;

}  // namespace ab::cli
