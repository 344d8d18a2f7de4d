#include "viewer/png_writer.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "sim/output_file.h"

namespace glider::viewer {
namespace {

uint32_t Crc32(const unsigned char* p, size_t n, uint32_t crc = 0) {
  crc = ~crc;
  for (size_t i = 0; i < n; ++i) {
    crc ^= p[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1)));
  }
  return ~crc;
}

void Put32(std::vector<unsigned char>* out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out->push_back(static_cast<unsigned char>(v >> s));
}

void Chunk(std::vector<unsigned char>* out, const char* type, const std::vector<unsigned char>& data) {
  Put32(out, static_cast<uint32_t>(data.size()));
  std::vector<unsigned char> body(type, type + 4);
  body.insert(body.end(), data.begin(), data.end());
  out->insert(out->end(), body.begin(), body.end());
  Put32(out, Crc32(body.data(), body.size()));
}

}  // namespace

std::string EncodePng(const unsigned char* rgb, int width, int height) {
  // raw scanlines, top row first, each with filter type 0
  std::vector<unsigned char> raw;
  raw.reserve(static_cast<size_t>(height) * (3 * width + 1));
  for (int y = height - 1; y >= 0; --y) {
    raw.push_back(0);
    raw.insert(raw.end(), rgb + 3 * width * y, rgb + 3 * width * (y + 1));
  }
  // zlib stream of stored deflate blocks
  std::vector<unsigned char> z = {0x78, 0x01};
  uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  for (size_t at = 0; at < raw.size() || at == 0; at += 65535) {
    const size_t n = std::min<size_t>(65535, raw.size() - at);
    z.push_back(at + n >= raw.size() ? 1 : 0);
    z.push_back(n & 0xff);
    z.push_back(n >> 8);
    z.push_back(~n & 0xff);
    z.push_back((~n >> 8) & 0xff);
    z.insert(z.end(), raw.begin() + at, raw.begin() + at + n);
    if (raw.empty()) break;
  }
  Put32(&z, (b << 16) | a);

  std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<unsigned char> ihdr;
  Put32(&ihdr, width);
  Put32(&ihdr, height);
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8-bit RGB, deflate, no filter, no interlace
  Chunk(&png, "IHDR", ihdr);
  Chunk(&png, "IDAT", z);
  Chunk(&png, "IEND", {});
  return std::string(png.begin(), png.end());
}

bool WritePng(const std::string& path, const unsigned char* rgb, int width, int height,
              std::string* error) {
  return sim::OutputFile::WriteAll(path, EncodePng(rgb, width, height), error);
}

}  // namespace glider::viewer
