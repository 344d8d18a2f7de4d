// The ocean on screen's pure parts: round ticks and their labels, depth contours by marching
// squares, the water's colour by depth, and the orthographic pixel <-> world mapping.
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "viewer/contours.h"
#include "viewer/view_axes.h"
#include "viewer/views.h"
#include "viewer/water_view.h"

namespace glider::viewer {
namespace {

TEST(Ticks, StepsAreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(NiceStepAtLeast(0.3), 0.5);
  EXPECT_DOUBLE_EQ(NiceStepAtLeast(1), 1);
  EXPECT_DOUBLE_EQ(NiceStepAtLeast(1.01), 2);
  EXPECT_DOUBLE_EQ(NiceStepAtLeast(37), 50);
  EXPECT_DOUBLE_EQ(NiceStepAtLeast(501), 1000);
  EXPECT_EQ(NiceStepAtLeast(0), 0);
  EXPECT_EQ(NiceStepAtLeast(std::nan("")), 0);
}

TEST(Ticks, ValuesAreTheMultiplesInsideTheRange) {
  const std::vector<double> v = TickValues(-130, 260, 100);
  EXPECT_EQ(v, (std::vector<double>{-100, 0, 100, 200}));
  EXPECT_TRUE(TickValues(0, 1, 0).empty());
  EXPECT_TRUE(TickValues(0, 1e9, 1).empty());  // too many: none rather than a stall
}

TEST(Ticks, LabelsReadAsDistancesNeverExponents) {
  EXPECT_EQ(FormatTick(400), "400 m");
  EXPECT_EQ(FormatTick(1200), "1.2 km");
  EXPECT_EQ(FormatTick(-50), "-50 m");
  EXPECT_EQ(FormatTick(0), "0 m");
  EXPECT_EQ(FormatTick(-0.0), "0 m");
  EXPECT_EQ(FormatTick(20000), "20 km");
}

// a plane sloping down to the north: depth = 10 + y / 10
ValueGrid Slope(int n) {
  ValueGrid g;
  g.nrow = g.ncol = n;
  g.dx = g.dy = 10;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) g.v.push_back(10 + r * g.dy / 10);
  }
  return g;
}

TEST(Contours, ASlopeGivesStraightLinesAtTheirDepth) {
  const ValueGrid g = Slope(11);  // 10 m (south) to 20 m (north)
  const std::vector<double> levels = ContourLevels(10, 20, 5);
  ASSERT_EQ(levels, (std::vector<double>{12, 14, 16, 18}));
  const auto segments = ContourLines(g, levels);
  ASSERT_EQ(segments.size(), 4u * 10);  // each level crosses every column of cells once
  for (const ContourSegment& s : segments) {
    // depth level at y = (level - 10) * 10, running east-west
    EXPECT_NEAR(s.y0, (s.level - 10) * 10, 1e-9);
    EXPECT_NEAR(s.y1, (s.level - 10) * 10, 1e-9);
    EXPECT_NEAR(std::fabs(s.x1 - s.x0), 10, 1e-9);
  }
}

TEST(Contours, AHillIsAClosedRing) {
  ValueGrid g;
  g.nrow = g.ncol = 21;
  for (int r = 0; r < 21; ++r) {
    for (int c = 0; c < 21; ++c) g.v.push_back(std::hypot(r - 10.0, c - 10.0));
  }
  const auto segments = ContourLines(g, {5.5});
  ASSERT_GT(segments.size(), 20u);
  // every end is shared by exactly two segments: the ring closes
  std::multiset<std::pair<long, long>> ends;
  for (const ContourSegment& s : segments) {
    EXPECT_NEAR(std::hypot(s.x0 - 10, s.y0 - 10), 5.5, 0.3);
    ends.insert({std::lround(s.x0 * 1e6), std::lround(s.y0 * 1e6)});
    ends.insert({std::lround(s.x1 * 1e6), std::lround(s.y1 * 1e6)});
  }
  for (const auto& e : ends) EXPECT_EQ(ends.count(e), 2u);
}

TEST(Contours, MissingNodesAndFlatGridsGiveNothing) {
  ValueGrid g = Slope(3);
  g.v[4] = std::nan("");
  EXPECT_TRUE(ContourLines(g, {11}).empty());  // every cell touches the missing centre
  EXPECT_TRUE(ContourLevels(5, 5, 10).empty());
}

TEST(Water, DarkensWithDepthAndStaysDarkBelow200m) {
  const WaterLook surface = WaterAt(0), mid = WaterAt(50), deep = WaterAt(200);
  EXPECT_GT(surface.rgb[1], mid.rgb[1]);
  EXPECT_GT(mid.rgb[1], deep.rgb[1]);
  EXPECT_GT(deep.rgb[2], deep.rgb[0]);  // dark blue
  EXPECT_GT(surface.visibility_m, deep.visibility_m);
  EXPECT_EQ(WaterAt(1000).rgb[2], deep.rgb[2]);
  EXPECT_GT(WaterAt(-1).visibility_m, 1000);  // the air
}

TEST(Views, PixelAndWorldRoundTripInAnOrthographicView) {
  mjvGLCamera cam{};
  cam.orthographic = 1;
  cam.pos[0] = 10, cam.pos[1] = -9, cam.pos[2] = -50;  // looking north, up is up
  cam.forward[1] = 1;
  cam.up[2] = 1;
  cam.frustum_bottom = -60, cam.frustum_top = 60;
  const mjrRect rect = {100, 50, 400, 300};
  double p[3], px[2];
  PixelToWorld(cam, rect, 300, 200, 9, p);  // the centre
  EXPECT_NEAR(p[0], 10, 1e-9);
  EXPECT_NEAR(p[1], 0, 1e-9);
  EXPECT_NEAR(p[2], -50, 1e-9);
  const double q[3] = {30, 0, -80};  // 20 m east, 30 m down
  WorldToPixel(cam, rect, q, px);
  EXPECT_NEAR(px[0], 300 + 20 / 0.4, 1e-6);  // 120 m over 300 px
  EXPECT_NEAR(px[1], 200 - 30 / 0.4, 1e-6);
}

TEST(Views, TheXzPlaneIsNamedAndTurnedByItsRightwardDirection) {
  EXPECT_EQ(ViewName(View::kSideXZ, XzPlane::kNorth), "xz plane (north right, depth down)");
  EXPECT_EQ(ViewName(View::kSideXZ, XzPlane::kAlongTrack, -90),
            "xz plane (track, 270 deg right, depth down)");
  mjvCamera cam;
  SetupCamera(View::kSideXZ, 1, &cam, 0);  // north to the right: looking west
  EXPECT_DOUBLE_EQ(cam.azimuth, 180);
  SetupCamera(View::kSideXZ, 1, &cam, 90);  // east to the right: looking north
  EXPECT_DOUBLE_EQ(cam.azimuth, 90);
}

}  // namespace
}  // namespace glider::viewer
