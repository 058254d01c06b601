#pragma once
// Which Host and Origin headers a server accepts (Jupyter's checks). A request whose Host is
// not one of the server's own names is refused: that closes DNS rebinding, where a page of
// evil.example has its name re-pointed at 127.0.0.1 and then reads the server as its own
// origin. A WebSocket upgrade (and any request that says its Origin) from a page of another
// origin is refused: that keeps every web page the user visits from driving the session.
#include <string>
#include <string_view>
#include <vector>

#include "web/access.h"

namespace ambient::web {

// The names a server answers to, lower case: localhost, 127.0.0.1, ::1, the bound address,
// the machine's host name, the --allow-host ones, and for a bind to every address
// (0.0.0.0, ::) the addresses of every interface.
struct LocalNames {
  std::vector<std::string> hosts;
  std::vector<std::string> origins;  // --allow-origin: other pages allowed (a reverse proxy)
};

// The names of a server bound to `bind`, with the user's extra hosts and origins.
LocalNames localNames(const std::string& bind, const std::vector<std::string>& allow_hosts,
                      const std::vector<std::string>& allow_origins);

// The host name of a Host header, lower case, without port or IPv6 brackets
// ("[::1]:8080" -> "::1", "LocalHost:80" -> "localhost"); "" when malformed.
std::string hostName(std::string_view host_header);

// Whether the Host header names this server.
bool hostAllowed(const LocalNames& names, std::string_view host_header);

// Whether a request with this Origin may be served. No Origin (a script, a navigation) is
// allowed: browsers always send one with a WebSocket or a cross-origin fetch. Otherwise it
// must be the page's own origin (http:// and the request's Host) or an --allow-origin one;
// "null" (a sandboxed frame, a file:// page) never is.
bool originAllowed(const LocalNames& names, std::string_view origin, std::string_view host_header);

// An --allow-origin value: scheme://host[:port], no path; an error message, or "".
std::string checkOrigin(std::string_view origin);

}  // namespace ambient::web
