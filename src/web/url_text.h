#pragma once
// Text that crosses the network: percent-decoded request paths (a download link of "my run.png"
// arrives as "my%20run.png") and names checked to be UTF-8 before they go into a text frame
// (a WebSocket text frame that is not UTF-8 makes the page drop the connection).
#include <optional>
#include <string>
#include <string_view>

namespace ambient::web {

// "%20" -> ' ' and so on; nothing when an escape is malformed or there is a NUL byte, raw or
// escaped.
std::optional<std::string> percentDecode(std::string_view s);

// Every byte but A-Z a-z 0-9 - . _ ~ as %XX (RFC 3986's unreserved characters stay).
std::string percentEncode(std::string_view s);

// The Content-Disposition of a download of file `name`: its UTF-8 name (RFC 6266 filename*),
// and a plain-ASCII one for old clients.
std::string contentDisposition(std::string_view name);

// Whether `s` is well-formed UTF-8 (no overlong forms, no surrogates, at most U+10FFFF).
bool validUtf8(std::string_view s);

}  // namespace ambient::web
