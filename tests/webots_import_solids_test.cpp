// The Webots importer on whole-world constructs, each on a small world written here: walls in
// the converted y-up convention, turned cabinets, tables (the PROTO and a Solid of legs), the
// object PROTOs a store uses, mesh Solids with bounding objects under Pose/Group/DEF/USE, and
// what is skipped, by type. Positions and sizes are the ones written in the world.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "robot/api/input_error.hpp"
#include "sim/scenario/load.hpp"
#include "webots/importer/webots_import.hpp"
#include "webots/importer/webots_yaml.hpp"

namespace ab {
namespace {

constexpr double kTol = 1e-9;

WebotsImport import(const std::string& body) {
  return importWebotsWorld("#VRML_SIM R2022b utf8\n" + body, "t.wbt");
}

TEST(WebotsWorlds, ConvertedRotationWallsAreThicknessThickAndHeightTall) {
  // Webots' y-up to z-up conversion: the wall's own x (length) lies along world y, its own y
  // (height) is up, its own z (thickness) lies along world x.
  const WebotsImport in = import(
      "Wall { translation -15 0 0 rotation -0.577 -0.577 -0.577 -2.094 size 16.1 7 0.5 }\n"
      "Wall { translation 0 7.57 0 rotation 0.577 0.577 0.577 2.094 name \"n\" size 29 7 0.5 }\n"
      "Solid { translation 0 -8.05 3.5 rotation -0.577 -0.577 -0.577 -2.094 children [ Shape {\n"
      "  geometry Box { size 29 7 0.5 } } ] name \"south\" boundingObject Box { size 29 7 0.5 } "
      "}\n");
  ASSERT_EQ(in.world.walls.size(), 2u);
  const BoxObstacle& w = in.world.walls[0];
  EXPECT_NEAR(w.center_m[0], -15, kTol);
  EXPECT_NEAR(w.center_m[1], 0, kTol);
  EXPECT_NEAR(w.size_m[0], 0.5, kTol);
  EXPECT_NEAR(w.size_m[1], 16.1, kTol);
  EXPECT_NEAR(w.height_m, 7, kTol);
  EXPECT_EQ(w.yaw_rad, 0.0);
  // The same turn written the other way round (axis and angle negated) is the same wall.
  EXPECT_NEAR(in.world.walls[1].size_m[1], 29, kTol);
  EXPECT_NEAR(in.world.walls[1].size_m[0], 0.5, kTol);
  // A Solid box wall turned the same way, centred 3.5 m up: an obstacle 0.5 m thick along y
  // (its own z), 29 m along x, 7 m tall.
  ASSERT_EQ(in.world.tables.size(), 1u);
  const BoxObstacle& s = in.world.tables[0];
  EXPECT_EQ(s.name, "south");
  EXPECT_NEAR(s.center_m[1], -8.05, kTol);
  EXPECT_NEAR(s.size_m[0], 0.5, kTol);
  EXPECT_NEAR(s.size_m[1], 29, kTol);
  EXPECT_NEAR(s.height_m, 7, kTol);
}

TEST(WebotsWorlds, TurnedCabinetKeepsItsFootprintAndBoards) {
  // Back at (2, 1), turned 30 degrees: the open front faces 30 degrees, the unit's long side
  // (its width, 2 + 0.06 m) runs at 120 degrees, i.e. -60 degrees as a line.
  const double yaw = std::numbers::pi / 6;
  const WebotsImport in =
      import("Cabinet { translation 2 1 0 rotation 0 0 1 " + std::to_string(yaw) +
             " depth 0.4 rowsHeights [0.5 0.5] columnsWidths [2] "
             "layout [\"Shelf (1, 2, 1, 0)\"] }\n");
  ASSERT_EQ(in.world.shelves.size(), 1u);
  const ShelfUnit& u = in.world.shelves[0];
  EXPECT_NEAR(u.center_m[0], 2 + 0.2 * std::cos(yaw), 1e-6);
  EXPECT_NEAR(u.center_m[1], 1 + 0.2 * std::sin(yaw), 1e-6);
  EXPECT_NEAR(u.size_m[0], 2.06, kTol);
  EXPECT_NEAR(u.size_m[1], 0.4, kTol);
  EXPECT_NEAR(u.front_yaw_rad, yaw, 1e-6);
  EXPECT_NEAR(u.yaw_rad, yaw - std::numbers::pi / 2, 1e-6);
  ASSERT_EQ(u.board_heights_m.size(), 1u);
  EXPECT_NEAR(u.board_heights_m[0], 0.5 + 0.03 + 0.01, kTol);
  // Tipped over, it is no shelf unit: skipped and said so.
  const WebotsImport tipped = import("Cabinet { rotation 1 0 0 1.5708 }\n");
  EXPECT_TRUE(tipped.world.shelves.empty());
  EXPECT_EQ(tipped.skipped.at("Cabinet (tilted)"), 1);
}

TEST(WebotsWorlds, TablesFromTheProtoAndFromASolidOfLegs) {
  const WebotsImport in = import(
      "Table { translation -13.74 0 0 rotation 0 0 1 1.5707963267948966 size 5 0.5 1 }\n"
      // A table as a Solid: a mesh top with a bounding box top and four Cylinder legs.
      "DEF LEG Pose { translation 0.7 0.35 0.35 children [ Cylinder { radius 0.03 height 0.7 } ] "
      "}\n"
      "Solid { translation 3 4 0 children [ Shape { geometry Mesh { url \"table.obj\" } } ]\n"
      "  name \"kitchen table\" boundingObject Group { children [\n"
      "    Pose { translation 0 0 0.72 children [ Box { size 1.6 0.8 0.04 } ] }\n"
      "    Pose { translation 0.7 0.35 0.35 children [ Cylinder { radius 0.03 height 0.7 } ] }\n"
      "    Pose { translation -0.7 -0.35 0.35 children [ Cylinder { radius 0.03 height 0.7 } ] }\n"
      "  ] } }\n");
  ASSERT_EQ(in.world.tables.size(), 2u);
  const BoxObstacle& t = in.world.tables[0];
  EXPECT_NEAR(t.center_m[0], -13.74, kTol);
  EXPECT_NEAR(t.size_m[0], 0.5, kTol);  // 5 m along its own x, turned a quarter: along y
  EXPECT_NEAR(t.size_m[1], 5, kTol);
  EXPECT_NEAR(t.height_m, 1, kTol);
  const BoxObstacle& k = in.world.tables[1];
  EXPECT_EQ(k.name, "kitchen table");
  EXPECT_NEAR(k.center_m[0], 3, kTol);
  EXPECT_NEAR(k.center_m[1], 4, kTol);
  EXPECT_NEAR(k.size_m[0], 1.6, kTol);
  EXPECT_NEAR(k.size_m[1], 0.8, kTol);
  EXPECT_NEAR(k.height_m, 0.74, kTol);
  EXPECT_EQ(in.skipped.at("Cylinder"), 1);  // the lone DEF LEG: geometry outside any Solid
}

TEST(WebotsWorlds, ObjectProtosHaveTheirDocumentedShapesAndColours) {
  const WebotsImport in = import(
      "HoneyJar { translation 1 2 0.54 }\n"
      "JamJar { translation 1.2 2 0.54 name \"jam jar(3)\" }\n"
      "CerealBox { translation 1.4 2 0.54 size 0.1 0.2 0.3 }\n"
      "BiscuitBox { translation 1.6 2 0.66 rotation 1 0 0 1.5707963267948966 }\n"
      "BeerBottle { translation 1.8 2 0.54 }\n"
      "Can { translation 2 2 0.601 }\n"
      "Orange { translation 2.2 2 0.59 }\n"
      "Apple { translation 2.4 2 0.59 }\n"
      "WaterBottle { translation 2.6 2 0.54 }\n"
      "PlasticCrate { translation 5 5 0 size 0.5 0.4 0.3 color 0 0 1 }\n");
  ASSERT_EQ(in.world.items.size(), 9u);
  const auto& it = in.world.items;
  EXPECT_EQ(it[0].kind, "honey jar");
  EXPECT_NEAR(it[0].center_m[2], 0.54 + 0.058, kTol);
  EXPECT_NEAR(it[0].color_rgb[1], 0.572549, 1e-9);
  EXPECT_FALSE(isTargetYellow(it[0].color_rgb));
  EXPECT_EQ(it[1].kind, "jam jar");
  EXPECT_NEAR(it[2].size_m[0], 0.1, kTol);  // the size field
  EXPECT_NEAR(it[2].center_m[2], 0.54 + 0.15, kTol);
  // The biscuit box stood on end by a quarter turn about x (as the reference project's store has
  // them, its origin 0.12 m above the board): its own y (0.24) is up, its own z (0.04, from the
  // origin) along -y.
  EXPECT_NEAR(it[3].size_m[2], 0.24, kTol);
  EXPECT_NEAR(it[3].size_m[1], 0.04, kTol);
  EXPECT_NEAR(it[3].center_m[1], 2 - 0.02, kTol);
  EXPECT_NEAR(it[3].center_m[2], 0.66, kTol);
  EXPECT_NEAR(it[4].size_m[2], 0.232, kTol);
  EXPECT_EQ(it[4].color_rgb, (Vec3{0.1, 0.25, 0.0}));
  EXPECT_NEAR(it[5].center_m[2], 0.601, kTol);  // a Can is centred on its origin
  EXPECT_NEAR(it[6].size_m[0], 0.1, kTol);
  EXPECT_EQ(it[8].kind, "water bottle");
  // The crate stands on the floor outside any shelf: an obstacle, coloured by its field.
  ASSERT_EQ(in.world.tables.size(), 1u);
  EXPECT_NEAR(in.world.tables[0].height_m, 0.3, kTol);
  EXPECT_NEAR(in.world.tables[0].size_m[0], 0.5, kTol);
  EXPECT_TRUE(in.skipped.empty());
}

TEST(WebotsWorlds, MeshSolidsUseTheirBoundingObjects) {
  const WebotsImport in = import(
      "Cabinet { translation 0 0 0 rowsHeights [0.5 0.5 0.5] columnsWidths [3] "
      "layout [\"Shelf (1, 2, 1, 0)\"] }\n"
      // A textured mesh jar: its bounding Cylinder under a Pose, its colour by its name.
      "DEF JAR Solid { translation 0.25 -1 0.54 children [ Shape { appearance PBRAppearance {\n"
      "  baseColorMap ImageTexture { url \"jam.jpg\" } } geometry Mesh { url \"jar.obj\" } } ]\n"
      "  name \"jam jar\" boundingObject Pose { translation 0 0 0.0575 children [\n"
      "    Shape { geometry Cylinder { radius 0.045 height 0.115 } } ] } }\n"
      "Pose { translation 0 0.3 0 children [ USE JAR ] }\n"
      // A yellow mesh cube with a Box bounding object (Material diffuseColor): a target.
      "Solid { translation 0.25 0.5 0.575 children [ Shape { appearance Appearance { material\n"
      "  Material { diffuseColor 0.95 0.9 0.1 } } geometry IndexedFaceSet { } } ]\n"
      "  name \"cube\" boundingObject DEF CUBE_BOUNDS Box { size 0.07 0.07 0.07 } }\n"
      // A honey-coloured cube is not yellow; a capsule; a sphere; a mesh bounding object.
      "Solid { translation 0.25 1 0.575 children [ Shape { appearance PBRAppearance { baseColor\n"
      "  0.839 0.573 0.106 } geometry Box { size 0.07 0.07 0.07 } } ] name \"amber\"\n"
      "  boundingObject USE CUBE_BOUNDS }\n"
      "Solid { translation 0.25 1.3 0.6 name \"pill\" boundingObject Capsule { radius 0.02 "
      "height 0.1 } }\n"
      "Solid { translation 0.25 -1.3 0.64 name \"ball\" boundingObject Sphere { radius 0.1 } }\n"
      "Solid { translation 9 9 0 name \"statue\" boundingObject Mesh { url \"s.obj\" } }\n");
  ASSERT_EQ(in.world.blocks.size(), 1u);
  EXPECT_NEAR(in.world.blocks[0].center_m[1], 0.5, kTol);
  EXPECT_NEAR(in.world.blocks[0].size_m, 0.07, kTol);
  const auto& it = in.world.items;
  ASSERT_EQ(it.size(), 5u);
  for (int k : {0, 1}) {
    EXPECT_EQ(it[k].kind, "jam jar");
    EXPECT_NEAR(it[k].center_m[2], 0.54 + 0.0575, kTol);
    EXPECT_NEAR(it[k].size_m[0], 0.09, kTol);
    EXPECT_NEAR(it[k].size_m[2], 0.115, kTol);
    EXPECT_EQ(it[k].color_rgb, (Vec3{0.55, 0.05, 0.12}));  // textured: jam red by name
  }
  EXPECT_NEAR(it[1].center_m[1], -0.7, kTol);  // the USE copy, 0.3 m along y
  EXPECT_EQ(it[2].kind, "amber");
  EXPECT_NEAR(it[3].size_m[2], 0.14, kTol);  // capsule: height + two radii
  EXPECT_NEAR(it[4].size_m[0], 0.2, kTol);
  EXPECT_EQ(in.skipped.at("Mesh (in a boundingObject)"), 1);
  EXPECT_EQ(in.skipped.size(), 1u);
  // The YAML loads and says what was skipped, by type.
  const std::string yaml = webotsScenarioYaml(in, "t", "t.wbt");
  EXPECT_NE(yaml.find("Mesh (in a boundingObject) x1"), std::string::npos) << yaml;
  EXPECT_NO_THROW(loadScenarioText(yaml, "t.yaml"));
}

TEST(WebotsWorlds, TransformsThatOverflowAreBadInput) {
  // Each translation is finite; their sum is not. An error naming the line, not inf in the YAML.
  const std::string w =
      "Pose { translation 1e308 0 0 children [\n"
      "  Pose { translation 1e308 0 0 children [ Solid { boundingObject Box { } } ] } ] }\n";
  try {
    import(w);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);  // the Solid (line 1 is the header)
  }
}

TEST(WebotsWorlds, TheRobotStandsOnTheFloor) {
  // A robot off the floor is bad input naming its line.
  try {
    import("Floor { size 4 4 }\nTiagoSteel { translation 3 0 0.095 }\n");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
  }
  // Without a Floor node the floor spans what was imported, 1 m around; without a robot the
  // start is the floor's centre, so the written scenario loads.
  const WebotsImport in = import(
      "Wall { translation 20 0 0 size 0.2 6 2 }\n"
      "Wall { translation 30 0 0 size 0.2 6 2 }\n");
  EXPECT_NEAR(in.world.floor_center_m[0], 25, kTol);
  EXPECT_NEAR(in.world.floor_size_m[0], 10.2 + 2, kTol);
  EXPECT_NEAR(in.world.floor_size_m[1], 6 + 2, kTol);
  EXPECT_NEAR(in.robot_start.x_m, 25, kTol);
  EXPECT_NO_THROW(loadScenarioText(webotsScenarioYaml(in, "t", "t.wbt"), "t.yaml"));
}

}  // namespace
}  // namespace ab
