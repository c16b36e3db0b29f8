#include "memory/memory_task_store.hpp"

#include "task_store_contract.hpp"

namespace roomwise::contract {
namespace {

struct MemoryBackend {
    std::unique_ptr<services::TaskStore> make(const domain::Building& building) {
        return std::make_unique<memory::MemoryTaskStore>(building);
    }
};

INSTANTIATE_TYPED_TEST_SUITE_P(Memory, TaskStoreContract, ::testing::Types<MemoryBackend>);

// Beyond the contract: what only the in-memory store shows.
TEST(MemoryTaskStore, LeaseEndsAtClaimPlusLeaseAndFollowsRenewal) {
    memory::MemoryTaskStore store(contract_building());
    auto t = store.create_execute_task({{1, 1}, 1, 3, {}, {}, ""}, at());
    ASSERT_TRUE(t.ok());
    EXPECT_EQ(store.lease_expires_at(t->id), std::nullopt);
    ASSERT_TRUE(store
                    .claim_execute("r1", std::vector<domain::TaskId>{t->id}, at(10),
                                   std::chrono::seconds(120))
                    .ok());
    EXPECT_EQ(store.lease_expires_at(t->id), at(130));
    ASSERT_EQ(*store.renew_lease("r1", at(500)), 1);
    EXPECT_EQ(store.lease_expires_at(t->id), at(500));
    EXPECT_EQ(store.lease_expires_at(t->id + 1), std::nullopt);
}

}  // namespace
}  // namespace roomwise::contract
