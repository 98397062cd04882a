// The list of tyre models a vehicle file can name (house-style B.6: one checked-in table).

#include <array>
#include "cargodyn/core/error.hpp"

#include "cargodyn/vehicle/similarity_tyre.hpp"
#include "cargodyn/vehicle/tyre_model.hpp"

namespace cargodyn::vehicle {

namespace {

struct TyreModelEntry {
    const char* keyword;
    std::unique_ptr<TyreModel> (*make)(const SimilarityTyreParameters&);
};

constexpr std::array<TyreModelEntry, 1> tyre_models = {{
    {SimilarityTyre::keyword,
     [](const SimilarityTyreParameters& p) -> std::unique_ptr<TyreModel> {
         return std::make_unique<SimilarityTyre>(p);
     }},
}};

}  // namespace

std::vector<std::string> tyre_model_keywords() {
    std::vector<std::string> names;
    for (const auto& entry : tyre_models) names.emplace_back(entry.keyword);
    return names;
}

std::unique_ptr<TyreModel> make_tyre_model(const std::string& keyword,
                                           const SimilarityTyreParameters& parameters) {
    for (const auto& entry : tyre_models)
        if (keyword == entry.keyword) return entry.make(parameters);
    std::string known;
    for (const auto& name : tyre_model_keywords()) known += (known.empty() ? "" : ", ") + name;
    throw ScenarioError("unknown tyre model '" + keyword + "'; known: " + known);
}

}  // namespace cargodyn::vehicle
