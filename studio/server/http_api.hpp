#pragma once
// The REST API under /api/v1 (docs/api.md) on a cpp-httplib server: routes, the access
// checks that run before them, and JSON errors for every failure.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "studio/server/access_policy.hpp"
#include "studio/server/api_error.hpp"
#include "studio/server/arena_service.hpp"
#include "studio/server/assessment_jobs.hpp"
#include "studio/server/job_manager.hpp"
#include "studio/server/picture_service.hpp"
#include "studio/server/simulate_service.hpp"

namespace httplib {
class Server;
struct Request;
struct Response;
}  // namespace httplib

namespace sms::server {

using RouteHandler = std::function<void(const httplib::Request&, httplib::Response&)>;

// The API's routes, registered by their OpenAPI path templates (docs/openapi.yaml): each
// parameter in braces becomes the pattern of its kind, and GET /api/v1/info lists them, so a
// route cannot be added without the tests finding whether it is described.
class Routes {
 public:
  explicit Routes(httplib::Server& server) : server_(server) {}
  void Get(const std::string& path, RouteHandler handler) { add("GET", path, std::move(handler)); }
  void Post(const std::string& path, RouteHandler handler) { add("POST", path, std::move(handler)); }
  void Put(const std::string& path, RouteHandler handler) { add("PUT", path, std::move(handler)); }
  void Patch(const std::string& path, RouteHandler handler) { add("PATCH", path, std::move(handler)); }
  void Delete(const std::string& path, RouteHandler handler) { add("DELETE", path, std::move(handler)); }
  // [{"method": "GET", "path": "/api/v1/arenas/{arena_id}"}, ...] in the order they were added.
  Json list() const;

 private:
  void add(const char* method, const std::string& path, RouteHandler handler);
  httplib::Server& server_;
  std::vector<std::pair<std::string, std::string>> routes_;
};

// The regular expression httplib matches an OpenAPI path template with: {arena_id} -> (\d+).
std::string route_pattern(const std::string& path);

struct ApiContext {
  ArenaService& arenas;
  JobManager& jobs;
  PictureService& pictures;
  AssessmentJobs& assessments;
  std::function<Json()> info;
  const AccessPolicy& access;
  std::size_t max_body_bytes;
  SimulateLimits simulate_limits;
  std::shared_ptr<Routes> routes;  // set by install_api
};

void install_api(httplib::Server& server, ApiContext& context);

}  // namespace sms::server
