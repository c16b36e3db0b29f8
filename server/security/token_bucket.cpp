#include "security/token_bucket.hpp"

#include <algorithm>

namespace roomwise::security {

TokenBucket::TokenBucket(double rate_per_s, double burst, Instant now)
    : rate_per_s_(rate_per_s), burst_(burst), tokens_(burst), last_(now) {}

double TokenBucket::tokens_at(Instant now) const {
    // A clock that went backwards (it cannot, for steady_clock) adds nothing.
    const double elapsed_s = std::max(0.0, std::chrono::duration<double>(now - last_).count());
    return std::min(burst_, tokens_ + elapsed_s * rate_per_s_);
}

bool TokenBucket::try_take(Instant now) {
    tokens_ = tokens_at(now);
    if (now > last_) last_ = now;
    if (tokens_ < 1.0) return false;
    tokens_ -= 1.0;
    return true;
}

std::chrono::duration<double> TokenBucket::wait_time(Instant now) const {
    const double missing = 1.0 - tokens_at(now);
    return std::chrono::duration<double>(missing <= 0 ? 0.0 : missing / rate_per_s_);
}

bool TokenBucket::full(Instant now) const { return tokens_at(now) >= burst_; }

}  // namespace roomwise::security
