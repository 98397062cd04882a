// The tyre-model registry's functions, all walking the one list TyreModels (tyre_models.hpp).

#include "cargodyn/vehicle/tyre_models.hpp"

#include "cargodyn/core/error.hpp"

namespace cargodyn::vehicle {

std::vector<std::string> tyre_model_keywords() {
    std::vector<std::string> names;
    TyreModels::for_each([&]<class Model>() { names.emplace_back(Model::keyword); });
    return names;
}

std::string keyword_of(const TyreModelParameters& parameters) {
    std::string keyword;
    visit_tyre_model(parameters, [&]<class Model>(const typename Model::Parameters&) {
        keyword = Model::keyword;
    });
    return keyword;
}

std::unique_ptr<TyreModel> make_tyre_model(const TyreModelParameters& parameters) {
    std::unique_ptr<TyreModel> model;
    visit_tyre_model(parameters, [&]<class Model>(const typename Model::Parameters& p) {
        model = std::make_unique<Model>(p);
    });
    return model;
}

TyreModelParameters stiffened_tyre(const TyreModelParameters& parameters, double factor) {
    TyreModelParameters stiffer = parameters;
    visit_tyre_model(parameters, [&]<class Model>(const typename Model::Parameters& p) {
        stiffer = Model::stiffened(p, factor);
    });
    return stiffer;
}

double rolling_resistance(const TyreModelParameters& parameters) {
    return std::visit([](const auto& p) { return p.rolling_resistance; }, parameters);
}

void throw_unknown_tyre_model(const std::string& keyword) {
    std::string known;
    for (const auto& name : tyre_model_keywords()) known += (known.empty() ? "" : ", ") + name;
    throw ScenarioError("unknown tyre model '" + keyword + "'; known: " + known);
}

}  // namespace cargodyn::vehicle
