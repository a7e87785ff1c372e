#pragma once
// Who may talk to the server: with a token configured, every request and WebSocket upgrade
// must carry it; browsers may only come from the studio's own origins (no other web page can
// drive a local studio, the classic localhost CSRF).
#include <string>
#include <vector>

namespace sms::server {

bool is_loopback_host(const std::string& host);

class AccessPolicy {
 public:
  AccessPolicy(std::string token, std::vector<std::string> allowed_origins) : token_(std::move(token)), origins_(std::move(allowed_origins)) {}
  // The origins a studio on host:port serves itself from, plus the extra ones given.
  static std::vector<std::string> own_origins(const std::string& host, int port, const std::vector<std::string>& extra);

  bool needs_token() const { return !token_.empty(); }
  // authorization: the Authorization header ("Bearer T"); query_token: the ?token= value.
  bool token_accepted(const std::string& authorization, const std::string& query_token) const;
  // An empty origin (a program, not a browser) is accepted.
  bool origin_accepted(const std::string& origin) const;

 private:
  std::string token_;
  std::vector<std::string> origins_;
};

// The value of cookie `name` in a Cookie header ("a=1; sms_token=abc" -> "abc").
std::string cookie_value(const std::string& header, const std::string& name);
inline constexpr const char* kTokenCookie = "sms_token";

// The value of `name` in a URL's query string ("/ws?token=abc" -> "abc"), percent-decoded.
std::string query_value(const std::string& target, const std::string& name);

}  // namespace sms::server
