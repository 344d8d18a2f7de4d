// LoadMapInfo (viewer/geo_map.h) on an arbitrary sidecar next to an image file "map.png": a
// sidecar that loads has a proper extent and origin, and the geo maths on it stay finite; a
// failure is "FILE[:LINE]: what".
#include <cmath>
#include <string>

#include "fuzz/fuzz_util.h"
#include "viewer/geo_map.h"

using namespace glider::viewer;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const uint8_t png[] = {0x89, 'P', 'N', 'G'};  // LoadMapInfo only checks the image exists
  glider::fuzz::WriteScratch("map.png", png, sizeof(png));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = glider::fuzz::WriteScratch("f.map", data, size);
  std::string error;
  const auto map = LoadMapInfo(path, &error);
  if (!map) {
    FUZZ_CHECK(glider::fuzz::StartsWith(error, path + ":"));
    return 0;
  }
  FUZZ_CHECK(map->lon_west >= -180 && map->lon_west < map->lon_east && map->lon_east <= 180);
  FUZZ_CHECK(map->lat_south >= -90 && map->lat_south < map->lat_north && map->lat_north <= 90);
  const GeoOrigin origin = map->origin.value_or(GeoOrigin{25, -95});
  FUZZ_CHECK(origin.lat_deg > -90 && origin.lat_deg < 90);
  // the map's corners to local metres and back
  for (double u : {0.0, 0.5, 1.0}) {
    for (double v : {0.0, 0.5, 1.0}) {
      const LatLon p = MapUVToLatLon(*map, u, v);
      double uu = 0, vv = 0;
      FUZZ_CHECK(LatLonToMapUV(*map, p, &uu, &vv) || !std::isfinite(uu + vv) ||
                 std::fabs(uu - u) + std::fabs(vv - v) < 1e-6);
      double east = 0, north = 0;
      LatLonToLocal(origin, p, &east, &north);
      FUZZ_CHECK(std::isfinite(east) && std::isfinite(north));
      const LatLon q = LocalToLatLon(origin, east, north);
      FUZZ_CHECK(std::isfinite(q.lat_deg) && q.lon_deg >= -180 && q.lon_deg < 180);
    }
  }
  LatLon hit{};
  MapPixelToLatLon(*map, 10, 10, 100, 100, &hit);
  const double len = NiceScaleLength(map->lon_east - map->lon_west, 120);
  FUZZ_CHECK(len >= 0 && len <= (map->lon_east - map->lon_west) * 120 * (1 + 1e-9));
  FUZZ_CHECK(!FormatDistance(len).empty());
  return 0;
}
