#include "viewer/text_fit.h"

namespace glider::viewer {

int TextWidth(const std::string& text, const mjrContext* con) {
  int w = 0;
  for (unsigned char c : text) w += con->charWidth[c];
  return w;
}

std::string ClipText(const std::string& text, int room_px, const mjrContext* con) {
  if (TextWidth(text, con) < room_px) return text;
  const int dots = TextWidth("...", con);
  std::string out = text;
  while (!out.empty() && TextWidth(out, con) + dots >= room_px) out.pop_back();
  return out.empty() ? "" : out + "...";
}

}  // namespace glider::viewer
