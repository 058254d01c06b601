// Binding and token checks.
#include "web/access.h"

#include <arpa/inet.h>

#include <cctype>
#include <random>
#include <stdexcept>

namespace ambient::web {

bool isLocalOnly(std::string_view a) { return a == "127.0.0.1" || a == "::1" || a == "localhost"; }

std::string randomToken() {
  std::random_device device;  // /dev/urandom
  static const char* hex = "0123456789abcdef";
  std::string t;
  for (int i = 0; i < 32; ++i) t += hex[device() & 15u];
  return t;
}

std::string checkToken(std::string_view token) {
  if (token.size() < 8 || token.size() > 128) return "--token must have 8 to 128 characters";
  for (char c : token)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_')
      return "--token may hold only letters, digits, '-' and '_'";
  return "";
}

Access makeAccess(const std::string& bind, const std::string& token) {
  unsigned char address[16];
  if (bind != "localhost" && inet_pton(AF_INET, bind.c_str(), address) != 1 && inet_pton(AF_INET6, bind.c_str(), address) != 1)
    throw std::invalid_argument("--bind " + bind + ": not an IPv4 or IPv6 address (e.g. 127.0.0.1, 0.0.0.0, ::1)");
  if (!token.empty()) {
    const std::string why = checkToken(token);
    if (!why.empty()) throw std::invalid_argument(why);
  }
  Access a;
  a.bind = bind;
  a.token = !token.empty() ? token : isLocalOnly(bind) ? "" : randomToken();
  return a;
}

std::string_view targetPath(std::string_view target) { return target.substr(0, target.find('?')); }

std::string queryValue(std::string_view target, std::string_view name) {
  const size_t q = target.find('?');
  if (q == std::string_view::npos) return "";
  std::string_view query = target.substr(q + 1);
  // name=value pairs separated by '&'; the first match counts; values are used undecoded
  // (tokens and file names need no escapes)
  while (!query.empty()) {
    const size_t amp = query.find('&');
    const std::string_view pair = query.substr(0, amp);
    const size_t eq = pair.find('=');
    if (pair.substr(0, eq) == name) return eq == std::string_view::npos ? "" : std::string(pair.substr(eq + 1));
    if (amp == std::string_view::npos) break;
    query.remove_prefix(amp + 1);
  }
  return "";
}

bool allowed(const Access& access, std::string_view target) {
  if (access.token.empty()) return true;
  const std::string given = queryValue(target, "token");
  // constant time in the token's content: every character is looked at
  unsigned diff = given.size() == access.token.size() ? 0u : 1u;
  for (size_t i = 0; i < access.token.size(); ++i)
    diff |= static_cast<unsigned char>(access.token[i]) ^ static_cast<unsigned char>(i < given.size() ? given[i] : 0);
  return diff == 0;
}

}  // namespace ambient::web
