// End-to-end: a Webots world written here goes through `aislebench import-webots` and then
// `aislebench run` on the imported file as it is, with no edits: the built-in autonomous pick
// mission explores it, maps the targets (not the green cubes or honey jars) and collects them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "batch/results/csv_reader.hpp"

namespace {

namespace fs = std::filesystem;

// The reference project's store as a Webots world in the older convention's converted form: walls
// turned with the y-up to z-up rotation and sized (length, height, thickness), Cabinets, the Table
// PROTO, the yellow targets and green cubes as Solids with bounding boxes, HoneyJar PROTOs and
// mesh cereal boxes with bounding boxes on the boards, the TIAGo at its start.
std::string storeWorld() {
  std::string w =
      "#VRML_SIM R2022b utf8\nWorldInfo { basicTimeStep 32 }\nViewpoint { position 0 0 30 }\n"
      "Floor { size 30 16.1 }\n";
  const auto wall = [](double x, double y, bool along_y, double length) {
    return "Wall { translation " + std::to_string(x) + " " + std::to_string(y) + " 0 rotation " +
           (along_y ? "-0.577 -0.577 -0.577 -2.094" : "1 0 0 1.5708") + " size " +
           std::to_string(length) + " 7 0.5 }\n";
  };
  w += wall(-15, 0, true, 16.1) + wall(14.5, 0, true, 16.1) + wall(-0.25, 7.57, false, 29) +
       wall(-0.25, -8.05, false, 29);
  const auto cabinet = [](double y, double yaw) {
    return "Cabinet { translation 4 " + std::to_string(y) + " 0 rotation 0 0 1 " +
           std::to_string(yaw) +
           " depth 0.5 rowsHeights [0.5 0.5 0.5] columnsWidths [15 0.17 0.17] "
           "layout [\"Shelf (1, 2, 3, 0)\" \"Shelf (1, 3, 3, 0)\"] }\n";
  };
  const double q = 1.5707963267948966;
  w += cabinet(7.54, -q) + cabinet(3.95, q) + cabinet(3.95, -q) + cabinet(0, q) + cabinet(0, -q) +
       cabinet(-3.95, q) + cabinet(-3.95, -q) + cabinet(-7.54, q);
  w += "Table { translation -13.74 0 0 size 0.5 5 1 }\n";
  const auto cube = [](double x, double y, double z, const char* rgb) {
    return "Solid { translation " + std::to_string(x) + " " + std::to_string(y) + " " +
           std::to_string(z) + " children [ Shape { appearance PBRAppearance { baseColor " + rgb +
           " emissiveColor " + rgb +
           " } geometry Box { size 0.07 0.07 0.07 } } ] name \"item\" boundingObject Box { size "
           "0.07 0.07 0.07 } }\n";
  };
  const double targets[10][3] = {{2.620, 3.589, 0.575},  {3.505, 3.589, 1.075},
                                 {3.499, 7.169, 1.075},  {-1.330, -4.053, 0.575},
                                 {2.341, -3.533, 0.575}, {4.401, -3.533, 1.075},
                                 {-2.773, 0.310, 0.575}, {0.777, 0.370, 0.575},
                                 {-2.665, 0.200, 1.075}, {-3.261, 3.630, 1.075}};
  for (const auto& t : targets) w += cube(t[0], t[1], t[2], "1 1 0");
  w += cube(-0.865, 0.361, 0.575, "0 1 0") + cube(5.680, 7.160, 1.075, "0 1 0");
  for (const double x : {-0.1, 0.26, 0.58, 0.91, 1.26})
    w += "HoneyJar { translation " + std::to_string(x) + " 3.63 0.54 }\n";
  for (const double x : {-2.35, -1.92, -1.45, -0.42})
    w += "Solid { translation " + std::to_string(x) +
         " 0.3 0.54 children [ Shape { appearance PBRAppearance { baseColorMap ImageTexture { "
         "url \"cereal.jpg\" } } geometry Mesh { url \"cereal.obj\" } } ] name \"cereal box\" "
         "boundingObject Pose { translation 0 0 0.15 children [ Box { size 0.08 0.2 0.3 } ] } }\n";
  w += "TiagoSteel { translation -5 0 0.095 rotation 0 0 1 0 controller \"<extern>\" }\n";
  return w;
}

TEST(E2eWebotsMission, ImportedWorldRunsTheMissionWithoutEdits) {
  const fs::path dir = fs::temp_directory_path() / ("ab_wbt_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path wbt = dir / "shop.wbt", yaml = dir / "shop.yaml", csv = dir / "shop.csv";
  std::ofstream(wbt) << storeWorld();
  const std::string tool = std::string("'") + AB_TOOL + "'";
  const std::string import =
      tool + " import-webots '" + wbt.string() + "' -o '" + yaml.string() + "' 2>/dev/null";
  ASSERT_EQ(std::system(import.c_str()), 0) << import;
  const std::string run =
      tool + " run '" + yaml.string() + "' -n 1 -j 1 -o '" + csv.string() + "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(run.c_str()), 0) << run;
  const ab::CsvTable t = ab::readCsvFile(csv.string());
  ASSERT_EQ(t.rows.size(), 1u);
  const auto& row = t.rows[0];
  auto num = [&](const char* name) { return std::stod(row[t.requireColumn(name)]); };
  EXPECT_EQ(row[t.requireColumn("status")], "ok");
  EXPECT_EQ(num("blocks_total"), 10.0);  // the green cubes are distractors
  EXPECT_GE(num("blocks_mapped"), 8.0);
  EXPECT_GE(num("blocks_collected"), 6.0);
  EXPECT_EQ(num("detections_fp"), 0.0);
  EXPECT_GE(num("plans"), 10.0);
  std::printf("imported world: %g of %g blocks collected, %g mapped\n", num("blocks_collected"),
              num("blocks_total"), num("blocks_mapped"));
  fs::remove_all(dir);
}

}  // namespace
