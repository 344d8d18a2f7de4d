// Text against the room it is drawn in, in the rendering context's font: how wide it is, and
// a text cut with "..." to fit (mjui and mjr draw only what is narrower than its room).
#ifndef GLIDER_VIEWER_TEXT_FIT_H_
#define GLIDER_VIEWER_TEXT_FIT_H_

#include <string>

#include <mujoco/mujoco.h>

namespace glider::viewer {

// pixels, in the context's normal font
int TextWidth(const std::string& text, const mjrContext* con);
// text, or as much of it as is narrower than room_px with "..." after it ("" if none is)
std::string ClipText(const std::string& text, int room_px, const mjrContext* con);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_TEXT_FIT_H_
