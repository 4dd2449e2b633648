// The object PROTO table and textured-object colours; see webots_objects.hpp. Sizes are the
// PROTOs' bounding objects or mesh extents (Webots R2022b object library, z up):
//   Orange, Apple  sphere of radius 0.05 centred on the origin
//   Can            0.062 x 0.122 m cylinder centred on the origin (its default translation
//                  lifts it 0.06 m)
//   BeerBottle     0.061 x 0.232 m, origin at the bottom;  WaterBottle 0.09 x 0.30 m, likewise
//   BiscuitBox     `size` 0.08 0.24 0.04, CerealBox `size` 0.08 0.2 0.3: boxes on their origin
//   JamJar, HoneyJar  0.097 x 0.116 m jars on their origin; HoneyJar `color` 0.839 0.573 0.106
//   PlasticCrate   `size` 0.6 0.6 0.6 on its origin, `color` 0.9 0.2 0.2
// Colours of the textured ones: recognitionColors of BiscuitBox (0.92, 0.76, 0.3), Can
// (0.667, 0, 0) and Apple (0.59, 0.75, 0.28); the Heineken bottle's green glass (0.1, 0.25, 0);
// orange peel (1, 0.5, 0.05); the cereal box's red front (0.8, 0.25, 0.1); red jam
// (0.55, 0.05, 0.12); the clear water bottle (0.85, 0.9, 0.95).
#include "webots/importer/webots_objects.hpp"

#include <array>
#include <cctype>

namespace ab {
namespace {

constexpr Vec3 kBeerGreen{0.1, 0.25, 0.0};
constexpr Vec3 kOrange{1.0, 0.5, 0.05};
constexpr Vec3 kApple{0.59, 0.75, 0.28};
constexpr Vec3 kCanRed{0.666667, 0.0, 0.0};
constexpr Vec3 kBiscuit{0.92, 0.76, 0.3};
constexpr Vec3 kCereal{0.8, 0.25, 0.1};
constexpr Vec3 kJam{0.55, 0.05, 0.12};
constexpr Vec3 kHoney{0.839216, 0.572549, 0.105882};
constexpr Vec3 kWater{0.85, 0.9, 0.95};
constexpr Vec3 kCrate{0.9, 0.2, 0.2};
constexpr Vec3 kGrey{0.6, 0.6, 0.6};

constexpr std::array<ProtoObject, 10> kProtos{{
    {"Orange", "orange", {0.1, 0.1, 0.1}, false, false, false, kOrange},
    {"Apple", "apple", {0.1, 0.1, 0.1}, false, false, false, kApple},
    {"Can", "can", {0.062, 0.062, 0.122}, false, false, false, kCanRed},
    {"BeerBottle", "beer bottle", {0.061, 0.061, 0.232}, true, false, false, kBeerGreen},
    {"WaterBottle", "water bottle", {0.09, 0.09, 0.3}, true, false, false, kWater},
    {"BiscuitBox", "biscuit box", {0.08, 0.24, 0.04}, true, true, false, kBiscuit},
    {"CerealBox", "cereal box", {0.08, 0.2, 0.3}, true, true, false, kCereal},
    {"JamJar", "jam jar", {0.097, 0.097, 0.116}, true, false, false, kJam},
    {"HoneyJar", "honey jar", {0.097, 0.097, 0.116}, true, false, true, kHoney},
    {"PlasticCrate", "plastic crate", {0.6, 0.6, 0.6}, true, true, true, kCrate},
}};

struct NamedColor {
  std::string_view word;
  Vec3 rgb;
};
// Longer words first where one contains another.
constexpr std::array<NamedColor, 10> kNamed{{{"beer", kBeerGreen},
                                             {"bottle", kWater},
                                             {"orange", kOrange},
                                             {"apple", kApple},
                                             {"biscuit", kBiscuit},
                                             {"cereal", kCereal},
                                             {"honey", kHoney},
                                             {"jam", kJam},
                                             {"crate", kCrate},
                                             {"can", kCanRed}}};

}  // namespace

const ProtoObject* findProtoObject(std::string_view type) {
  for (const ProtoObject& p : kProtos)
    if (p.type == type) return &p;
  return nullptr;
}

Vec3 texturedColor(std::string_view name) {
  std::string lower;
  for (const char c : name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  // Whole words only: "can" must not match "scanner".
  for (const NamedColor& n : kNamed) {
    for (std::size_t at = lower.find(n.word); at != std::string::npos;
         at = lower.find(n.word, at + 1)) {
      const std::size_t end = at + n.word.size();
      const bool starts = at == 0 || !std::isalpha(static_cast<unsigned char>(lower[at - 1]));
      const bool ends = end == lower.size() ||
                        !std::isalpha(static_cast<unsigned char>(lower[end])) || lower[end] == 's';
      if (starts && ends) return n.rgb;
    }
  }
  return kGrey;
}

std::string baseName(std::string_view name) {
  std::string s(name);
  if (!s.empty() && s.back() == ')') {
    const std::size_t open = s.rfind('(');
    if (open != std::string::npos && open + 2 < s.size()) {
      bool digits = true;
      for (std::size_t i = open + 1; i + 1 < s.size(); ++i)
        digits = digits && std::isdigit(static_cast<unsigned char>(s[i]));
      if (digits) s.erase(open);
    }
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '_')) s.pop_back();
  return s.empty() ? std::string(name) : s;
}

}  // namespace ab
