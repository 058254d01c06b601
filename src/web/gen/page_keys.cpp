// Writes the page's key map, keys.js, from the C++ key table (viewer/keys.h), at build time:
// the page then sends exactly the names the server parses. Run by src/web/CMakeLists.txt as
// `ambient_page_keys OUT.js`; the file is embedded with the page's own files.
#include <cctype>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>

#include "viewer/keys.h"

namespace {

// a JavaScript string literal of plain text
std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// one property a spelling: KeyboardEvent.key -> the message's name; a letter both cases
void row(std::ostream& out, std::string_view dom, std::string_view name) {
  out << "  " << quoted(dom) << ": " << quoted(name) << ",\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: ambient_page_keys OUT.js\n";
    return 2;
  }
  std::ofstream out(argv[1]);
  out << "// generated at build time from src/viewer/keys.h by src/web/gen/page_keys.cpp: do not edit\n"
         "// KeyboardEvent.key -> the key's name in the page's messages (\"k NAME DOWN\", web/messages.h)\n"
         "const ambientKeys = Object.freeze({\n";
  for (const ambient::viewer::KeySpelling& k : ambient::viewer::kKeys) {
    row(out, k.dom, k.name);
    const unsigned char c = k.dom.size() == 1 ? static_cast<unsigned char>(k.dom[0]) : 0;
    if (std::isalpha(c)) row(out, std::string(1, static_cast<char>(std::toupper(c))), k.name);
  }
  out << "});\n";
  out.close();
  if (!out) {
    std::cerr << "ambient_page_keys: cannot write " << argv[1] << "\n";
    return 1;
  }
  return 0;
}
