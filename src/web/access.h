#pragma once
// Who may use a server: the access token. Every bind needs one by default, 127.0.0.1
// included (the other users of a shared node reach localhost too): a random 128-bit one
// unless --token, --token-file or AMBIENT_SERVE_TOKEN gives it; --no-token turns it off. A
// request carries it as ?token=... (scripts, any path), as the page's cookie (set when the
// page is loaded with ?token=), or as "Authorization: token ...". Without it: 403.
// Which Host and Origin headers are accepted is request_guard.h.
#include <string>
#include <string_view>

namespace ambient::web {

struct Access {
  std::string bind = "127.0.0.1";
  std::string token;  // empty: no token needed (--no-token only)
  int port = 0;       // the port listened on, once known (it names the cookie)
};

// The environment variable a token may come from (not visible in `ps`, unlike --token).
inline constexpr const char* kTokenEnv = "AMBIENT_SERVE_TOKEN";

// Whether `address` reaches this machine only (127.0.0.1, ::1, localhost).
bool isLocalOnly(std::string_view address);
// 32 hex digits from the system's random source.
std::string randomToken();
// A token given by the user: 8 to 128 of [A-Za-z0-9_-]; an error message, or "" when good.
std::string checkToken(std::string_view token);
// The first line of the file at `path`, without surrounding white space. Throws
// std::invalid_argument when it cannot be read or is empty.
std::string readTokenFile(const std::string& path);
// The access of a server bound to `bind` with `token` (empty: a random one, unless
// `no_token`). Throws std::invalid_argument for a bad token, a token with no_token, or a
// `bind` that is neither an IP address nor "localhost".
Access makeAccess(const std::string& bind, const std::string& token, bool no_token = false);

// A request target split: "/files/a.png?token=x" -> path "/files/a.png"; query value by name.
std::string_view targetPath(std::string_view target);
std::string queryValue(std::string_view target, std::string_view name);
// The cookie that carries the token for the page of the server on `port`
// ("ambient-token-PORT": cookies are per host, not per port).
std::string cookieName(int port);
// The value of cookie `name` in a Cookie header ("a=1; b=2"), or "".
std::string cookieValue(std::string_view cookie_header, std::string_view name);
// The Set-Cookie value that gives the page its token: HttpOnly, SameSite=Strict, Path=/.
std::string tokenCookie(const Access& access);

// What a request shows of its token: the query, the Cookie and Authorization headers.
struct Credentials {
  std::string_view target, cookie, authorization;
};
// Whether a request may be served (some token it carries matches, compared in constant time).
bool allowed(const Access& access, const Credentials& request);
// The same for a target alone (the ?token= of scripts).
bool allowed(const Access& access, std::string_view target);

}  // namespace ambient::web
