# Build-time script: writes a C++ source that holds the bytes of INPUT as an array, so the tool
# carries scenarios/grocery.yaml without reading it at run time. Usage: cmake -DINPUT= -DOUTPUT= -P
file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" hex_length)
math(EXPR byte_count "${hex_length} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
# Break the array into lines of 16 bytes so compilers and diffs stay happy.
string(REGEX REPLACE "((0x[0-9a-f][0-9a-f],){16})" "\\1\n    " bytes "${bytes}")
file(WRITE "${OUTPUT}.tmp"
"// Generated from scenarios/grocery.yaml by sim/scenario/embed_text.cmake; do not edit.
#include <string_view>

#include \"sim/scenario/load.hpp\"

namespace ab {
namespace {
constexpr unsigned char kGroceryYaml[] = {
    ${bytes}0x00};
}  // namespace

std::string_view builtinGroceryYaml() {
  return {reinterpret_cast<const char*>(kGroceryYaml), ${byte_count}};
}

}  // namespace ab
")
# Only touch OUTPUT when the text changed, so an unchanged file does not trigger a rebuild.
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
