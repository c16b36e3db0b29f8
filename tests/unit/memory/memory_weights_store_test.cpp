#include "memory/memory_weights_store.hpp"

#include <memory>

#include "weights_store_contract.hpp"

namespace roomwise::contract {
namespace {

struct MemoryBackend {
    services::WeightsStore& make() {
        store = std::make_unique<memory::MemoryWeightsStore>();
        return *store;
    }
    std::unique_ptr<memory::MemoryWeightsStore> store;
};

INSTANTIATE_TYPED_TEST_SUITE_P(Memory, WeightsStoreContract, ::testing::Types<MemoryBackend>);

}  // namespace
}  // namespace roomwise::contract
