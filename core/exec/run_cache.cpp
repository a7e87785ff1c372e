#include "core/exec/run_cache.hpp"

namespace sms::exec {

std::optional<std::uint32_t> RunCache::controller_index(std::string_view controller) const {
  const auto it = controller_ids_.find(controller);
  if (it == controller_ids_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::size_t> RunCache::index_of(std::string_view controller, std::uint64_t seed) const {
  const auto id = controller_index(controller);
  if (!id) return std::nullopt;
  const auto it = index_.find({*id, seed});
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

const Outcome* RunCache::find(std::string_view controller, std::uint64_t seed) const {
  const auto index = index_of(controller, seed);
  return index ? &entries_[*index].outcome : nullptr;
}

bool RunCache::pass(std::size_t index) {
  if (index != horizon_) return false;
  ++horizon_;
  return true;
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
  if (horizon_ + 1 == entries_.size()) horizon_ = entries_.size();
  return entries_.size() - 1;
}

}  // namespace sms::exec
