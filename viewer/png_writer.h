// Writes RGB images as PNG files (uncompressed deflate blocks: no library needed), through
// sim::OutputFile: a regular file appears whole or not at all (two viewers saving one path never
// mix), a symbolic link keeps pointing at the new image, a device or FIFO is written into.
#ifndef GLIDER_VIEWER_PNG_WRITER_H_
#define GLIDER_VIEWER_PNG_WRITER_H_

#include <string>

namespace glider::viewer {

// the PNG file of an image; rgb: width*height*3 bytes, rows bottom-up as OpenGL reads them
std::string EncodePng(const unsigned char* rgb, int width, int height);
// writes EncodePng's file to path; false with a message naming the path if it fails (a regular
// target is then left as it was)
bool WritePng(const std::string& path, const unsigned char* rgb, int width, int height,
              std::string* error);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_PNG_WRITER_H_
