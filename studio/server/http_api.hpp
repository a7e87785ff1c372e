#pragma once
// The REST API under /api/v1 (docs/api.md) on a cpp-httplib server: routes, the access
// checks that run before them, and JSON errors for every failure.
#include <cstddef>
#include <functional>

#include "studio/server/access_policy.hpp"
#include "studio/server/api_error.hpp"
#include "studio/server/arena_service.hpp"
#include "studio/server/job_manager.hpp"
#include "studio/server/picture_service.hpp"

namespace httplib {
class Server;
}

namespace sms::server {

struct ApiContext {
  ArenaService& arenas;
  JobManager& jobs;
  PictureService& pictures;
  std::function<Json()> info;
  const AccessPolicy& access;
  std::size_t max_body_bytes;
};

void install_api(httplib::Server& server, ApiContext& context);

}  // namespace sms::server
