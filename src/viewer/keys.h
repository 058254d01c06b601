#pragma once
// The keys the session and its text fields use: the one list, one row a key. Every other
// spelling of a key is a column here, so a key added here reaches every front-end:
//   NAME  the viewer::Key enumerator, and the name the page's messages spell (web/messages.h)
//   GLFW  the key's GLFW_KEY_ suffix (window/glfw_input.cpp pastes it; no GLFW header here)
//   DOM   the browser's KeyboardEvent.key for it; a letter matches either case (the page's
//         keys.js is generated from this table at build time: src/web/page_keys.cpp)
#include <array>
#include <string_view>

// AMBIENT_KEYS(ROW) expands ROW(NAME, GLFW, DOM) once a key, in viewer::Key order.
#define AMBIENT_KEYS(ROW)                                                                        \
  ROW(Space, SPACE, " ") ROW(Enter, ENTER, "Enter") ROW(Escape, ESCAPE, "Escape")                \
  ROW(Tab, TAB, "Tab") ROW(Backspace, BACKSPACE, "Backspace") ROW(Delete, DELETE, "Delete")      \
  ROW(Insert, INSERT, "Insert") ROW(Home, HOME, "Home") ROW(End, END, "End")                     \
  ROW(PageUp, PAGE_UP, "PageUp") ROW(PageDown, PAGE_DOWN, "PageDown")                            \
  ROW(Left, LEFT, "ArrowLeft") ROW(Right, RIGHT, "ArrowRight") ROW(Up, UP, "ArrowUp")            \
  ROW(Down, DOWN, "ArrowDown") ROW(A, A, "a") ROW(C, C, "c") ROW(E, E, "e") ROW(F, F, "f")       \
  ROW(H, H, "h") ROW(L, L, "l") ROW(P, P, "p") ROW(R, R, "r") ROW(V, V, "v") ROW(X, X, "x")      \
  ROW(Y, Y, "y") ROW(Z, Z, "z") ROW(F1, F1, "F1")

namespace ambient::viewer {

enum class Key {
#define AMBIENT_KEY_ENUM(name, glfw, dom) name,
  AMBIENT_KEYS(AMBIENT_KEY_ENUM)
#undef AMBIENT_KEY_ENUM
  Count
};

// one key's spellings, from the table
struct KeySpelling {
  Key key;
  std::string_view name;  // "PageUp", "A": as messages and the ImGui panels' help spell it
  std::string_view dom;   // KeyboardEvent.key: "PageUp", "a"
};

inline constexpr std::array<KeySpelling, static_cast<size_t>(Key::Count)> kKeys = {{
#define AMBIENT_KEY_ROW(name, glfw, dom) {Key::name, #name, dom},
    AMBIENT_KEYS(AMBIENT_KEY_ROW)
#undef AMBIENT_KEY_ROW
}};

}  // namespace ambient::viewer
