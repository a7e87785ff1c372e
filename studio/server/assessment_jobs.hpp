#pragma once
// Assessments as jobs (POST /api/v1/assessments): the request is checked at once as POST
// /api/v1/assess checks it, then runs on a thread of its own while its progress goes out on the
// WebSocket topic "assessment:ID". Kept in memory (an assessment is a view of a design, not a
// design): the newest ones stay readable until the server stops.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "studio/server/api_error.hpp"
#include "studio/server/arena_service.hpp"
#include "studio/server/simulate_service.hpp"

namespace sms::server {

class AssessmentJobs {
 public:
  using Publisher = std::function<void(const std::string& topic, const Json& message)>;
  static constexpr int kMostRunning = 2;  // at once; each runs on two threads
  static constexpr std::size_t kKept = 100;  // ended assessments kept readable

  AssessmentJobs(ArenaService& arenas, SimulateLimits limits, Publisher publish);
  ~AssessmentJobs();  // stops the running ones and waits for them
  AssessmentJobs(const AssessmentJobs&) = delete;
  AssessmentJobs& operator=(const AssessmentJobs&) = delete;

  // 422 at the field for a wrong request, 503 when kMostRunning run already; else the new view.
  Json start(const Json& body);
  Json get(std::int64_t id) const;  // 404 for an unknown id
  Json cancel(std::int64_t id);
  // What a new subscriber to "assessment:ID" hears first: the view; nullopt for an unknown topic.
  std::optional<Json> topic_view(const std::string& topic) const;

 private:
  struct Job;
  Json view(const Job& job) const;
  void run(std::shared_ptr<Job> job);
  void forget_old();

  ArenaService& arenas_;
  SimulateLimits limits_;
  Publisher publish_;
  mutable std::mutex mutex_;
  std::map<std::int64_t, std::shared_ptr<Job>> jobs_;
  std::int64_t next_id_ = 1;
};

}  // namespace sms::server
