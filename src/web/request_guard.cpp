// Host and Origin checks.
#include "web/request_guard.h"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>

namespace ambient::web {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool digits(std::string_view s) {
  return !s.empty() && s.size() <= 5 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// a DNS name or an IPv4 address: letters, digits, '-', '_', '.'
bool plainHost(std::string_view s) {
  return !s.empty() && s.size() <= 253 && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
  });
}

// the addresses of every interface of this machine, as inet_ntop writes them
void addInterfaceAddresses(std::vector<std::string>& hosts) {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return;
  for (const ifaddrs* i = list; i; i = i->ifa_next) {
    if (!i->ifa_addr) continue;
    char text[INET6_ADDRSTRLEN] = {};
    const int family = i->ifa_addr->sa_family;
    if (family == AF_INET) inet_ntop(AF_INET, &reinterpret_cast<const sockaddr_in*>(i->ifa_addr)->sin_addr, text, sizeof text);
    else if (family == AF_INET6) inet_ntop(AF_INET6, &reinterpret_cast<const sockaddr_in6*>(i->ifa_addr)->sin6_addr, text, sizeof text);
    if (text[0]) hosts.push_back(lower(text));
  }
  freeifaddrs(list);
}

}  // namespace

LocalNames localNames(const std::string& bind, const std::vector<std::string>& allow_hosts,
                      const std::vector<std::string>& allow_origins) {
  LocalNames n;
  n.hosts = {"localhost", "127.0.0.1", "::1", lower(bind)};
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) == 0 && name[0]) n.hosts.push_back(lower(name));
  if (bind == "0.0.0.0" || bind == "::") addInterfaceAddresses(n.hosts);
  for (const std::string& h : allow_hosts) n.hosts.push_back(lower(h));
  for (const std::string& o : allow_origins) {
    std::string v = lower(o);
    while (!v.empty() && v.back() == '/') v.pop_back();
    n.origins.push_back(v);
  }
  return n;
}

std::string hostName(std::string_view h) {
  // "[v6]" or "[v6]:port"
  if (!h.empty() && h.front() == '[') {
    const size_t close = h.find(']');
    if (close == std::string_view::npos) return "";
    const std::string_view rest = h.substr(close + 1);
    if (!rest.empty() && !(rest.front() == ':' && digits(rest.substr(1)))) return "";
    const std::string v6(h.substr(1, close - 1));
    unsigned char address[16];
    return inet_pton(AF_INET6, v6.c_str(), address) == 1 ? lower(v6) : "";
  }
  // "name" or "name:port"
  const size_t colon = h.find(':');
  const std::string_view name = h.substr(0, colon);
  if (colon != std::string_view::npos && !digits(h.substr(colon + 1))) return "";
  return plainHost(name) ? lower(name) : "";
}

bool hostAllowed(const LocalNames& names, std::string_view host_header) {
  const std::string name = hostName(host_header);
  return !name.empty() && std::find(names.hosts.begin(), names.hosts.end(), name) != names.hosts.end();
}

bool originAllowed(const LocalNames& names, std::string_view origin, std::string_view host_header) {
  if (origin.empty()) return true;
  const std::string o = lower(origin);
  if (o == "http://" + lower(host_header)) return true;
  return std::find(names.origins.begin(), names.origins.end(), o) != names.origins.end();
}

std::string checkOrigin(std::string_view origin) {
  const size_t sep = origin.find("://");
  const std::string_view scheme = origin.substr(0, sep);
  if (sep == std::string_view::npos || (scheme != "http" && scheme != "https"))
    return "--allow-origin " + std::string(origin) + ": not an origin (http://host[:port] or https://host[:port])";
  std::string_view rest = origin.substr(sep + 3);
  while (!rest.empty() && rest.back() == '/') rest.remove_suffix(1);
  if (hostName(rest).empty())
    return "--allow-origin " + std::string(origin) + ": not an origin (http://host[:port] or https://host[:port], no path)";
  return "";
}

}  // namespace ambient::web
