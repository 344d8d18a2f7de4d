// What the viewer writes over its views and in its side panel: the state and selected-mark
// text, a scale bar per view, and the error box.
#ifndef GLIDER_VIEWER_OVERLAYS_H_
#define GLIDER_VIEWER_OVERLAYS_H_

#include <optional>
#include <string>

#include <mujoco/mujoco.h>

#include "sim/glider_model.h"

namespace glider::viewer {

struct LatLonText {
  double lat_deg, lon_deg;
};

// the state panel's two columns (titles, values); with the position on Earth if known
void StateText(const sim::GliderState& s, const std::optional<LatLonText>& where,
               std::string* titles, std::string* values);
// the selected mark's panel
void MarkText(const sim::GliderState& s, std::string* titles, std::string* values);
// a bar of a round length in the bottom-left corner of rect, labelled ("50 m", "2 km")
void DrawScaleBar(const mjrRect& rect, double metres_per_pixel, const mjrContext* con);
// a box in the middle of rect with a title and a message (several lines allowed)
void DrawErrorBox(const mjrRect& rect, const std::string& message, const mjrContext* con);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_OVERLAYS_H_
