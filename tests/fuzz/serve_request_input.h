#pragma once
// The body of the serve_request fuzz target (tests/fuzz/serve_request_fuzz.cpp), shared with
// the test that replays its seeds and regressions (tests/web/serve_guard_test.cpp). Input:
// five fields separated by '\n' (Host, Origin, Cookie, Authorization, the request target).
// Besides crashes it checks what must hold for any input, and aborts when it does not:
// - the token is accepted only when some source carries exactly it;
// - a Host is accepted only when its name is one of the server's own;
// - a download name decodes to what was encoded; JSON strings come out as UTF-8.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "web/access.h"
#include "web/json.h"
#include "web/request_guard.h"
#include "web/url_text.h"

namespace ambient::fuzz {
namespace request_detail {

using namespace ambient::web;

inline std::vector<std::string_view> fields(std::string_view s) {
  std::vector<std::string_view> f;
  for (int i = 0; i < 4; ++i) {
    const size_t nl = s.find('\n');
    f.push_back(s.substr(0, nl));
    s = nl == std::string_view::npos ? std::string_view() : s.substr(nl + 1);
  }
  f.push_back(s);
  return f;
}

inline void require(bool holds) {
  if (!holds) std::abort();
}

}  // namespace request_detail

inline void checkServeRequest(const uint8_t* data, size_t size) {
  using namespace ambient::web;
  using namespace request_detail;
  static const LocalNames names = localNames("127.0.0.1", {"proxy.lab"}, {"https://proxy.lab"});
  static Access access = [] {
    Access a = makeAccess("127.0.0.1", "fuzz-token-123");
    a.port = 8080;
    return a;
  }();
  const std::vector<std::string_view> f = fields({reinterpret_cast<const char*>(data), size});
  const std::string_view host = f[0], origin = f[1], cookie = f[2], auth = f[3], target = f[4];

  // the token: accepted only when one source holds exactly it
  if (allowed(access, Credentials{target, cookie, auth})) {
    require(queryValue(target, "token") == access.token || cookieValue(cookie, cookieName(8080)) == access.token ||
            auth == "token " + access.token);
  }
  // the Host: accepted only when it names the server
  const std::string name = hostName(host);
  if (hostAllowed(names, host)) require(std::find(names.hosts.begin(), names.hosts.end(), name) != names.hosts.end());
  for (char c : name) require(!(c >= 'A' && c <= 'Z'));
  (void)originAllowed(names, origin, host);
  (void)checkOrigin(origin);

  // download names and JSON
  const std::string path(targetPath(target));
  if (const auto decoded = percentDecode(path)) require(percentDecode(percentEncode(*decoded)) == *decoded);
  require(validUtf8(jsonString(target)));
  (void)contentDisposition(path);
}

}  // namespace ambient::fuzz
