// The page's key map is the C++ key table (src/viewer/keys.h): keys.js, generated at build
// time and embedded with the page, maps every key's browser spelling (and a letter's other
// case) to the name the server parses, and the page loads it before the script that uses it.
#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "viewer/keys.h"
#include "web/messages.h"
#include "web/page_assets.h"

namespace {

using namespace ambient;

std::string asset(const std::string& name) {
  const auto a = web::pageAsset(name);
  return a ? std::string(a->body) : std::string();
}

TEST(ServePageKeys, KeysJsMapsEveryKeyOfTheTableToItsMessageName) {
  const std::string js = asset("keys.js");
  ASSERT_FALSE(js.empty()) << "keys.js is not embedded";
  EXPECT_EQ(web::pageAsset("keys.js")->content_type.substr(0, 15), "text/javascript");
  for (const viewer::KeySpelling& k : viewer::kKeys) {
    const std::string row = "\"" + std::string(k.dom) + "\": \"" + std::string(k.name) + "\"";
    EXPECT_NE(js.find(row), std::string::npos) << row;
    // the name is what the server parses
    EXPECT_EQ(web::keyByName(k.name), k.key) << k.name;
    if (k.dom.size() == 1 && std::isalpha(static_cast<unsigned char>(k.dom[0]))) {
      const std::string upper = "\"" + std::string(1, char(std::toupper(k.dom[0]))) + "\": \"" + std::string(k.name) + "\"";
      EXPECT_NE(js.find(upper), std::string::npos) << upper;
    }
  }
}

TEST(ServePageKeys, KeysJsHasNoKeyTheTableLacks) {
  // one row a spelling: the table's rows and the letters' other cases, nothing else
  const std::string js = asset("keys.js");
  size_t rows = 0, letters = 0;
  for (size_t at = js.find("\": \""); at != std::string::npos; at = js.find("\": \"", at + 1)) ++rows;
  for (const viewer::KeySpelling& k : viewer::kKeys)
    letters += k.dom.size() == 1 && std::isalpha(static_cast<unsigned char>(k.dom[0]));
  EXPECT_EQ(rows, viewer::kKeys.size() + letters);
}

TEST(ServePageKeys, ThePageLoadsTheMapBeforeTheScriptThatUsesIt) {
  const std::string html = asset("index.html"), client = asset("client.js");
  const size_t keys = html.find("<script src=\"keys.js\">"), script = html.find("<script src=\"client.js\">");
  ASSERT_NE(keys, std::string::npos);
  ASSERT_NE(script, std::string::npos);
  EXPECT_LT(keys, script);
  EXPECT_NE(client.find("ambientKeys[e.key]"), std::string::npos);
  // no second key list in the page: the old regex of letters is gone
  EXPECT_EQ(client.find("[acefhlprvxyz]"), std::string::npos);
}

}  // namespace
