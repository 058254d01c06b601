#pragma once
// The headers every response of the server carries, the WebSocket's 101 included: the page
// loads nothing but its own files and connects nowhere but to its server
// (Content-Security-Policy), no other site may frame it (frame-ancestors, X-Frame-Options for
// older browsers), no URL with the token leaves as a Referer, and nothing is sniffed into
// another content type.
#include <boost/beast/http/field.hpp>

namespace ambient::web {

inline constexpr const char* kContentSecurityPolicy =
    "default-src 'self'; frame-ancestors 'none'; base-uri 'none'; form-action 'none'";

// `Fields`: any Beast message or header (a response, the WebSocket's response_type)
template <class Fields>
void addSecurityHeaders(Fields& m) {
  namespace http = boost::beast::http;
  m.set(http::field::server, "ambient");
  m.set("Content-Security-Policy", kContentSecurityPolicy);
  m.set(http::field::x_frame_options, "DENY");
  m.set("Referrer-Policy", "no-referrer");
  m.set("X-Content-Type-Options", "nosniff");
  m.set(http::field::cache_control, "no-store");
}

}  // namespace ambient::web
