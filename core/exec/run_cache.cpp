#include "core/exec/run_cache.hpp"

namespace sms::exec {

std::optional<std::uint32_t> RunCache::controller_index(std::string_view controller) const {
  const auto it = controller_ids_.find(controller);
  if (it == controller_ids_.end()) return std::nullopt;
  return it->second;
}

const Outcome* RunCache::find(std::string_view controller, std::uint64_t seed) const {
  const auto id = controller_index(controller);
  if (!id) return nullptr;
  const auto it = index_.find({*id, seed});
  return it == index_.end() ? nullptr : &entries_[it->second].outcome;
}

std::size_t RunCache::add(std::string_view controller, std::uint64_t seed, Outcome outcome) {
  auto id = controller_index(controller);
  if (!id) {
    id = static_cast<std::uint32_t>(controllers_.size());
    controllers_.emplace_back(controller);
    controller_ids_.emplace(controllers_.back(), *id);
    runs_by_controller_.emplace_back();
  }
  const auto [it, added] = index_.try_emplace({*id, seed}, entries_.size());
  if (!added) return it->second;
  entries_.push_back({*id, seed, std::move(outcome)});
  runs_by_controller_[*id].push_back(entries_.size() - 1);
  return entries_.size() - 1;
}

}  // namespace sms::exec
