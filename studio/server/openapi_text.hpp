#pragma once
// docs/openapi.yaml as the server was built with it, for GET /api/v1/openapi.yaml.
#include <string_view>

namespace sms::server {

std::string_view openapi_yaml();

}  // namespace sms::server
