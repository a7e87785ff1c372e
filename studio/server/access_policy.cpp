#include "studio/server/access_policy.hpp"

#include <algorithm>

namespace sms::server {

namespace {

// Compares in time independent of where the strings differ, so the token cannot be guessed
// byte by byte from response times.
bool same_secret(const std::string& a, const std::string& b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff |= static_cast<unsigned char>(x ^ y);
  }
  return diff == 0;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string percent_decoded(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && hex_digit(s[i + 1]) >= 0 && hex_digit(s[i + 2]) >= 0) {
      out.push_back(static_cast<char>(hex_digit(s[i + 1]) * 16 + hex_digit(s[i + 2])));
      i += 2;
    } else {
      out.push_back(s[i] == '+' ? ' ' : s[i]);
    }
  }
  return out;
}

}  // namespace

bool is_loopback_host(const std::string& host) {
  return host == "127.0.0.1" || host == "::1" || host == "localhost" || host.rfind("127.", 0) == 0;
}

std::vector<std::string> AccessPolicy::own_origins(const std::string& host, int port, const std::vector<std::string>& extra) {
  const std::string p = ":" + std::to_string(port);
  std::vector<std::string> origins{"http://127.0.0.1" + p, "http://localhost" + p, "http://[::1]" + p};
  if (!is_loopback_host(host) && host != "0.0.0.0" && host != "::") origins.push_back("http://" + host + p);
  origins.insert(origins.end(), extra.begin(), extra.end());
  return origins;
}

bool AccessPolicy::token_accepted(const std::string& authorization, const std::string& query_token) const {
  if (token_.empty()) return true;
  if (authorization.empty() && query_token.empty()) return false;
  const std::string bearer = "Bearer ";
  if (authorization.rfind(bearer, 0) == 0 && same_secret(authorization.substr(bearer.size()), token_)) return true;
  return !query_token.empty() && same_secret(query_token, token_);
}

bool AccessPolicy::origin_accepted(const std::string& origin) const {
  if (origin.empty()) return true;
  // A bound wildcard address serves any host name, so the origin's port alone cannot be
  // trusted; only the listed origins are.
  return std::find(origins_.begin(), origins_.end(), origin) != origins_.end();
}

std::string cookie_value(const std::string& header, const std::string& name) {
  std::size_t start = 0;
  while (start < header.size()) {
    const auto end = std::min(header.find(';', start), header.size());
    std::string pair = header.substr(start, end - start);
    pair.erase(0, pair.find_first_not_of(' '));
    const auto eq = pair.find('=');
    if (eq != std::string::npos && pair.substr(0, eq) == name) return pair.substr(eq + 1);
    start = end + 1;
  }
  return {};
}

std::string query_value(const std::string& target, const std::string& name) {
  const auto q = target.find('?');
  if (q == std::string::npos) return {};
  std::size_t start = q + 1;
  while (start <= target.size()) {
    const auto end = std::min(target.find('&', start), target.size());
    const std::string pair = target.substr(start, end - start);
    const auto eq = pair.find('=');
    if (pair.substr(0, eq) == name) return eq == std::string::npos ? std::string() : percent_decoded(pair.substr(eq + 1));
    start = end + 1;
  }
  return {};
}

}  // namespace sms::server
