// Binding, tokens, and where a request carries its token.
#include "web/access.h"

#include <arpa/inet.h>

#include <cctype>
#include <fstream>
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
  if (token.size() < 8 || token.size() > 128) return "the token must have 8 to 128 characters";
  for (char c : token)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_')
      return "the token may hold only letters, digits, '-' and '_'";
  return "";
}

std::string readTokenFile(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line)) throw std::invalid_argument("--token-file " + path + ": cannot be read, or is empty");
  const size_t a = line.find_first_not_of(" \t\r"), b = line.find_last_not_of(" \t\r");
  if (a == std::string::npos) throw std::invalid_argument("--token-file " + path + ": its first line is empty");
  return line.substr(a, b - a + 1);
}

Access makeAccess(const std::string& bind, const std::string& token, bool no_token) {
  unsigned char address[16];
  if (bind != "localhost" && inet_pton(AF_INET, bind.c_str(), address) != 1 && inet_pton(AF_INET6, bind.c_str(), address) != 1)
    throw std::invalid_argument("--bind " + bind + ": not an IPv4 or IPv6 address (e.g. 127.0.0.1, 0.0.0.0, ::1)");
  if (!token.empty()) {
    if (no_token) throw std::invalid_argument("--no-token and a token (--token, --token-file or " + std::string(kTokenEnv) + ") contradict each other");
    const std::string why = checkToken(token);
    if (!why.empty()) throw std::invalid_argument(why);
  }
  Access a;
  a.bind = bind;
  a.token = !token.empty() ? token : no_token ? "" : randomToken();
  return a;
}

std::string_view targetPath(std::string_view target) { return target.substr(0, target.find('?')); }

std::string queryValue(std::string_view target, std::string_view name) {
  const size_t q = target.find('?');
  if (q == std::string_view::npos) return "";
  std::string_view query = target.substr(q + 1);
  // name=value pairs separated by '&'; the first match counts; values are used undecoded
  // (tokens need no escapes)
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

std::string cookieName(int port) { return "ambient-token-" + std::to_string(port); }

std::string cookieValue(std::string_view header, std::string_view name) {
  // "a=1; b=2": pairs separated by ';', white space around them ignored
  while (!header.empty()) {
    const size_t semi = header.find(';');
    std::string_view pair = header.substr(0, semi);
    while (!pair.empty() && pair.front() == ' ') pair.remove_prefix(1);
    const size_t eq = pair.find('=');
    if (eq != std::string_view::npos && pair.substr(0, eq) == name) return std::string(pair.substr(eq + 1));
    if (semi == std::string_view::npos) break;
    header.remove_prefix(semi + 1);
  }
  return "";
}

std::string tokenCookie(const Access& access) {
  return cookieName(access.port) + "=" + access.token + "; Path=/; HttpOnly; SameSite=Strict";
}

namespace {

// constant time in the token's content: every character is looked at
bool sameToken(const std::string& expected, std::string_view given) {
  unsigned diff = given.size() == expected.size() ? 0u : 1u;
  for (size_t i = 0; i < expected.size(); ++i)
    diff |= static_cast<unsigned char>(expected[i]) ^ static_cast<unsigned char>(i < given.size() ? given[i] : 0);
  return diff == 0;
}

}  // namespace

bool allowed(const Access& access, const Credentials& r) {
  if (access.token.empty()) return true;
  const std::string_view scheme = "token ";
  const std::string_view auth = r.authorization.substr(0, scheme.size()) == scheme ? r.authorization.substr(scheme.size()) : "";
  // each source is compared, so the time does not say which one carried it
  const bool by_query = sameToken(access.token, queryValue(r.target, "token"));
  const bool by_cookie = sameToken(access.token, cookieValue(r.cookie, cookieName(access.port)));
  const bool by_header = sameToken(access.token, auth);
  return by_query || by_cookie || by_header;
}

bool allowed(const Access& access, std::string_view target) { return allowed(access, Credentials{target, "", ""}); }

}  // namespace ambient::web
