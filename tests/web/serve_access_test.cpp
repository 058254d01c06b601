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

TEST(ServeAccess, ALocalBindNeedsNoTokenAnyOtherAddressARandomOne) {
  EXPECT_TRUE(makeAccess("127.0.0.1", "").token.empty());
  EXPECT_TRUE(makeAccess("::1", "").token.empty());
  EXPECT_TRUE(makeAccess("localhost", "").token.empty());
  // another loopback address, the machine's own address, every address: a token
  for (const char* bind : {"127.0.0.2", "0.0.0.0", "192.168.1.5", "::"}) {
    const Access a = makeAccess(bind, "");
    EXPECT_EQ(a.token.size(), 32u) << bind;
    EXPECT_FALSE(allowed(a, "/")) << bind;
    EXPECT_TRUE(allowed(a, "/?token=" + a.token)) << bind;
  }
  std::set<std::string> tokens;
  for (int i = 0; i < 20; ++i) tokens.insert(randomToken());
  EXPECT_EQ(tokens.size(), 20u);
}

TEST(ServeAccess, AGivenTokenIsRequiredEvenLocally) {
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

  namespace fs = std::filesystem;
  const fs::path root = file("");
  const fs::path dir = root / "out";
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "a.png") << "png";
  std::ofstream(dir / ".a.png.tmp-1-1") << "half written";
  std::ofstream(root / "secret.txt") << "outside";
  fs::create_symlink(root / "secret.txt", dir / "link.txt");
  const auto files = listExports(dir.string());
  ASSERT_EQ(files.size(), 1u);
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
