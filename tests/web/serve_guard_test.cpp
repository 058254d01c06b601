// Which Host and Origin headers the server accepts (src/web/request_guard.h), and the text
// that crosses the network (src/web/url_text.h, json.h).
#include <gtest/gtest.h>

#include <unistd.h>

#include "fuzz/fuzz_inputs.h"
#include "fuzz/serve_request_input.h"
#include "web/json.h"
#include "web/request_guard.h"
#include "web/url_text.h"

using namespace ambient::web;

TEST(ServeGuard, HostNamesLoseTheirPortAndCase) {
  EXPECT_EQ(hostName("LocalHost:8080"), "localhost");
  EXPECT_EQ(hostName("127.0.0.1"), "127.0.0.1");
  EXPECT_EQ(hostName("[::1]:80"), "::1");
  EXPECT_EQ(hostName("[::1]"), "::1");
  for (const char* bad : {"", ":80", "a:b", "a:80:90", "[::1", "[::1]x", "[zz]:1", "::1", "a b", "a/b", "a\r\nX: 1", "a:123456"})
    EXPECT_EQ(hostName(bad), "") << bad;
}

TEST(ServeGuard, OnlyTheServersOwnNamesAreAnswered) {
  const LocalNames n = localNames("127.0.0.1", {"proxy.lab"}, {});
  for (const char* host : {"localhost:8080", "127.0.0.1:8080", "[::1]:8080", "LOCALHOST", "proxy.lab:443"})
    EXPECT_TRUE(hostAllowed(n, host)) << host;
  char name[256] = {};
  ASSERT_EQ(gethostname(name, sizeof name - 1), 0);
  EXPECT_TRUE(hostAllowed(n, std::string(name) + ":8080"));
  // DNS rebinding: a name of the attacker's that now points here; another address; none
  for (const char* host : {"evil.example", "evil.example:8080", "localhost.evil.example", "127.0.0.2:8080", "10.0.0.1", ""})
    EXPECT_FALSE(hostAllowed(n, host)) << host;
  // a bind to one address answers to it; a bind to every address to the interfaces' ones
  EXPECT_TRUE(hostAllowed(localNames("127.0.0.2", {}, {}), "127.0.0.2:9000"));
  EXPECT_TRUE(hostAllowed(localNames("0.0.0.0", {}, {}), "127.0.0.1:9000"));
  EXPECT_FALSE(hostAllowed(localNames("0.0.0.0", {}, {}), "evil.example:9000"));
}

TEST(ServeGuard, OnlyThePagesOwnOriginOrAnAllowedOneMayConnect) {
  const LocalNames n = localNames("127.0.0.1", {}, {"https://proxy.lab/"});
  EXPECT_TRUE(originAllowed(n, "", "127.0.0.1:8080"));  // a script: no Origin
  EXPECT_TRUE(originAllowed(n, "http://127.0.0.1:8080", "127.0.0.1:8080"));
  EXPECT_TRUE(originAllowed(n, "http://LOCALHOST:8080", "localhost:8080"));
  EXPECT_TRUE(originAllowed(n, "https://proxy.lab", "127.0.0.1:8080"));
  // another site, another port of this host, https for an http page, null, a look-alike
  for (const char* origin : {"http://evil.example", "http://127.0.0.1:8081", "https://127.0.0.1:8080", "null",
                             "http://127.0.0.1:8080.evil.example", "http://127.0.0.1"})
    EXPECT_FALSE(originAllowed(n, origin, "127.0.0.1:8080")) << origin;
  EXPECT_EQ(checkOrigin("https://proxy.lab:8443"), "");
  for (const char* bad : {"proxy.lab", "ftp://proxy.lab", "https://", "https://a/b", "https://a b"})
    EXPECT_NE(checkOrigin(bad), "") << bad;
}

TEST(ServeText, PercentEscapesDecodeAndMalformedOnesAreRefused) {
  EXPECT_EQ(percentDecode("run%202.mp4"), "run 2.mp4");
  EXPECT_EQ(percentDecode("%C3%BCber.png"), "\xc3\xbc" "ber.png");
  EXPECT_EQ(percentDecode("plain"), "plain");
  EXPECT_EQ(percentDecode("%2e%2e%2fx"), "../x");  // decoded, then refused as a file name
  for (const char* bad : {"%", "%2", "%zz", "a%00b", "%g0"}) EXPECT_FALSE(percentDecode(bad)) << bad;
  EXPECT_EQ(percentEncode("run 2/ü.png"), "run%202%2F%C3%BC.png");
  EXPECT_EQ(percentDecode(percentEncode("a b&c=d\xe2\x82\xac")), "a b&c=d\xe2\x82\xac");
  EXPECT_EQ(contentDisposition("φ 1.png"), "attachment; filename=\"__ 1.png\"; filename*=UTF-8''%CF%86%201.png");
}

TEST(ServeText, Utf8IsCheckedStrictly) {
  for (const char* good : {"", "abc", "\xc3\xbc", "\xe2\x82\xac", "\xf0\x9f\x98\x80"}) EXPECT_TRUE(validUtf8(good)) << good;
  // a lone continuation, a cut-off sequence, overlong '/', a surrogate, past U+10FFFF, 0xff
  for (const char* bad : {"\x80", "\xc3", "\xe2\x82", "\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xff"})
    EXPECT_FALSE(validUtf8(bad)) << bad;
  // JSON strings are UTF-8 whatever they were given
  EXPECT_EQ(jsonString("a\xffz"), "\"a?z\"");
  EXPECT_EQ(jsonString("\xc3\xbc"), "\"\xc3\xbc\"");
}

TEST(ServeGuard, FuzzSeedsAndRegressionsKeepTheirInvariants) {
  // each input through the fuzz target's body, which aborts when an invariant breaks
  int files = 0;
  for (const auto& f : ambient::fuzz::inputsOf("serve_request")) {
    const std::string bytes = ambient::fuzz::bytesOf(f);
    ambient::fuzz::checkServeRequest(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    ++files;
  }
  EXPECT_GE(files, 5) << "the committed serve_request seeds and regressions are missing";
  // the regression: a raw NUL in a path is refused like an escaped one
  EXPECT_FALSE(percentDecode(std::string_view("a\0b", 3)));
}
