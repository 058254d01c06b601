// Who may use the server (src/web/access.h), the rate limit, and which files downloads serve.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include "web/access.h"
#include "web/downloads.h"
#include "web/rate_limit.h"
#include "temp_dir_test.h"

using namespace ambient::web;

TEST(ServeAccess, EveryBindGetsARandomTokenUnlessNoTokenIsAsked) {
  // localhost included: the other users of a shared node reach it too
  for (const char* bind : {"127.0.0.1", "::1", "localhost", "127.0.0.2", "0.0.0.0", "192.168.1.5", "::"}) {
    const Access a = makeAccess(bind, "");
    EXPECT_EQ(a.token.size(), 32u) << bind;
    EXPECT_FALSE(allowed(a, "/")) << bind;
    EXPECT_TRUE(allowed(a, "/?token=" + a.token)) << bind;
  }
  const Access open = makeAccess("127.0.0.1", "", true);
  EXPECT_TRUE(open.token.empty());
  EXPECT_TRUE(allowed(open, "/status"));
  EXPECT_THROW(makeAccess("127.0.0.1", "a-given-token", true), std::invalid_argument);
  std::set<std::string> tokens;
  for (int i = 0; i < 20; ++i) tokens.insert(randomToken());
  EXPECT_EQ(tokens.size(), 20u);
}

TEST(ServeAccess, AGivenTokenIsRequired) {
  const Access a = makeAccess("127.0.0.1", "secret-token_1");
  EXPECT_EQ(a.token, "secret-token_1");
  EXPECT_FALSE(allowed(a, "/status"));
  EXPECT_FALSE(allowed(a, "/status?token=secret-token_"));       // a prefix
  EXPECT_FALSE(allowed(a, "/status?token=secret-token_12"));     // longer
  EXPECT_FALSE(allowed(a, "/status?tok=secret-token_1"));
  EXPECT_TRUE(allowed(a, "/status?token=secret-token_1"));
  EXPECT_TRUE(allowed(a, "/files/a.png?x=1&token=secret-token_1"));
  EXPECT_THROW(makeAccess("0.0.0.0", "short"), std::invalid_argument);
  EXPECT_THROW(makeAccess("0.0.0.0", "has space in it"), std::invalid_argument);
  EXPECT_THROW(makeAccess("0.0.0.0", "a&token=b-c-d"), std::invalid_argument);
  EXPECT_THROW(makeAccess("cluster-node", ""), std::invalid_argument);
  EXPECT_THROW(makeAccess("127.0.0.1; rm", ""), std::invalid_argument);
}

TEST(ServeAccess, TheTokenMayComeAsTheCookieOfThisPortOrAnAuthorizationHeader) {
  Access a = makeAccess("127.0.0.1", "secret-token_1");
  a.port = 8123;
  EXPECT_EQ(cookieName(8123), "ambient-token-8123");
  EXPECT_EQ(tokenCookie(a), "ambient-token-8123=secret-token_1; Path=/; HttpOnly; SameSite=Strict");
  EXPECT_TRUE(allowed(a, Credentials{"/ws", "x=1; ambient-token-8123=secret-token_1", ""}));
  EXPECT_TRUE(allowed(a, Credentials{"/ws", "ambient-token-8123=secret-token_1;y=2", ""}));
  // the cookie of another port's server, a wrong one, a prefix of the name
  EXPECT_FALSE(allowed(a, Credentials{"/ws", "ambient-token-8124=secret-token_1", ""}));
  EXPECT_FALSE(allowed(a, Credentials{"/ws", "ambient-token-8123=secret-token_2", ""}));
  EXPECT_FALSE(allowed(a, Credentials{"/ws", "xambient-token-8123=secret-token_1", ""}));
  EXPECT_TRUE(allowed(a, Credentials{"/status", "", "token secret-token_1"}));
  EXPECT_FALSE(allowed(a, Credentials{"/status", "", "Bearer secret-token_1"}));
  EXPECT_FALSE(allowed(a, Credentials{"/status", "", "token secret-token_"}));
  EXPECT_EQ(cookieValue("a=1; b=2", "b"), "2");
  EXPECT_EQ(cookieValue("a=1; b=2", "c"), "");
}

TEST(ServeAccess, ATokenFileGivesItsFirstLine) {
  const std::string path = ::testing::TempDir() + "/serve_token_file";
  std::ofstream(path) << "  from-a-file_123 \nsecond line\n";
  EXPECT_EQ(readTokenFile(path), "from-a-file_123");
  std::ofstream(path) << "\n";
  EXPECT_THROW(readTokenFile(path), std::invalid_argument);
  EXPECT_THROW(readTokenFile(path + "_missing"), std::invalid_argument);
}

TEST(ServeAccess, TargetsSplitIntoPathAndQuery) {
  EXPECT_EQ(targetPath("/files/a.png?token=x"), "/files/a.png");
  EXPECT_EQ(targetPath("/"), "/");
  EXPECT_EQ(queryValue("/?a=1&token=abc&token=def", "token"), "abc");
  EXPECT_EQ(queryValue("/?token", "token"), "");
  EXPECT_EQ(queryValue("/", "token"), "");
}

TEST(ServeRateLimit, BurstsPassTheExcessIsDropped) {
  RateLimit limit(100, 10);  // 100 a second, bursts of 10
  const auto t0 = RateLimit::Clock::now();
  int passed = 0;
  for (int i = 0; i < 50; ++i) passed += limit.allow(t0);
  EXPECT_EQ(passed, 10);
  // 0.1 s later: 10 more tokens
  passed = 0;
  for (int i = 0; i < 50; ++i) passed += limit.allow(t0 + std::chrono::milliseconds(100));
  EXPECT_EQ(passed, 10);
  // a steady 50 a second stays under the limit: every one passes
  passed = 0;
  for (int i = 1; i <= 100; ++i) passed += limit.allow(t0 + std::chrono::milliseconds(100 + 20 * i));
  EXPECT_EQ(passed, 100);
}

class ServeDownloads : public ambient::testing::TempDirTest {};

TEST_F(ServeDownloads, OnlyPlainVisibleFilesOfTheDirectory) {
  for (const char* bad : {"", ".", "..", "../x.png", "a/b.png", ".hidden", ".x.png.tmp-1-2.png", "a\\b", "q\"uote"})
    EXPECT_FALSE(safeFileName(bad)) << bad;
  EXPECT_TRUE(safeFileName("ambient_view.png"));
  EXPECT_TRUE(safeFileName("run 2.mp4"));
  EXPECT_TRUE(safeFileName("Überlauf φ.png"));
  EXPECT_FALSE(safeFileName("bad\xff\xfe.png"));  // not UTF-8: it could not go to the page

  namespace fs = std::filesystem;
  const fs::path root = file("");
  const fs::path dir = root / "out";
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "a.png") << "png";
  std::ofstream(dir / ".a.png.tmp-1-1") << "half written";
  std::ofstream(dir / "latin1-\xe9.png") << "not UTF-8";
  std::ofstream(root / "secret.txt") << "outside";
  fs::create_symlink(root / "secret.txt", dir / "link.txt");
  std::vector<std::string> skipped;
  const auto files = listExports(dir.string(), &skipped);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(skipped, std::vector<std::string>{"latin1-\xe9.png"});
  EXPECT_EQ(files[0].name, "a.png");
  EXPECT_EQ(files[0].bytes, 3u);
  EXPECT_EQ(exportFilePath(dir.string(), "a.png"), (dir / "a.png").string());
  EXPECT_EQ(exportFilePath(dir.string(), "link.txt"), "");    // a symlink out
  EXPECT_EQ(exportFilePath(dir.string(), "../secret.txt"), "");
  EXPECT_EQ(exportFilePath(dir.string(), "sub"), "");         // a directory
  EXPECT_EQ(exportFilePath(dir.string(), "missing.png"), "");
  EXPECT_STREQ(contentType("x.mp4"), "video/mp4");
  EXPECT_STREQ(contentType("x.toml"), "application/toml");
  EXPECT_STREQ(contentType("x"), "application/octet-stream");
}
