// viewer/geo_map: local <-> lat/lon, the map sidecar, scale-bar helpers, the shipped map's
// pixels (decoded by MuJoCo), and the map in a model (same physics, clear errors).
#include "viewer/geo_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "sim/glider_model.h"
#include "test_util.h"

namespace glider::viewer {
namespace {

using testing::MujocoTest;
using testing::SourcePath;

// the colours maps/make_map.py paints (maps/README.md)
constexpr unsigned char kLand[3] = {0xe8, 0xdc, 0xb5};
constexpr unsigned char kSea[3] = {0x9c, 0xc3, 0xe6};

// a file in this test's own scratch folder
std::string TempPath(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "geo_map_test";
  std::filesystem::create_directories(dir);
  return dir + "/" + name;
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = TempPath(name);
  std::ofstream(path) << text;
  return path;
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// ---- geo maths

TEST(GeoTest, OneDegreeAt28North) {
  const GeoOrigin o{28.0, -88.0};
  double e, n;
  LatLonToLocal(o, {29.0, -88.0}, &e, &n);
  EXPECT_NEAR(e, 0.0, 1e-9);
  EXPECT_NEAR(n, 110.8e3, 0.1e3);  // 1 deg of latitude at 28 N is about 110.8 km
  // M(28) = a (1 - e^2) / (1 - e^2 sin^2 28)^1.5 = 6 349 487 m; pi/180 of it 110 819.5 m
  EXPECT_NEAR(n, 110819.5, 1.0);
  LatLonToLocal(o, {28.0, -87.0}, &e, &n);
  // N(28) cos(28) pi / 180 = 6 382 848 m x 0.882948 x pi / 180 = 98 362 m
  EXPECT_NEAR(e, 98362.0, 1.0);
  EXPECT_NEAR(n, 0.0, 1e-9);
}

TEST(GeoTest, RadiiAtEquatorAndPole) {
  EXPECT_NEAR(PrimeVerticalRadius(0), 6378137.0, 1e-6);
  EXPECT_NEAR(MeridianRadius(0), 6335439.327, 1e-3);  // a (1 - e^2)
  EXPECT_NEAR(MeridianRadius(90), 6399593.626, 1e-3);  // a / sqrt(1 - e^2) = a^2 / b
  EXPECT_NEAR(PrimeVerticalRadius(90), 6399593.626, 1e-3);
}

TEST(GeoTest, DirectionsAreEnu) {
  const GeoOrigin o{25.0, -95.0};
  const LatLon ne = LocalToLatLon(o, 1000.0, 2000.0);
  EXPECT_GT(ne.lat_deg, o.lat_deg);  // north is +y
  EXPECT_GT(ne.lon_deg, o.lon_deg);  // east is +x
  const LatLon at = LocalToLatLon(o, 0, 0);
  EXPECT_DOUBLE_EQ(at.lat_deg, 25.0);
  EXPECT_DOUBLE_EQ(at.lon_deg, -95.0);
}

TEST(GeoTest, RoundTrip) {
  for (const GeoOrigin o : {GeoOrigin{25.0, -95.0}, GeoOrigin{-40.5, 170.2}, GeoOrigin{0, 0},
                            GeoOrigin{61.2, 5.3}}) {
    for (double e : {-150e3, -1.0, 0.0, 3.3, 80e3}) {
      for (double n : {-90e3, 0.0, 12.5, 200e3}) {
        const LatLon p = LocalToLatLon(o, e, n);
        double e2, n2;
        LatLonToLocal(o, p, &e2, &n2);
        EXPECT_NEAR(e2, e, 1e-6) << o.lat_deg << " " << o.lon_deg;
        EXPECT_NEAR(n2, n, 1e-6);
      }
    }
  }
}

TEST(GeoTest, AcrossTheAntimeridian) {
  const GeoOrigin o{-40.0, 179.9};
  const LatLon p = LocalToLatLon(o, 50e3, 0);  // about 0.59 deg east: past 180
  EXPECT_LT(p.lon_deg, -179.0);
  EXPECT_GE(p.lon_deg, -180.0);
  double e, n;
  LatLonToLocal(o, p, &e, &n);
  EXPECT_NEAR(e, 50e3, 1e-6);
}

// found by fuzz/geo_map_fuzzer (a whole-world map about 0 N 0 E): a hair west of -180 wrapped to
// +180, outside the documented [-180, 180)
TEST(GeoTest, WrapsJustWestOfMinus180IntoRange) {
  const GeoOrigin o{0.0, 0.0};
  double e = 0, n = 0;
  LatLonToLocal(o, {0.0, -180.0}, &e, &n);
  for (double east : {e, std::nextafter(e, -1e300), e - 1e-9}) {
    const LatLon p = LocalToLatLon(o, east, n);
    EXPECT_GE(p.lon_deg, -180.0) << east;
    EXPECT_LT(p.lon_deg, 180.0) << east;
    EXPECT_NEAR(std::remainder(p.lon_deg + 180.0, 360.0), 0.0, 1e-9) << east;
  }
  const LatLon q = LocalToLatLon({0.0, -179.0}, 0.0, 0.0);  // unchanged inside the range
  EXPECT_EQ(q.lon_deg, -179.0);
}

TEST(GeoTest, AccuracyAgainstSphericalDistance) {
  // 10 km north-east of 25 N: the flat mapping and a great circle (haversine on the mean
  // radius; the ellipsoid differs by well under 1%) agree to the documented order (~7 m)
  const GeoOrigin o{25.0, -95.0};
  const LatLon p = LocalToLatLon(o, 7071.07, 7071.07);
  const double r = 6371e3, d2r = M_PI / 180;
  const double dlat = (p.lat_deg - o.lat_deg) * d2r, dlon = (p.lon_deg - o.lon_deg) * d2r;
  const double h = std::sin(dlat / 2) * std::sin(dlat / 2) +
                   std::cos(o.lat_deg * d2r) * std::cos(p.lat_deg * d2r) *
                       std::sin(dlon / 2) * std::sin(dlon / 2);
  const double great_circle = 2 * r * std::asin(std::sqrt(h));
  EXPECT_NEAR(great_circle, 10000.0, 40.0);  // spherical vs WGS84 radii: up to ~0.3%
}

// ---- map UV and pixels

MapInfo GulfBox() {
  MapInfo m;
  m.lon_west = -98;
  m.lon_east = -80;
  m.lat_south = 18;
  m.lat_north = 31;
  return m;
}

TEST(MapUvTest, CornersAndInside) {
  const MapInfo m = GulfBox();
  double u, v;
  EXPECT_TRUE(LatLonToMapUV(m, {18, -98}, &u, &v));
  EXPECT_DOUBLE_EQ(u, 0);
  EXPECT_DOUBLE_EQ(v, 0);  // v = 0 at the south edge
  EXPECT_TRUE(LatLonToMapUV(m, {31, -80}, &u, &v));
  EXPECT_DOUBLE_EQ(u, 1);
  EXPECT_DOUBLE_EQ(v, 1);
  EXPECT_TRUE(LatLonToMapUV(m, {24.5, -89}, &u, &v));
  EXPECT_DOUBLE_EQ(u, 0.5);
  EXPECT_DOUBLE_EQ(v, 0.5);
  EXPECT_FALSE(LatLonToMapUV(m, {32, -89}, &u, &v));
  EXPECT_GT(v, 1);
  EXPECT_FALSE(LatLonToMapUV(m, {24, -99}, &u, &v));
  EXPECT_LT(u, 0);
  const LatLon back = MapUVToLatLon(m, 0.25, 0.75);
  EXPECT_DOUBLE_EQ(back.lon_deg, -93.5);
  EXPECT_DOUBLE_EQ(back.lat_deg, 27.75);
}

TEST(MapUvTest, PixelsCountFromTheTop) {
  const MapInfo m = GulfBox();
  LatLon p;
  EXPECT_TRUE(MapPixelToLatLon(m, 0, 0, 180, 130, &p));  // top-left corner: north-west
  EXPECT_DOUBLE_EQ(p.lat_deg, 31);
  EXPECT_DOUBLE_EQ(p.lon_deg, -98);
  EXPECT_TRUE(MapPixelToLatLon(m, 90, 130, 180, 130, &p));  // bottom middle
  EXPECT_DOUBLE_EQ(p.lat_deg, 18);
  EXPECT_DOUBLE_EQ(p.lon_deg, -89);
  EXPECT_FALSE(MapPixelToLatLon(m, -1, 5, 180, 130, &p));
  EXPECT_FALSE(MapPixelToLatLon(m, 5, 5, 0, 130, &p));
}

// ---- scale bar

TEST(ScaleTest, NiceLengths) {
  EXPECT_DOUBLE_EQ(NiceScaleLength(1.0, 100), 100);
  EXPECT_DOUBLE_EQ(NiceScaleLength(1.0, 99), 50);
  EXPECT_DOUBLE_EQ(NiceScaleLength(1.0, 250), 200);
  EXPECT_DOUBLE_EQ(NiceScaleLength(1.0, 199), 100);
  EXPECT_DOUBLE_EQ(NiceScaleLength(10.0, 150), 1000);
  EXPECT_DOUBLE_EQ(NiceScaleLength(0.1, 150), 10);
  EXPECT_DOUBLE_EQ(NiceScaleLength(0.1, 30), 2);  // exactly 3 m fits 2 m
  EXPECT_DOUBLE_EQ(NiceScaleLength(0.001, 1), 0.001);
  EXPECT_DOUBLE_EQ(NiceScaleLength(3.0, 1000), 2000);
  EXPECT_DOUBLE_EQ(NiceScaleLength(0.3, 1000), 200);  // 0.3 x 1000 = 300.00000000000006 m
  EXPECT_DOUBLE_EQ(NiceScaleLength(833.0, 200), 1e5);
  EXPECT_DOUBLE_EQ(NiceScaleLength(0, 100), 0);
  EXPECT_DOUBLE_EQ(NiceScaleLength(-1, 100), 0);
  EXPECT_DOUBLE_EQ(NiceScaleLength(1, 0), 0);
  EXPECT_DOUBLE_EQ(NiceScaleLength(NAN, 100), 0);
  // the result always fits and the next nice length does not
  for (double mpp = 0.013; mpp < 5e4; mpp *= 1.37) {
    const double len = NiceScaleLength(mpp, 200);
    EXPECT_LE(len / mpp, 200 * (1 + 1e-9)) << mpp;
    const double mant = len / std::pow(10, std::floor(std::log10(len) + 1e-9));
    const double next = len * (mant == 2 ? 2.5 : 2);
    EXPECT_GT(next / mpp, 200) << mpp;
  }
}

TEST(ScaleTest, Format) {
  EXPECT_EQ(FormatDistance(500), "500 m");
  EXPECT_EQ(FormatDistance(2000), "2 km");
  EXPECT_EQ(FormatDistance(1), "1 m");
  EXPECT_EQ(FormatDistance(12.5), "12.5 m");
  EXPECT_EQ(FormatDistance(0.2), "0.2 m");
  EXPECT_EQ(FormatDistance(1500), "1.5 km");
  EXPECT_EQ(FormatDistance(100000), "100 km");
  EXPECT_EQ(FormatDistance(1000000), "1000 km");
  EXPECT_EQ(FormatDistance(999), "999 m");
  EXPECT_EQ(FormatDistance(0), "0 m");
}

// ---- sidecar

constexpr const char* kGoodSidecar =
    "# a comment\n"
    "\n"
    "image  tile.png\n"
    "lon -98 -80\n"
    "lat\t18  31\n"
    "source GSHHG 2.3.7 (LGPL), Wessel & Smith\r\n"
    "origin 25.5 -94.25\n";

// writes tile.png (any bytes; LoadMapInfo only checks it exists) and a sidecar next to it
std::string SidecarWith(const std::string& name, const std::string& text) {
  WriteTemp("tile.png", "not really a png");
  return WriteTemp(name, text);
}

TEST(SidecarTest, ReadsEveryKey) {
  const std::string path = SidecarWith("good.map", kGoodSidecar);
  std::string error;
  const auto m = LoadMapInfo(path, &error);
  ASSERT_TRUE(m) << error;
  EXPECT_EQ(m->image_path, TempPath("tile.png"));
  EXPECT_EQ(m->image_path[0], '/');
  EXPECT_EQ(m->lon_west, -98);
  EXPECT_EQ(m->lon_east, -80);
  EXPECT_EQ(m->lat_south, 18);
  EXPECT_EQ(m->lat_north, 31);
  EXPECT_EQ(m->source, "GSHHG 2.3.7 (LGPL), Wessel & Smith");
  ASSERT_TRUE(m->origin);
  EXPECT_EQ(m->origin->lat_deg, 25.5);
  EXPECT_EQ(m->origin->lon_deg, -94.25);
}

TEST(SidecarTest, OptionalKeysAndAbsoluteImage) {
  const std::string png = TempPath("tile.png");
  const std::string path = SidecarWith("minimal.map", "lat 18 31\nlon -98 -80\nimage " + png + "\n");
  std::string error;
  const auto m = LoadMapInfo(path, &error);
  ASSERT_TRUE(m) << error;
  EXPECT_EQ(m->image_path, png);
  EXPECT_FALSE(m->origin);
  EXPECT_EQ(m->source, "");
}

struct BadSidecar {
  const char* name;
  const char* from;  // replaced in kGoodSidecar
  const char* to;
  const char* message;  // "FILE" + this must be in the error
};

class BadSidecarTest : public ::testing::TestWithParam<BadSidecar> {};

TEST_P(BadSidecarTest, NamesFileAndLine) {
  const BadSidecar& c = GetParam();
  const std::string path =
      SidecarWith(std::string(c.name) + ".map", testing::ReplaceOnce(kGoodSidecar, c.from, c.to));
  std::string error;
  EXPECT_FALSE(LoadMapInfo(path, &error));
  EXPECT_TRUE(Contains(error, path + c.message)) << "error was: '" << error << "'";
}

INSTANTIATE_TEST_SUITE_P(
    Sidecar, BadSidecarTest,
    ::testing::Values(
        BadSidecar{"nan", "lon -98 -80", "lon -98 nan", ":4: lon: bad number 'nan'"},
        BadSidecar{"word", "lat\t18  31", "lat 18 north", ":5: lat: bad number 'north'"},
        BadSidecar{"trail", "lon -98 -80", "lon -98x -80", ":4: lon: bad number '-98x'"},
        BadSidecar{"count", "lon -98 -80", "lon -98", ":4: lon needs 2 numbers, got 1"},
        BadSidecar{"count3", "lat\t18  31", "lat 18 31 40", ":5: lat needs 2 numbers, got 3"},
        BadSidecar{"lonorder", "lon -98 -80", "lon -80 -98", ":4: lon out of range"},
        BadSidecar{"lonrange", "lon -98 -80", "lon -190 -80", ":4: lon out of range"},
        BadSidecar{"latrange", "lat\t18  31", "lat 18 95", ":5: lat out of range"},
        BadSidecar{"latequal", "lat\t18  31", "lat 18 18", ":5: lat out of range"},
        BadSidecar{"origin", "origin 25.5 -94.25", "origin 95 -94", ":7: origin out of range"},
        BadSidecar{"originnum", "origin 25.5 -94.25", "origin 25.5", ":7: origin needs 2 numbers"},
        BadSidecar{"unknown", "# a comment", "colour blue", ":1: unknown key 'colour'"},
        BadSidecar{"dup", "# a comment", "lon -90 -80", ":4: duplicate key 'lon'"},
        BadSidecar{"noimage", "image  tile.png", "", ": missing image"},
        BadSidecar{"nolat", "lat\t18  31", "", ": missing lat"},
        BadSidecar{"emptyimage", "image  tile.png", "image  ", ":3: image needs a file name"},
        BadSidecar{"noimagefile", "image  tile.png", "image nowhere.png",
                   ": image /"}));  // then the absolute path and "not found", checked below

TEST(SidecarTest, MissingImageNamesIt) {
  const std::string path =
      SidecarWith("gone.map", testing::ReplaceOnce(kGoodSidecar, "tile.png", "gone.png"));
  std::string error;
  EXPECT_FALSE(LoadMapInfo(path, &error));
  EXPECT_EQ(error, path + ": image " + TempPath("gone.png") + " not found");
}

TEST(SidecarTest, CannotOpen) {
  std::string error;
  EXPECT_FALSE(LoadMapInfo("/nonexistent/x.map", &error));
  EXPECT_EQ(error, "/nonexistent/x.map: cannot open");
}

// ---- the shipped map

TEST(ShippedMapTest, SidecarIsTheDefault) {
  std::string error;
  const auto m = LoadMapInfo(DefaultMapPath(), &error);
  ASSERT_TRUE(m) << error;
  // found through the build tree's share/glidersim, which links to this checkout's maps/
  EXPECT_TRUE(std::filesystem::equivalent(DefaultMapPath(), SourcePath("maps/gulf_of_mexico.map")));
  EXPECT_TRUE(std::filesystem::equivalent(m->image_path, SourcePath("maps/gulf_of_mexico.png")));
  EXPECT_EQ(m->lon_west, -98);
  EXPECT_EQ(m->lon_east, -80);
  EXPECT_EQ(m->lat_south, 18);
  EXPECT_EQ(m->lat_north, 31);
  EXPECT_TRUE(Contains(m->source, "GSHHG 2.3.7")) << m->source;
  EXPECT_TRUE(Contains(m->source, "LGPL")) << m->source;
  ASSERT_TRUE(m->origin);
  EXPECT_EQ(m->origin->lat_deg, 25.0);
  EXPECT_EQ(m->origin->lon_deg, -95.0);
}

// the PNG decoded by MuJoCo: a model with just that texture
struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<unsigned char> data;  // row 0 = top (north)
  const unsigned char* At(int x, int y) const { return &data[(size_t(y) * width + x) * channels]; }
};

Image DecodeWithMujoco(const std::string& png) {
  Image img;
  std::string error;
  sim::ModelPtr m = testing::LoadXmlString(
      "<mujoco><asset><texture name='t' type='2d' file='" + png + "'/></asset></mujoco>", &error);
  EXPECT_TRUE(m) << error;
  if (!m) return img;
  EXPECT_EQ(m->ntex, 1);
  img.width = m->tex_width[0];
  img.height = m->tex_height[0];
  img.channels = m->tex_nchannel[0];
  img.data.assign(m->tex_data + m->tex_adr[0],
                  m->tex_data + m->tex_adr[0] + size_t(img.width) * img.height * img.channels);
  return img;
}

// the most common colour in a 15 x 15 block about the pixel of p (graticule lines cross some
// of the test points: the block outvotes them)
std::array<unsigned char, 3> ColourAt(const Image& img, const MapInfo& map, LatLon p) {
  double u, v;
  EXPECT_TRUE(LatLonToMapUV(map, p, &u, &v));
  const int cx = int(u * img.width), cy = int((1 - v) * img.height);
  std::map<std::array<unsigned char, 3>, int> votes;
  for (int y = cy - 7; y <= cy + 7; ++y) {
    for (int x = cx - 7; x <= cx + 7; ++x) {
      const unsigned char* c = img.At(x, y);
      ++votes[{c[0], c[1], c[2]}];
    }
  }
  auto best = votes.begin();
  for (auto it = votes.begin(); it != votes.end(); ++it) {
    if (it->second > best->second) best = it;
  }
  return best->first;
}

class ShippedMapPixelsTest : public MujocoTest {};

TEST_F(ShippedMapPixelsTest, LandAndSeaWhereTheyBelong) {
  std::string error;
  const auto map = LoadMapInfo(DefaultMapPath(), &error);
  ASSERT_TRUE(map) << error;
  const Image img = DecodeWithMujoco(map->image_path);
  ASSERT_EQ(img.width, 2160);
  ASSERT_EQ(img.height, 1560);
  ASSERT_GE(img.channels, 3);
  const std::array<unsigned char, 3> land{kLand[0], kLand[1], kLand[2]};
  const std::array<unsigned char, 3> sea{kSea[0], kSea[1], kSea[2]};
  struct Place { const char* name; LatLon p; bool is_land; };
  for (const Place& place : {
           Place{"Florida peninsula", {28.0, -81.5}, true},
           Place{"Yucatan", {20.0, -89.0}, true},
           Place{"Louisiana", {30.5, -91.5}, true},
           Place{"Texas", {30.0, -97.0}, true},
           Place{"Cuba", {22.3, -80.5}, true},
           Place{"central Gulf", {25.0, -90.0}, false},
           Place{"western Gulf", {24.0, -94.0}, false},
           Place{"default origin", {25.0, -95.0}, false},
           Place{"Bay of Campeche", {20.0, -94.0}, false},
           Place{"Florida Straits", {24.0, -82.0}, false},
       }) {
    EXPECT_EQ(ColourAt(img, *map, place.p), place.is_land ? land : sea) << place.name;
  }
  // and the image is north up: the top row is mostly land (the US coast), the bottom rows at
  // 94 W are water and at 89 W land (Yucatan)
  int land_top = 0;
  for (int x = 0; x < img.width; ++x) {
    const unsigned char* c = img.At(x, 2);
    land_top += c[0] == kLand[0] && c[1] == kLand[1] && c[2] == kLand[2];
  }
  EXPECT_GT(land_top, img.width * 3 / 4);
}

// ---- the map in a model

std::string SlocumPath() { return SourcePath("models/slocum_paper/slocum_paper.xml"); }
std::string SeafloorScenePath() {
  return SourcePath("models/scenes/slocum_paper_seafloor_flat.xml");
}

MapInfo ShippedMap() {
  std::string error;
  const auto map = LoadMapInfo(DefaultMapPath(), &error);
  EXPECT_TRUE(map) << error;
  return map ? *map : MapInfo{};
}

std::vector<double> Fly(const mjModel* m, int steps) {
  sim::DataPtr d(mj_makeData(m));
  // a start that moves: sinking, pitched, with the mass and bladder driven
  d->qpos[2] -= 1.0;
  d->qvel[0] = 0.3;
  d->qvel[2] = -0.2;
  d->qvel[4] = 0.05;
  for (int i = 0; i < m->nu; ++i) d->ctrl[i] = 0.5 * (m->actuator_ctrlrange[2 * i] +
                                                       m->actuator_ctrlrange[2 * i + 1]) + 0.01;
  for (int i = 0; i < steps; ++i) mj_step(m, d.get());
  return std::vector<double>(d->qpos, d->qpos + m->nq);
}

class MapModelTest : public MujocoTest {};

TEST_F(MapModelTest, AddsTextureMaterialAndVisualGeomOnly) {
  for (const std::string& path : {SlocumPath(), SeafloorScenePath()}) {
    std::string error;
    sim::ModelPtr plain = sim::LoadModel(path, &error);
    ASSERT_TRUE(plain) << error;
    const MapInfo map = ShippedMap();
    const GeoOrigin origin = *map.origin;
    sim::ModelPtr with = LoadModelWithMap(path, &map, origin, -150.0, 3, &error);
    ASSERT_TRUE(with) << error;

    EXPECT_EQ(with->nbody, plain->nbody);
    EXPECT_EQ(with->nq, plain->nq);
    EXPECT_EQ(with->nv, plain->nv);
    EXPECT_EQ(with->nu, plain->nu);
    EXPECT_EQ(with->ngeom, plain->ngeom + 1);
    EXPECT_EQ(with->ntex, plain->ntex + 1);
    EXPECT_EQ(with->nmat, plain->nmat + 1);
    // the scene's statistics (extent, centre) are the glider's, not the sea's
    EXPECT_EQ(with->stat.extent, plain->stat.extent);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(with->stat.center[i], plain->stat.center[i]);

    const int g = mj_name2id(with.get(), mjOBJ_GEOM, kMapElementName);
    const int mat = mj_name2id(with.get(), mjOBJ_MATERIAL, kMapElementName);
    const int tex = mj_name2id(with.get(), mjOBJ_TEXTURE, kMapElementName);
    ASSERT_GE(g, 0);
    ASSERT_GE(mat, 0);
    ASSERT_GE(tex, 0);
    EXPECT_EQ(with->geom_type[g], mjGEOM_PLANE);
    EXPECT_EQ(with->geom_bodyid[g], 0);
    EXPECT_EQ(with->geom_contype[g], 0);
    EXPECT_EQ(with->geom_conaffinity[g], 0);
    EXPECT_EQ(with->geom_group[g], 3);
    EXPECT_EQ(with->geom_matid[g], mat);
    EXPECT_EQ(with->mat_texid[mat * mjNTEXROLE + mjTEXROLE_RGB], tex);
    EXPECT_EQ(with->tex_type[tex], mjTEXTURE_2D);
    EXPECT_EQ(with->tex_width[tex], 2160);
    EXPECT_EQ(with->tex_height[tex], 1560);
    // the texture holds the PNG's pixels as decoded on their own
    const Image img = DecodeWithMujoco(map.image_path);
    ASSERT_EQ(with->tex_nchannel[tex], img.channels);
    EXPECT_TRUE(std::equal(img.data.begin(), img.data.end(), with->tex_data + with->tex_adr[tex]));

    // the plane spans the map's extent about the origin, at z, north up
    double x0, y0, x1, y1;
    LatLonToLocal(origin, {18, -98}, &x0, &y0);
    LatLonToLocal(origin, {31, -80}, &x1, &y1);
    EXPECT_NEAR(with->geom_pos[3 * g + 0], (x0 + x1) / 2, 1e-6);
    EXPECT_NEAR(with->geom_pos[3 * g + 1], (y0 + y1) / 2, 1e-6);
    EXPECT_NEAR(with->geom_pos[3 * g + 2], -150.0, 1e-9);
    EXPECT_NEAR(with->geom_size[3 * g + 0], (x1 - x0) / 2, 1e-6);
    EXPECT_NEAR(with->geom_size[3 * g + 1], (y1 - y0) / 2, 1e-6);
    EXPECT_NEAR((x1 - x0) / 2, 18 * 0.5 * 100.9e3, 1e3);  // about 101 km a degree at 25 N
    EXPECT_DOUBLE_EQ(with->geom_quat[4 * g + 0], 1);
    EXPECT_DOUBLE_EQ(with->geom_quat[4 * g + 3], 0);
    // the origin's own point on the map is where local (0, 0) is
    double u, v;
    ASSERT_TRUE(LatLonToMapUV(map, LocalToLatLon(origin, 0, 0), &u, &v));
    EXPECT_NEAR(x0 + u * (x1 - x0), 0, 1e-6);
    EXPECT_NEAR(y0 + v * (y1 - y0), 0, 1e-6);

    // same physics: masses, and 200 steps of a moving glider
    for (int b = 0; b < plain->nbody; ++b) {
      EXPECT_EQ(with->body_mass[b], plain->body_mass[b]);
    }
    const std::vector<double> a = Fly(plain.get(), 200), c = Fly(with.get(), 200);
    ASSERT_EQ(a.size(), c.size());
    double moved = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_NEAR(a[i], c[i], 1e-12) << path << " qpos " << i;
    }
    for (int i = 0; i < 3; ++i) moved += std::fabs(a[i] - plain->qpos0[i]);
    EXPECT_GT(moved, 0.1) << "the glider should have moved";
  }
}

TEST_F(MapModelTest, WithoutMapIsLoadModel) {
  std::string error;
  sim::ModelPtr plain = sim::LoadModel(SlocumPath(), &error);
  ASSERT_TRUE(plain) << error;
  sim::ModelPtr same = LoadModelWithMap(SlocumPath(), nullptr, {25, -95}, 0, 3, &error);
  ASSERT_TRUE(same) << error;
  EXPECT_EQ(same->ngeom, plain->ngeom);
  EXPECT_EQ(same->ntex, plain->ntex);
  EXPECT_EQ(mj_name2id(same.get(), mjOBJ_GEOM, kMapElementName), -1);
}

TEST_F(MapModelTest, BadModelPath) {
  std::string error, plain_error;
  const MapInfo map = ShippedMap();
  EXPECT_FALSE(LoadModelWithMap("/nonexistent/glider.xml", &map, {25, -95}, 0, 3, &error));
  EXPECT_FALSE(sim::LoadModel("/nonexistent/glider.xml", &plain_error));
  EXPECT_EQ(error, "/nonexistent/glider.xml: cannot open model file");
  EXPECT_EQ(error, plain_error);
}

TEST_F(MapModelTest, BadXmlNamesFileAndLine) {
  const std::string path = WriteTemp("broken.xml", "<mujoco>\n  <worldbody>\n    <bogus/>\n"
                                                   "  </worldbody>\n</mujoco>\n");
  std::string error, plain_error;
  const MapInfo map = ShippedMap();
  EXPECT_FALSE(LoadModelWithMap(path, &map, {25, -95}, 0, 3, &error));
  EXPECT_FALSE(sim::LoadModel(path, &plain_error));
  EXPECT_EQ(error, plain_error);
  EXPECT_TRUE(Contains(error, path + ": ")) << error;
  EXPECT_TRUE(Contains(error, "bogus")) << error;
  EXPECT_TRUE(Contains(error, "line 3")) << error;
}

TEST_F(MapModelTest, PluginConfigErrorNamesTheKey) {
  const std::string path = WriteTemp(
      "bad_config.xml", testing::ReplaceOnce(testing::ReadFile(SlocumPath()),
                                             "key=\"K_D\" value=\"45\"", "key=\"K_D\" value=\"nan\""));
  std::string error, plain_error;
  const MapInfo map = ShippedMap();
  EXPECT_FALSE(LoadModelWithMap(path, &map, {25, -95}, 0, 3, &error));
  EXPECT_FALSE(sim::LoadModel(path, &plain_error));
  EXPECT_EQ(error, plain_error);  // the same message as without a map
  EXPECT_TRUE(Contains(error, path + ": ")) << error;
  EXPECT_TRUE(Contains(error, "config key 'K_D': value 'nan' is not a finite number")) << error;
  (void)TakeWarnings();  // the plugin may warn about the value too
}

TEST_F(MapModelTest, ModelWithoutPluginTakesTheMap) {
  const std::string path = WriteTemp(
      "ball.xml", "<mujoco><worldbody><body pos='0 0 1'><freejoint/>"
                  "<geom type='sphere' size='0.1' mass='1'/></body></worldbody></mujoco>");
  std::string error;
  const MapInfo map = ShippedMap();
  sim::ModelPtr m = LoadModelWithMap(path, &map, *map.origin, -10, 2, &error);
  ASSERT_TRUE(m) << error;
  EXPECT_EQ(m->nplugin, 0);
  EXPECT_EQ(m->ngeom, 2);
  EXPECT_EQ(m->ntex, 1);
  std::string why;
  EXPECT_FALSE(sim::GliderModel::Find(m.get(), &why));  // a map, but no glider
  // the ball falls through the map plane: it has no contacts
  sim::DataPtr d(mj_makeData(m.get()));
  for (int i = 0; i < 1000; ++i) mj_step(m.get(), d.get());
  EXPECT_LT(d->qpos[2], -10.0);
  EXPECT_EQ(d->ncon, 0);
}

TEST_F(MapModelTest, BadMap) {
  std::string error;
  MapInfo map = ShippedMap();
  map.image_path = TempPath("missing_map.png");
  EXPECT_FALSE(LoadModelWithMap(SlocumPath(), &map, {25, -95}, 0, 3, &error));
  EXPECT_EQ(error, SlocumPath() + ": map image " + map.image_path + " not found");

  map = ShippedMap();
  std::swap(map.lon_west, map.lon_east);
  EXPECT_FALSE(LoadModelWithMap(SlocumPath(), &map, {25, -95}, 0, 3, &error));
  EXPECT_TRUE(Contains(error, "empty or inverted extent")) << error;

  // a file that is not a PNG: MuJoCo's decoder refuses it when the spec compiles
  map = ShippedMap();
  map.image_path = WriteTemp("fake.png", "this is text, not a PNG image");
  EXPECT_FALSE(LoadModelWithMap(SlocumPath(), &map, {25, -95}, 0, 3, &error));
  EXPECT_TRUE(Contains(error, SlocumPath() + ": ")) << error;
  EXPECT_TRUE(Contains(error, "fake.png")) << error;
  (void)TakeWarnings();

  // a model that already uses the name
  const std::string clash = WriteTemp(
      "clash.xml", "<mujoco><worldbody><geom name='glider_map' type='sphere' size='1'/>"
                   "</worldbody></mujoco>");
  map = ShippedMap();
  EXPECT_FALSE(LoadModelWithMap(clash, &map, {25, -95}, 0, 3, &error));
  EXPECT_TRUE(Contains(error, "glider_map")) << error;
  (void)TakeWarnings();
}

}  // namespace
}  // namespace glider::viewer
