#pragma once
// Who may use a server: the address it binds and the access token. On 127.0.0.1 (the
// default), ::1 or localhost only this machine's users reach it (an SSH tunnel brings a
// laptop there), so no token is needed unless one was given. Any other address exposes it:
// then a token is required, a random one unless --token sets it, and every request (the page,
// the socket, the status, the downloads) must carry it as ?token=... or it is refused (403).
#include <string>
#include <string_view>

namespace ambient::web {

struct Access {
  std::string bind = "127.0.0.1";
  std::string token;  // empty: no token needed
};

// Whether `address` reaches this machine only (127.0.0.1, ::1, localhost).
bool isLocalOnly(std::string_view address);
// 32 hex digits from the system's random source.
std::string randomToken();
// A token given with --token: 8 to 128 of [A-Za-z0-9_-]; an error message, or "" when good.
std::string checkToken(std::string_view token);
// The access of a server bound to `bind` with `token` (may be empty): a random token for a
// non-local bind without one. Throws std::invalid_argument for a bad --token, or a `bind`
// that is neither an IP address nor "localhost".
Access makeAccess(const std::string& bind, const std::string& token);

// A request target split: "/files/a.png?token=x" -> path "/files/a.png"; query value by name.
std::string_view targetPath(std::string_view target);
std::string queryValue(std::string_view target, std::string_view name);
// Whether a request for `target` may be served (the token matches, compared in constant time).
bool allowed(const Access& access, std::string_view target);

}  // namespace ambient::web
