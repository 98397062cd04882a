// The tyre models a vehicle file can name (house-style B.6, B.14). A model is whole in its leaf:
// its keyword, its Parameters (with rolling_resistance, which the truck applies), the declaration
// `parameters` that the vehicle-file reader walks (the keys of [<axle>.tyre.<keyword>]), and the
// TyreModel it is, built from its Parameters. TyreModels is the one list: adding a model is a new
// leaf plus one line here. It is a list of types rather than an array of {keyword, factory} in a
// .cpp because a tyre holds its model as that model's own parameter struct (TyreModelParameters
// in TyreParameters), so the structs must be known wherever TruckParameters is; the keyword and
// the factory of each entry are its `keyword` and its constructor.
#pragma once

#include "cargodyn/vehicle/similarity_tyre.hpp"
#include "cargodyn/vehicle/tyre_model.hpp"

#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace cargodyn::vehicle {

template <class... Models>
struct TyreModelList {
    /// One tyre's force model: the alternative held is the model, its value the parameters.
    using Parameters = std::variant<typename Models::Parameters...>;
    /// Calls f.template operator()<Model>() for each model, in list order.
    template <class F>
    static void for_each(F&& f) {
        (f.template operator()<Models>(), ...);
    }
};

/// The tyre models a vehicle file can name; the first is the default.
using TyreModels = TyreModelList<SimilarityTyre>;

/// A tyre's force model, held as that model's own parameters.
using TyreModelParameters = TyreModels::Parameters;

/// Keywords of all models, in list order (for messages).
std::vector<std::string> tyre_model_keywords();
/// Keyword of the model `parameters` belong to.
std::string keyword_of(const TyreModelParameters& parameters);
/// The model `parameters` belong to, built from them.
std::unique_ptr<TyreModel> make_tyre_model(const TyreModelParameters& parameters);
/// Rolling-resistance coefficient f_r [-]: every model's Parameters has one; the truck, not the
/// model, applies it as a road moment against the wheel spin.
double rolling_resistance(const TyreModelParameters& parameters);
/// The same model with its tread `factor` times stiffer (each model's static `stiffened`).
TyreModelParameters stiffened_tyre(const TyreModelParameters& parameters, double factor);

[[noreturn]] void throw_unknown_tyre_model(const std::string& keyword);

/// Calls f.template operator()<Model>() for the model named `keyword`; throws ScenarioError
/// listing the known keywords for an unknown one.
template <class F>
void with_tyre_model(const std::string& keyword, F&& f) {
    bool found = false;
    TyreModels::for_each([&]<class Model>() {
        if (!found && keyword == Model::keyword) {
            found = true;
            f.template operator()<Model>();
        }
    });
    if (!found) throw_unknown_tyre_model(keyword);
}

/// Calls f.template operator()<Model>(parameters as Model::Parameters) for the model
/// `parameters` belong to.
template <class F>
void visit_tyre_model(const TyreModelParameters& parameters, F&& f) {
    TyreModels::for_each([&]<class Model>() {
        if (const auto* p = std::get_if<typename Model::Parameters>(&parameters))
            f.template operator()<Model>(*p);
    });
}

}  // namespace cargodyn::vehicle
