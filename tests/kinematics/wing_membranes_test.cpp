// The membrane occlusion test on a flat square of known geometry, and the bat's outlines.
#include "core/kinematics/wing_membranes.h"

#include <gtest/gtest.h>

#include "core/kinematics/skeleton_file.h"

namespace chiro::kinematics {
namespace {

// A 1 m square in the plane z = 0, seen from 2 m above its centre.
const std::vector<Eigen::Vector3d> kSquare = {{-0.5, -0.5, 0}, {0.5, -0.5, 0}, {0.5, 0.5, 0}, {-0.5, 0.5, 0}};
const Eigen::Vector3d kEye(0, 0, 2);

TEST(WingMembranes, ASquareHidesWhatLiesBelowItAndNothingElse) {
  EXPECT_TRUE(MembraneHides(kSquare, kEye, {0.1, 0.2, -0.1}));
  EXPECT_FALSE(MembraneHides(kSquare, kEye, {0.1, 0.2, 0.1}));   // between the eye and the square
  EXPECT_FALSE(MembraneHides(kSquare, kEye, {0.9, 0.2, -0.1}));  // below, but its ray passes outside the square
  // The ray to (0.55, 0, -0.2) crosses z = 0 at x = 0.55 * 2 / 2.2 = 0.5 - 1/22: just inside the edge.
  EXPECT_TRUE(MembraneHides(kSquare, kEye, {0.55, 0, -0.2}));
  EXPECT_FALSE(MembraneHides(kSquare, kEye, {0.6, 0, -0.2}));  // crosses at 0.545: just outside
}

TEST(WingMembranes, APointWithinTheMarginOfTheSurfaceIsNotHidden) {
  // Below the surface by 5 mm along a vertical ray: hidden with a 1 mm margin, not with the default 1 cm or 3 cm.
  const Eigen::Vector3d point(0, 0, -0.005);
  EXPECT_TRUE(MembraneHides(kSquare, kEye, point, 0.001));
  EXPECT_FALSE(MembraneHides(kSquare, kEye, point));
  EXPECT_FALSE(MembraneHides(kSquare, kEye, point, 0.03));
}

TEST(WingMembranes, TheBatHasAnOutlinePerWingAndItsMarkersKnowTheirSide) {
  const Skeleton& bat = BuiltinBat();
  for (const char* side : kWingSides) {
    const std::vector<Eigen::Index> outline = WingMembraneMarkers(bat, side);
    ASSERT_EQ(outline.size(), WingMembraneOutline(side).size()) << side;
    const int wrist = *bat.FindMarker(Sided("wrist", side));
    EXPECT_EQ(outline[2], wrist);
    EXPECT_TRUE(MarkerOnSide(bat, wrist, side));
  }
  EXPECT_FALSE(MarkerOnSide(bat, *bat.FindMarker("wrist_R"), "L"));
  EXPECT_FALSE(MarkerOnSide(bat, *bat.FindMarker("chest"), "R"));
}

}  // namespace
}  // namespace chiro::kinematics
