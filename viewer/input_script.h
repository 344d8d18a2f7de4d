// Scripted input for the viewer (tests and demos): key presses, mouse clicks and screenshots at
// given frames, fed through the same handlers as real GLFW events.
//
// One event per line, `#` starts a comment:
//   FRAME key NAME            press and release a key: a letter, a digit, or one of UP DOWN LEFT
//                             RIGHT PAGE_UP PAGE_DOWN SPACE ENTER ESCAPE TAB COMMA PERIOD EQUAL
//                             MINUS HOME END BACKSPACE DELETE LEFT_BRACKET RIGHT_BRACKET F1..F12
//   FRAME click X Y           left click at window pixel (X, Y), origin top left
//   FRAME drag X1 Y1 X2 Y2    press at (X1, Y1), move to (X2, Y2), release there (sliders, the
//                             model chooser's lists)
//   FRAME rpress X Y          press the right button at (X, Y): the mouse stick over the views
//   FRAME move X Y            move the pointer to (X, Y) (with a button held: drag)
//   FRAME rrelease            release the right button
//   FRAME scroll X Y DY       mouse wheel DY notches at (X, Y)
//   FRAME screenshot FILE     save the window as a PNG
//   FRAME layout FILE         write where every view and control is (JSON, as --ui-layout)
#ifndef GLIDER_VIEWER_INPUT_SCRIPT_H_
#define GLIDER_VIEWER_INPUT_SCRIPT_H_

#include <optional>
#include <string>
#include <vector>

namespace glider::viewer {

struct ScriptEvent {
  enum class Type { kKey, kClick, kDrag, kRightPress, kMove, kRightRelease, kScroll, kScreenshot,
                    kLayout };
  int frame = 0;
  Type type = Type::kKey;
  int key = 0;              // GLFW key code
  double x = 0, y = 0, dy = 0;
  double x2 = 0, y2 = 0;     // drag end
  std::string path;         // screenshot or layout file
};

// events sorted by frame; nullopt with "FILE:LINE: what" on a bad line
std::optional<std::vector<ScriptEvent>> LoadInputScript(const std::string& path,
                                                        std::string* error);

// GLFW key code of a key name as above; 0 if unknown
int KeyCode(const std::string& name);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_INPUT_SCRIPT_H_
