// The tyre-model registry (tyre_models.hpp): an unknown keyword is an error that lists the known
// ones; keyword -> the model's own parameters -> the factory gives a model whose forces are bit for
// bit those of the model built directly; the vehicle file's tyre table reads into the model's own
// parameters, key by key as its leaf declares them.

#include "cargodyn/vehicle/tyre_models.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/scenario/vehicle_tables.hpp"

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace cargodyn::vehicle {
namespace {

namespace fs = std::filesystem;

constexpr const char* truck_file = CARGODYN_SOURCE_DIR "/models/truck_18t.toml";

/// The message of the ScenarioError thrown by f (fails the test if none is thrown).
template <class F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const ScenarioError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no ScenarioError";
    return "";
}

/// The shipped vehicle file with `from` replaced by `to`, written to a temporary file.
fs::path truck_file_with(const std::string& name, const std::string& from, const std::string& to) {
    std::ifstream in(truck_file);
    std::string text(std::istreambuf_iterator<char>(in), {});
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    const fs::path dir = fs::temp_directory_path() / "cargodyn_tyre_models_test";
    fs::create_directories(dir);
    std::ofstream(dir / name) << text;
    return dir / name;
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

void expect_same_bits(const TyreForces& a, const TyreForces& b, const std::string& where) {
    EXPECT_EQ(bits(a.longitudinal), bits(b.longitudinal)) << where;
    EXPECT_EQ(bits(a.lateral), bits(b.lateral)) << where;
    EXPECT_EQ(bits(a.aligning_moment), bits(b.aligning_moment)) << where;
    EXPECT_EQ(bits(a.slip_ratio), bits(b.slip_ratio)) << where;
    EXPECT_EQ(bits(a.slip_angle), bits(b.slip_angle)) << where;
}

TEST(TyreModels, KeywordsAreUniqueAndTheDefaultIsTheFirst) {
    const auto keywords = tyre_model_keywords();
    ASSERT_FALSE(keywords.empty());
    EXPECT_EQ(std::set<std::string>(keywords.begin(), keywords.end()).size(), keywords.size());
    EXPECT_EQ(keyword_of(TyreModelParameters{}), keywords.front());
    EXPECT_EQ(keywords.front(), SimilarityTyre::keyword);
}

TEST(TyreModels, UnknownKeywordListsTheKnownOnes) {
    const std::string message = error_of([] { with_tyre_model("pacejka", []<class>() {}); });
    EXPECT_NE(message.find("unknown tyre model 'pacejka'"), std::string::npos) << message;
    for (const auto& k : tyre_model_keywords())
        EXPECT_NE(message.find(k), std::string::npos) << message;
}

TEST(TyreModels, UnknownModelInTheVehicleFileNamesTheKeyAndTheKnownOnes) {
    const fs::path file =
        truck_file_with("unknown_tyre.toml", "model = \"similarity\"", "model = \"pacejka\"");
    const std::string message = error_of([&] { scenario::load_truck_parameters(file); });
    EXPECT_NE(message.find(file.string() + ":"), std::string::npos) << message;
    EXPECT_NE(message.find("front_axle.tyre.model"), std::string::npos) << message;
    EXPECT_NE(message.find("pacejka"), std::string::npos) << message;
    for (const auto& k : tyre_model_keywords())
        EXPECT_NE(message.find("\"" + k + "\""), std::string::npos) << message;
}

// keyword -> the model's parameters -> make_tyre_model: the same model as built directly, bit
// for bit, through steady forces, relaxation steps, a reset and a clone.
TEST(TyreModels, FactoryGivesTheModelBuiltDirectlyBitForBit) {
    const TruckParameters truck = scenario::load_truck_parameters(truck_file);
    const auto& p = std::get<SimilarityTyre::Parameters>(truck.front_axle.tyre.model);
    bool found = false;
    with_tyre_model(SimilarityTyre::keyword, [&]<class Model>() {
        found = true;
        const TyreModelParameters parameters = typename Model::Parameters(p);
        EXPECT_EQ(keyword_of(parameters), SimilarityTyre::keyword);
        EXPECT_EQ(bits(rolling_resistance(parameters)), bits(p.rolling_resistance));
        const std::unique_ptr<TyreModel> built = make_tyre_model(parameters);
        ASSERT_NE(dynamic_cast<const Model*>(built.get()), nullptr);
        SimilarityTyre direct(p);

        const ContactKinematics start{12.0, -0.3, 11.5, 0.8};
        built->reset(start);
        direct.reset(start);
        for (int step = 0; step < 400; ++step) {
            // braking into a turn, through the peak and into sliding, onto a low-friction patch
            const double t = 5e-4 * step;
            const ContactKinematics k{12.0 - 10.0 * t, -0.3 - 2.0 * t, 11.5 - 40.0 * t,
                                      step < 300 ? 0.8 : 0.3};
            const double load = 30000.0 + 20000.0 * t;
            const std::string where = "step " + std::to_string(step);
            expect_same_bits(built->forces(k, load), direct.forces(k, load), where);
            built->advance(k, 5e-4);
            direct.advance(k, 5e-4);
        }
        const auto copy = built->clone();
        const ContactKinematics k{2.0, 0.1, 1.0, 0.8};
        expect_same_bits(copy->forces(k, 40000.0), direct.forces(k, 40000.0), "clone");
    });
    EXPECT_TRUE(found);
}

// Reader round trip: every key the similarity tyre declares is in the shipped file's
// [front_axle.tyre.similarity] and reads into its member unchanged.
TEST(TyreModels, VehicleFileReadsIntoTheModelsOwnParameters) {
    const TruckParameters truck = scenario::load_truck_parameters(truck_file);
    const toml::table root = toml::parse_file(truck_file);
    for (const auto* axle : {"front_axle", "rear_axle"}) {
        const auto& tyre = (axle[0] == 'f' ? truck.front_axle : truck.rear_axle).tyre;
        ASSERT_TRUE(std::holds_alternative<SimilarityTyre::Parameters>(tyre.model)) << axle;
        const auto& p = std::get<SimilarityTyre::Parameters>(tyre.model);
        const auto* table = root[axle]["tyre"]["similarity"].as_table();
        ASSERT_NE(table, nullptr) << axle;
        for (const auto& d : SimilarityTyre::parameters) {
            const auto value = (*table)[d.key].value<double>();
            if (value)
                EXPECT_EQ(bits(p.*d.member), bits(*value)) << axle << "." << d.key;
            else  // an optional key the file leaves out keeps the model's default
                EXPECT_EQ(bits(p.*d.member), bits(SimilarityTyre::Parameters{}.*d.member))
                    << axle << "." << d.key;
        }
        for (const auto& [key, value] : *table) {
            bool declared = false;
            for (const auto& d : SimilarityTyre::parameters) declared |= key.str() == d.key;
            EXPECT_TRUE(declared) << axle << ".tyre.similarity." << key.str();
        }
    }
}

TEST(TyreModels, DeclaredBoundsAndRequiredKeysAreChecked) {
    const std::string out_of_range = error_of([] {
        scenario::load_truck_parameters(
            truck_file_with("shape.toml", "longitudinal_shape = 1.45", "longitudinal_shape = 2.5"));
    });
    EXPECT_NE(out_of_range.find("front_axle.tyre.similarity.longitudinal_shape"), std::string::npos)
        << out_of_range;
    EXPECT_NE(out_of_range.find("2.5"), std::string::npos) << out_of_range;
    const std::string missing = error_of([] {
        scenario::load_truck_parameters(
            truck_file_with("missing.toml", "reference_load = 35000.0", "# no reference load"));
    });
    EXPECT_NE(missing.find("front_axle.tyre.similarity.reference_load"), std::string::npos)
        << missing;
}

}  // namespace
}  // namespace cargodyn::vehicle
