// The Webots importer on hand-written .wbt worlds: one modelled on the reference project's store
// compared with the built-in grocery scenario, and small worlds for DEF/USE, hidden fields, nested
// transforms, Cabinet boards, reachability and syntax errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "robot/api/input_error.hpp"
#include "sim/scenario/load.hpp"
#include "webots/importer/webots_import.hpp"
#include "webots/importer/webots_parser.hpp"
#include "webots/importer/webots_yaml.hpp"

namespace ab {
namespace {

// A yellow 7 cm block as the reference project's world writes it (PBR base and emissive colour 1 1
// 0).
std::string block(double x, double y, double z, const std::string& rgb = "1 1 0") {
  return "Solid {\n  translation " + std::to_string(x) + " " + std::to_string(y) + " " +
         std::to_string(z) +
         "\n  children [\n    Shape {\n      appearance PBRAppearance { baseColor " + rgb +
         " emissiveColor " + rgb +
         " roughness 0.5 }\n      geometry Box { size 0.07 0.07 0.07 }\n    }\n"
         "  ]\n  name \"target\"\n  boundingObject Box { size 0.07 0.07 0.07 }\n"
         "  hidden linearVelocity_0 0 0 0\n}\n";
}

// One of the reference project's cabinets: back at (x, y), front facing yaw; 15 m + two 0.17 m
// columns, three 0.5 m rows, boards at the bottom of rows 2 and 3.
std::string cabinet(const std::string& name, double y, double yaw) {
  return "Cabinet {\n  translation 4 " + std::to_string(y) + " 0\n  rotation 0 0 1 " +
         std::to_string(yaw) + "\n  name \"" + name +
         "\"\n  depth 0.5\n  rowsHeights [\n    0.5, 0.5, 0.5\n  ]\n  columnsWidths [\n    15\n"
         "    0.17\n    0.17\n  ]\n  layout [\n    \"Shelf (1, 2, 3, 0)\"\n    \"Shelf (1, 3, 3, "
         "0)\"\n"
         "    \"Shelf (2, 1, 0, 3)\"\n  ]\n}\n";
}

std::string referenceStoreWorld() {
  const double half_pi = 1.5707963267948966;
  std::string w =
      "#VRML_SIM R2023a utf8\n\n"
      "EXTERNPROTO \"https://raw.githubusercontent.com/cyberbotics/webots/R2023a/projects/objects/"
      "backgrounds/protos/TexturedBackground.proto\"\n"
      "EXTERNPROTO \"https://raw.githubusercontent.com/cyberbotics/webots/R2023a/projects/objects/"
      "cabinet/protos/Cabinet.proto\"\n"
      "IMPORTABLE EXTERNPROTO \"../protos/Orange.proto\"\n\n"
      "WorldInfo {\n  info [ \"grocery store\" ]\n  basicTimeStep 32\n}\n"
      "Viewpoint {\n  orientation -0.2 0.1 0.97 2.3\n  position 10 -12 9\n}\n"
      "TexturedBackground {\n}\n"
      "Floor {\n  size 30 16.1\n  tileSize 1 1\n}\n"
      "Wall {\n  translation -15 0 0\n  size 0.5 16.1 7\n}\n"
      "Wall {\n  translation 14.5 0 0\n  name \"wall(1)\"\n  size 0.5 16.1 7\n}\n"
      // The long walls as the reference world wrote them: rotated quarter turns of a wall 29 m
      // along y.
      "Wall {\n  translation -0.25 7.57 0\n  rotation 0 0 1 " +
      std::to_string(half_pi) +
      "\n  name \"wall(2)\"\n  size 0.5 29 7\n}\n"
      "Wall {\n  translation -0.25 -8.05 0\n  rotation 0 0 -1 " +
      std::to_string(half_pi) + "\n  name \"wall(3)\"\n  size 0.5 29 7\n}\n";
  // Back-to-back pairs on y = 3.95, 0, -3.95 and single units against the long walls.
  w += cabinet("north_wall_unit", 7.54, -half_pi);
  w += cabinet("north_island_n", 3.95, half_pi) + cabinet("north_island_s", 3.95, -half_pi);
  w += cabinet("middle_island_n", 0, half_pi) + cabinet("middle_island_s", 0, -half_pi);
  w += cabinet("south_island_n", -3.95, half_pi) + cabinet("south_island_s", -3.95, -half_pi);
  w += cabinet("south_wall_unit", -7.54, half_pi);
  w += "Table {\n  translation -13.74 0 0\n  size 0.5 5 1\n}\n";
  const double blocks[13][3] = {
      {2.620, 3.589, 0.575},   {3.505, 3.589, 1.075},  {3.499, 7.169, 1.075},
      {-1.330, -4.053, 0.575}, {2.341, -3.533, 0.575}, {4.401, -3.533, 1.075},
      {-0.865, 0.361, 0.575},  {-2.773, 0.310, 0.575}, {0.777, 0.370, 0.575},
      {-2.665, 0.200, 1.075},  {-3.261, 3.630, 1.075}, {5.680, 7.160, 1.075},
      {11.547, -8.506, 0.035}};  // the last one: on the floor outside the south wall
  // The seventh and twelfth cubes are green in the reference project's file: distractors, not
  // targets.
  for (int i = 0; i < 13; ++i)
    w += block(blocks[i][0], blocks[i][1], blocks[i][2], i == 6 || i == 11 ? "0 1 0" : "1 1 0");
  // Distractors: a PROTO the importer does not model, and an amber box that is not yellow.
  w += "Orange {\n  translation -3 7.165 0.58\n}\n";
  w += "Solid {\n  translation -1.5 7.165 1.095\n  children [\n    Shape {\n      appearance "
       "PBRAppearance { baseColor 0.9 0.78 0.14 }\n      geometry Box { size 0.08 0.08 0.11 }\n"
       "    }\n  ]\n  name \"honey jar\"\n}\n";
  w += "TiagoSteel {\n  hidden position_0_0 0.0001\n  hidden rotation_5 0 0 1 0.1\n"
       "  translation -5 0 0.095\n  rotation 0 0 1 0\n  controller \"grocery\"\n"
       "  bodySlot [ Solid { children [ Shape { geometry Box { size 9 9 9 } } ] } ]\n}\n";
  return w;
}

TEST(WebotsSeedStore, MatchesTheBuiltinGroceryStore) {
  const WebotsImport in = importWebotsWorld(referenceStoreWorld(), "seed.wbt");
  const World grocery =
      loadScenarioText(std::string(builtinGroceryYaml()), "grocery.yaml").configs[0].world;
  const World& w = in.world;
  EXPECT_EQ(in.header, "#VRML_SIM R2023a utf8");
  EXPECT_EQ(in.externprotos, 3u);

  EXPECT_NEAR(w.floor_size_m[0], 30, 1e-12);
  EXPECT_NEAR(w.floor_size_m[1], 16.1, 1e-12);
  ASSERT_EQ(w.walls.size(), grocery.walls.size());
  for (std::size_t i = 0; i < w.walls.size(); ++i) {
    // A wall 29 m along its y turned a quarter is grocery's 29 m along x: compare footprints.
    const BoxObstacle &a = w.walls[i], &b = grocery.walls[i];
    const bool turned = std::abs(std::abs(a.yaw_rad) - std::numbers::pi / 2) < 1e-5;
    EXPECT_NEAR(a.center_m[0], b.center_m[0], 1e-9) << i;
    EXPECT_NEAR(a.center_m[1], b.center_m[1], 1e-9) << i;
    EXPECT_NEAR(turned ? a.size_m[1] : a.size_m[0], b.size_m[0], 1e-9) << i;
    EXPECT_NEAR(turned ? a.size_m[0] : a.size_m[1], b.size_m[1], 1e-9) << i;
    EXPECT_EQ(a.height_m, b.height_m) << i;
  }
  ASSERT_EQ(w.shelves.size(), grocery.shelves.size());
  for (std::size_t i = 0; i < w.shelves.size(); ++i) {
    const ShelfUnit &a = w.shelves[i], &b = grocery.shelves[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_NEAR(a.center_m[0], b.center_m[0], 1e-6) << a.name;
    EXPECT_NEAR(a.center_m[1], b.center_m[1], 1e-6) << a.name;
    // Cabinet.proto: width = columns 15 + 0.17 + 0.17 + two 0.03 outer sides; grocery.yaml
    // rounds the unit to the 15 m column.
    EXPECT_NEAR(a.size_m[0], 15.40, 1e-9) << a.name;
    EXPECT_NEAR(a.size_m[1], b.size_m[1], 1e-9) << a.name;
    EXPECT_NEAR(a.yaw_rad, b.yaw_rad, 1e-6) << a.name;
    EXPECT_NEAR(a.front_yaw_rad, b.front_yaw_rad, 1e-6) << a.name;
    EXPECT_NEAR(a.height_m, 1.56, 1e-9) << a.name;  // three 0.5 rows + two 0.03 frames
    ASSERT_EQ(a.board_heights_m.size(), 2u) << a.name;
    for (std::size_t k = 0; k < 2; ++k)
      EXPECT_NEAR(a.board_heights_m[k], b.board_heights_m[k], 1e-9) << a.name;
  }
  ASSERT_EQ(w.tables.size(), 1u);
  EXPECT_EQ(w.tables[0].center_m, grocery.tables[0].center_m);
  EXPECT_EQ(w.tables[0].size_m, grocery.tables[0].size_m);
  EXPECT_EQ(w.tables[0].height_m, grocery.tables[0].height_m);

  ASSERT_EQ(w.blocks.size(), grocery.blocks.size());
  for (std::size_t i = 0; i < w.blocks.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(w.blocks[i].center_m[k], grocery.blocks[i].center_m[k], 1e-6);
  ASSERT_EQ(in.unreachable.size(), 1u);
  EXPECT_EQ(in.unreachable[0].reason, "outside the walls");
  EXPECT_NEAR(in.unreachable[0].block.center_m[1], -8.506, 1e-9);

  // The two green cubes, the Orange PROTO (a 0.1 m sphere centred on its origin) and the amber
  // box; the robot's own boxes are not store objects.
  ASSERT_EQ(w.items.size(), 4u);
  EXPECT_EQ(w.items[0].kind, "target");
  EXPECT_EQ(w.items[0].color_rgb, (Vec3{0, 1, 0}));
  EXPECT_NEAR(w.items[1].center_m[0], 5.680, 1e-9);
  EXPECT_EQ(w.items[2].kind, "orange");
  EXPECT_NEAR(w.items[2].size_m[2], 0.1, 1e-12);
  EXPECT_NEAR(w.items[2].center_m[2], 0.58, 1e-12);
  EXPECT_EQ(w.items[3].kind, "honey jar");
  EXPECT_TRUE(in.has_robot);
  EXPECT_EQ(in.robot_type, "TiagoSteel");
  EXPECT_NEAR(in.robot_start.x_m, -5, 1e-12);
  EXPECT_NEAR(in.robot_start.y_m, 0, 1e-12);
  EXPECT_NEAR(in.robot_start.yaw_rad, 0, 1e-12);
  const std::map<std::string, int> skipped = {
      {"TexturedBackground", 1}, {"Viewpoint", 1}, {"WorldInfo", 1}};
  EXPECT_EQ(in.skipped, skipped);

  // The YAML loads and carries the same store.
  const std::string yaml = webotsScenarioYaml(in, "seed", "seed.wbt");
  const Scenario s = loadScenarioText(yaml, "seed.yaml").configs[0];
  EXPECT_EQ(s.world.blocks.size(), 10u);
  EXPECT_EQ(s.world.shelves.size(), 8u);
  EXPECT_NEAR(s.robot.start.x_m, -5, 1e-12);
  EXPECT_NE(yaml.find("outside the walls"), std::string::npos);
}

TEST(WebotsParser, ResolvesDefUseAndKeepsHiddenFieldsApart) {
  const WbtDocument doc = parseWbt(
      "#VRML_SIM R2022b utf8\nDEF BOX Solid { translation 1 2 3 hidden linearVelocity_0 4 5 6 }\n"
      "Group { children [ USE BOX, USE BOX ] }\n",
      "t.wbt");
  ASSERT_EQ(doc.roots.size(), 2u);
  EXPECT_EQ(doc.node_count, 2u);
  const WbtNode& box = *doc.roots[0];
  EXPECT_EQ(box.def, "BOX");
  ASSERT_NE(box.field("translation"), nullptr);
  EXPECT_EQ(box.field("translation")->numbers, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(box.field("linearVelocity_0"), nullptr);
  ASSERT_EQ(box.hidden_fields.size(), 1u);
  EXPECT_EQ(box.hidden_fields[0].value.numbers, (std::vector<double>{4, 5, 6}));
  const WbtValue* children = doc.roots[1]->field("children");
  ASSERT_EQ(children->nodes.size(), 2u);
  EXPECT_EQ(children->nodes[0], &box);
  EXPECT_EQ(children->nodes[1], &box);
}

TEST(WebotsImport, NestedTransformsComposeAndUseCopiesLandTwice) {
  // Pose at (1, 0, 0) turned +90 deg about z: its child at local (1, 0, 0.5) is at (1, 1, 0.5);
  // a Transform (R2022b name) inside a Group adds (0, 0, 0.1).
  const WebotsImport in = importWebotsWorld(
      "#VRML_SIM R2023b utf8\n"
      "Pose { translation 1 0 0 rotation 0 0 1 1.5707963267948966 children [\n"
      "  DEF B Solid { translation 1 0 0.5 children [ Shape { appearance PBRAppearance {\n"
      "    baseColor 0.2 0.3 0.9 } geometry Box { size 0.1 0.2 0.3 } } ] name \"can\" }\n"
      "  Group { children [ Transform { translation 0 0 0.1 children [ USE B ] } ] }\n"
      "] }\n",
      "n.wbt");
  ASSERT_EQ(in.world.items.size(), 2u);
  const Item& a = in.world.items[0];
  EXPECT_NEAR(a.center_m[0], 1, 1e-12);
  EXPECT_NEAR(a.center_m[1], 1, 1e-12);
  EXPECT_NEAR(a.center_m[2], 0.5, 1e-12);
  EXPECT_NEAR(a.size_m[0], 0.2, 1e-12);  // turned a quarter: x and y extents swap
  EXPECT_NEAR(a.size_m[1], 0.1, 1e-12);
  EXPECT_EQ(a.kind, "can");
  EXPECT_NEAR(in.world.items[1].center_m[2], 0.6, 1e-12);
  EXPECT_NEAR(in.world.items[1].center_m[1], 1, 1e-12);
}

TEST(WebotsImport, DefaultCabinetBoardsFollowTheProtoLayout) {
  // Cabinet.proto defaults: rows 0.24 0.2 0.2 0.4 0.4, frame 0.03, boards 0.02 at the bottoms
  // of rows 2..5: tops at 0.24+0.04, 0.44+0.04, 0.64+0.04, 1.04+0.04.
  const WebotsImport in = importWebotsWorld("Cabinet { translation 0 0 0.1 }\n", "c.wbt");
  ASSERT_EQ(in.world.shelves.size(), 1u);
  const ShelfUnit& u = in.world.shelves[0];
  const std::vector<double> boards = {0.38, 0.58, 0.78, 1.18};
  ASSERT_EQ(u.board_heights_m.size(), boards.size());
  for (std::size_t i = 0; i < boards.size(); ++i)
    EXPECT_NEAR(u.board_heights_m[i], boards[i], 1e-12);
  EXPECT_NEAR(u.size_m[0], 0.74 + 0.06, 1e-12);
  EXPECT_NEAR(u.center_m[0], 0.25, 1e-12);  // depth 0.5 in front of the back at x = 0
  EXPECT_NEAR(u.height_m, 1.44 + 0.06, 1e-12);
}

TEST(WebotsImport, TargetsOffTheBoardsOrTooHighAreUnreachable) {
  const WebotsImport in = importWebotsWorld(
      "Cabinet { rowsHeights [0.5 0.5 0.5 0.5] columnsWidths [2] layout [\"Shelf (1, 2, 1, 0)\" "
      "\"Shelf (1, 4, 1, 0)\"] }\n" +
          block(0.25, 0.0, 0.575) + block(0.8, 0.0, 0.575) + block(0.25, 0.0, 1.575) +
          block(3.0, 0.0, 0.035),
      "r.wbt");
  ASSERT_EQ(in.world.blocks.size(), 1u);
  ASSERT_EQ(in.unreachable.size(), 3u);
  // The unit's footprint is x 0..0.5 (depth), y -1.03..1.03; boards at 0.54 and 1.54 m.
  EXPECT_EQ(in.unreachable[0].reason, "not on a shelf board");  // in front of the unit
  EXPECT_NE(in.unreachable[1].reason.find("above the arm's reach"), std::string::npos);
  EXPECT_EQ(in.unreachable[2].reason, "not on a shelf board");
}

TEST(WebotsErrors, SyntaxErrorsNameTheLine) {
  const auto line_of = [](const std::string& text) {
    try {
      importWebotsWorld(text, "bad.wbt");
    } catch (const InputError& e) {
      return e.line();
    }
    return -1;
  };
  EXPECT_EQ(line_of("Solid {\n translation 1 2 3\n"), 3);  // missing '}'
  EXPECT_EQ(line_of("Group {\n children [\n USE X ] }"), 3);
  EXPECT_EQ(line_of("Solid {\n translation 1 nan 3 }"), 2);
  EXPECT_EQ(line_of("Solid { rotation 0 0 0 1 }"), 1);
  EXPECT_EQ(line_of("Wall { size 1 -2 3 }"), 1);
  std::string deep;
  for (int i = 0; i < 300; ++i) deep += "Group { children [ ";
  EXPECT_EQ(line_of(deep), 1);
  // DEF/USE doubling 40 times would be 2^40 instances: refused, not run.
  std::string bomb = "DEF A0 Solid { }\n";
  for (int i = 1; i <= 40; ++i)
    bomb += "DEF A" + std::to_string(i) + " Group { children [ USE A" + std::to_string(i - 1) +
            " USE A" + std::to_string(i - 1) + " ] }\n";
  EXPECT_GE(line_of(bomb), 1);
}

}  // namespace
}  // namespace ab
