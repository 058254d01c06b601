// JsonWriter (src/web/json.h), the one writer of the server's JSON: commas between the members
// and the elements of every container, keys and strings escaped, numbers finite or null.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "web/json.h"

using ambient::web::JsonWriter;

TEST(ServeJson, MembersAndElementsAreSeparatedAtEveryDepth) {
  JsonWriter j;
  j.begin().field("type", "files").key("files").beginArray();
  for (int i = 0; i < 3; ++i) j.begin().field("name", "f" + std::to_string(i)).field("bytes", i * 10).end();
  j.endArray().key("empty").begin().end().key("none").beginArray().endArray().end();
  EXPECT_EQ(j.str(),
            R"({"type":"files","files":[{"name":"f0","bytes":0},{"name":"f1","bytes":10},{"name":"f2","bytes":20}],)"
            R"("empty":{},"none":[]})");
}

TEST(ServeJson, ValuesKeepTheirKinds) {
  const uint32_t ping = 4000000000u;
  const std::string text = JsonWriter()
                               .begin()
                               .field("ok", false)
                               .field("yes", true)
                               .field("id", ping)
                               .field("big", -9000000000LL)
                               .field("t", 0.25)
                               .field("nan", std::nan(""))
                               .field("inf", std::numeric_limits<double>::infinity())
                               .end()
                               .str();
  EXPECT_EQ(text, R"({"ok":false,"yes":true,"id":4000000000,"big":-9000000000,"t":0.25,"nan":null,"inf":null})");
}

TEST(ServeJson, KeysAndStringsAreEscaped) {
  JsonWriter j;
  j.begin().field("a\"b", "line\nbreak \\ \"quoted\"").key("list").beginArray().value("x").value(1).value(false).endArray().end();
  EXPECT_EQ(j.str(), R"({"a\"b":"line\u000abreak \\ \"quoted\"","list":["x",1,false]})");
}
