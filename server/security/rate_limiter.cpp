#include "security/rate_limiter.hpp"

namespace roomwise::security {
namespace {
/// The key newcomers share once max_clients busy clients are remembered.
const std::string kOverflow = "\x01overflow";
}  // namespace

RateLimiter::RateLimiter(Options options) : options_(options) {}

RateLimiter::Decision RateLimiter::check(const std::string& client, TokenBucket::Instant now) {
    if (options_.rate_per_s <= 0) return {};
    std::lock_guard lock(mu_);
    auto it = buckets_.find(client);
    if (it == buckets_.end()) {
        if (buckets_.size() >= options_.max_clients) {
            std::erase_if(buckets_, [now](const auto& kv) { return kv.second.full(now); });
        }
        const std::string& key = buckets_.size() >= options_.max_clients ? kOverflow : client;
        it = buckets_.find(key);
        if (it == buckets_.end()) {
            it = buckets_.emplace(key, TokenBucket(options_.rate_per_s, options_.burst, now)).first;
        }
    }
    if (it->second.try_take(now)) return {};
    return {false, it->second.wait_time(now)};
}

std::size_t RateLimiter::clients() const {
    std::lock_guard lock(mu_);
    return buckets_.size();
}

}  // namespace roomwise::security
