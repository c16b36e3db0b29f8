#include "weights_store_contract.hpp"

#include <memory>

#include "db/weights_repository.hpp"
#include "pg_fixture.hpp"

namespace roomwise::contract {
namespace {

/// The WeightsStore contract on PostgreSQL: the weight tables emptied before each test.
struct PgBackend {
    services::WeightsStore& make() {
        auto& pool = db::testing::PgEnvironment::get().pool();
        pool.acquire()->exec(kTruncate);
        store = std::make_unique<db::WeightsRepository>(pool);
        return *store;
    }
    static constexpr db::Statement kTruncate{
        "weights_contract_truncate",
        "TRUNCATE exe_weights, door_weights, charging_station_weights, thresholds"};
    std::unique_ptr<db::WeightsRepository> store;
};

INSTANTIATE_TYPED_TEST_SUITE_P(Pg, WeightsStoreContract, ::testing::Types<PgBackend>);

}  // namespace
}  // namespace roomwise::contract
