// The plate sizes Gmsh can mesh (src/fdem/io/plate_size.hpp, issue 13
// item 8): `--set geometry.width=1e-12` (or height; 1e-20, 5e-324) aborted
// fdem inside Gmsh's mesher with exit 134, on run and on mesh. Such a plate
// is now refused with exit 2 naming the key, before Gmsh is called; and
// `fdem mesh` refuses a plate above limits.max_elements, as `fdem run` does.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fdem/io/case.hpp"
#include "fdem/io/plate_size.hpp"
#include "support/expect_input_error.hpp"
#include "support/run_fdem.hpp"

namespace {

using fdem::check_plate_size;
using fdem::GeometrySpec;
using fdem::test::expect_input_error;

const std::string kPlate = std::string(FDEM_TEST_DATA) + "/small_plate.toml";

GeometrySpec plate(double width, double height, double mesh_size) {
  GeometrySpec g;
  g.width = width;
  g.height = height;
  g.mesh_size = mesh_size;
  return g;
}

TEST(PlateSize, ASideBelowTheMeshSizeIsRefusedNamingIt) {
  for (double side : {1e-12, 1e-20, 5e-324, 0.4e-3}) {
    expect_input_error([&] { check_plate_size(plate(side, 50e-3, 0.48e-3)); }, "geometry.width: ");
    expect_input_error([&] { check_plate_size(plate(25e-3, side, 0.48e-3)); }, "geometry.height: ");
  }
  expect_input_error([] { check_plate_size(plate(1e-12, 50e-3, 0.48e-3)); },
                     "is less than geometry.mesh_size");
}

TEST(PlateSize, SizesOutsideGmshsRangeAreRefused) {
  expect_input_error([] { check_plate_size(plate(1e-300, 1e-300, 1e-301)); },
                     "geometry.width: 1e-300 m is outside");
  expect_input_error([] { check_plate_size(plate(1e300, 1e300, 1e299)); },
                     "geometry.width: 1e+300 m is outside");
  expect_input_error([] { check_plate_size(plate(1e-3, 1e4, 1e-3)); },
                     "geometry.width: 0.001 m is too narrow");
  expect_input_error([] { check_plate_size(plate(1, 1, 1e-7)); }, "geometry.mesh_size");
  expect_input_error([] { check_plate_size(plate(1, std::nan(""), 0.1)); }, "geometry.height");
}

TEST(PlateSize, PlatesThatMeshPass) {
  check_plate_size(GeometrySpec{});  // the paper's plate
  check_plate_size(plate(4e-3, 8e-3, 1e-3));
  check_plate_size(plate(1e-3, 1e-3, 1e-3));  // one element across
  check_plate_size(plate(1e-9, 1e-9, 1e-10));
  check_plate_size(plate(1e9, 1e9, 1e8));
  check_plate_size(plate(1e-3, 5e2, 1e-3));  // 5e5 times longer than wide
}

TEST(PlateSizeCli, ATinyWidthOrHeightExitsTwoNamingTheKey) {
  const std::string out = fdem::test::scratch_dir("fdem_plate_size").string();
  for (const char* key : {"geometry.width", "geometry.height"})
    for (const char* value : {"1e-12", "1e-20", "5e-324"})
      for (const std::string command : {"run", "mesh"}) {
        const std::string args = command + " " + kPlate + " --set " + key + "=" + value +
                                 (command == "run" ? " --quiet -o " + out : "");
        const fdem::test::Result r = fdem::test::fdem_bounded(args);
        EXPECT_EQ(r.status, 2) << args << ": " << r.err;
        EXPECT_NE(r.err.find(std::string(key) + ": "), std::string::npos) << args << ": " << r.err;
      }
}

TEST(PlateSizeCli, MeshRefusesAPlateAboveTheElementLimit) {
  // About 7e7 elements: Gmsh would mesh for minutes and gigabytes.
  const fdem::test::Result r =
      fdem::test::fdem_bounded("mesh " + kPlate + " --set geometry.mesh_size=1e-6");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("limits.max_elements"), std::string::npos) << r.err;
}

}  // namespace
