#include "services/ports/store_errors.hpp"

#include <atomic>
#include <exception>
#include <string>
#include <utility>

namespace roomwise::services {
namespace {
std::atomic<std::uint64_t> g_infrastructure_errors{0};
}  // namespace

StoreFailure::StoreFailure(absl::Status status, bool infrastructure)
    : std::runtime_error(std::string(status.message())),
      status_(std::move(status)),
      infrastructure_(infrastructure) {}

std::uint64_t infrastructure_errors_total() { return g_infrastructure_errors.load(); }

absl::Status status_from_current_exception() {
    try {
        throw;
    } catch (const StoreUnavailable& e) {
        g_infrastructure_errors.fetch_add(1);
        return absl::UnavailableError(e.what());
    } catch (const StoreFailure& e) {
        if (e.is_infrastructure()) g_infrastructure_errors.fetch_add(1);
        return e.status();
    } catch (const std::exception& e) {
        return absl::InternalError(e.what());
    } catch (...) {
        return absl::InternalError("unknown exception");
    }
}

}  // namespace roomwise::services
