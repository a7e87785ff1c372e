#pragma once
// GET /api/v1/jobs/ID/portfolio: a Demonstration-Cho job's most different good designs
// (core/design/portfolio), each with its iteration, t, distance and controller; the page
// assesses each as it shows them side by side.
#include <cstddef>

#include "studio/server/job_manager.hpp"

namespace sms::server {

Json portfolio_view(const JobManager::DemoChoView& view, std::size_t size);

}  // namespace sms::server
