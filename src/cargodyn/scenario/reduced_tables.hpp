// [cargo.reduced] and the fitted-model file it may name (written by cargodyn fit-reduced):
// docs/scenario-reference.md, docs/models/reduced_cargo.md.
#pragma once

#include "cargodyn/scenario/scenario.hpp"
#include "cargodyn/scenario/table_reader.hpp"

#include <array>
#include <optional>
#include <string>

namespace cargodyn::scenario {

/// Read [cargo.reduced] (absent: every default) for a cargo settled as `cargo.settles_as`, whose
/// [cargo.granular] is read already (the granulate's defaults come from it); a fitted file it
/// names is read too. Throws ScenarioError naming file, line and key.
ReducedConfig read_reduced(std::optional<TableReader> table, const CargoConfig& cargo);

/// Read a fitted-model file into `config` (its modes, or its granular parameters); `liquid`
/// says which the scenario's cargo is, and the file must agree.
void read_fitted_file(const std::filesystem::path& file, bool liquid, ReducedConfig& config);

/// The text of a fitted-model file: `kind` = "liquid" with the compartments' modes, or
/// "granular" with `heap`; `comment` (one or more lines) heads it.
/// `inertia_factors`: roll, pitch, yaw (ReducedConfig's).
std::string fitted_file_text(const std::string& comment, const std::vector<FittedCompartment>& liquid,
                             const std::array<double, 3>& inertia_factors = {1.0, 1.0, 1.0});
std::string fitted_file_text(const std::string& comment, const cargo::HeapParameters& heap);

}  // namespace cargodyn::scenario
