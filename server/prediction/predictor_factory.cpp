#include "prediction/predictor_factory.hpp"

#include <functional>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "prediction/auto_model.hpp"
#include "prediction/constant_model.hpp"
#include "prediction/periodic_model.hpp"
#include "prediction/persistence_model.hpp"
#include "prediction/pooled_model.hpp"
#include "prediction/slot_model.hpp"

namespace roomwise::prediction {
namespace {

using Maker = std::function<std::unique_ptr<Predictor>(const PredictorConfig&)>;

template <typename Model>
Maker maker() {
    return [](const PredictorConfig& c) { return std::make_unique<Model>(c); };
}

const std::vector<std::pair<std::string, Maker>>& makers() {
    static const std::vector<std::pair<std::string, Maker>> m = {
        {"auto", maker<AutoModel>()},
        {"slot", maker<SlotModel>()},
        {"pooled", maker<PooledModel>()},
        {"periodic", maker<PeriodicModel>()},
        {"persistence", maker<PersistenceModel>()},
        {"constant", maker<ConstantModel>()},
    };
    return m;
}

}  // namespace

const std::vector<std::string>& predictor_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& [name, _] : makers()) n.push_back(name);
        return n;
    }();
    return names;
}

absl::StatusOr<std::unique_ptr<Predictor>> make_predictor(std::string_view name,
                                                          const PredictorConfig& config) {
    if (auto s = validate(config); !s.ok()) return s;
    for (const auto& [n, make] : makers()) {
        if (n == name) return make(config);
    }
    return absl::InvalidArgumentError(
        absl::StrCat("unknown predictor '", std::string(name),
                     "'; known: ", absl::StrJoin(predictor_names(), ", ")));
}

}  // namespace roomwise::prediction
