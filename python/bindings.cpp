// The Python module's native part, cargodyn._core: a scenario as a TOML document that Python can
// change key by key (each change validated by the scenario loader, with its messages), and the
// program's check, settle and run on it. Runs release the GIL; Ctrl-C stops them through the
// progress hook (set_interrupt_check) and leaves no result folder (RunDirectory).
#include "commands.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/core/progress.hpp"
#include "cargodyn/scenario/load_scenario.hpp"
#include "cargodyn/scenario/table_reader.hpp"
#include "cargodyn/scenario/write_scenario.hpp"
#include "cargodyn/setup/cargo_setup.hpp"
#include "provenance.hpp"

#include <fmt/format.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <sstream>

namespace py = pybind11;
using namespace cargodyn;

namespace {

/// The parts of a dotted key ("cargo.granular.radius"); throws ScenarioError for an empty part.
std::vector<std::string> key_parts(const std::filesystem::path& file, const std::string& key) {
    std::vector<std::string> parts;
    std::string part;
    std::istringstream in(key);
    while (std::getline(in, part, '.')) parts.push_back(part);
    if (key.empty() || key.back() == '.' ||
        std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); }))
        throw ScenarioError(fmt::format("{}: key '{}': expected a dotted key such as \"cargo.fill_fraction\"",
                                        file.string(), key));
    return parts;
}

/// A Python value appended to `out` as a TOML node: bool, int, float, str, and lists and dicts of
/// them (NumPy scalars too, through __index__ and __float__). `key` names it in messages.
void append_toml(toml::array& out, py::handle v, const std::string& key, const std::filesystem::path& file);

/// The one node of `one` moved into `t` as `name` (visit gives its concrete type).
void move_into(toml::table& t, const std::string& name, toml::array& one) {
    one.get(0)->visit([&](auto& x) { t.insert_or_assign(name, std::move(x)); });
}

void append_toml(toml::array& out, py::handle v, const std::string& key, const std::filesystem::path& file) {
    if (py::isinstance<py::bool_>(v)) {
        out.push_back(v.cast<bool>());
    } else if (py::isinstance<py::int_>(v) || (py::hasattr(v, "__index__") && !py::isinstance<py::float_>(v))) {
        out.push_back(static_cast<std::int64_t>(v.attr("__index__")().cast<long long>()));
    } else if (py::isinstance<py::float_>(v) || py::hasattr(v, "__float__")) {
        out.push_back(v.attr("__float__")().cast<double>());
    } else if (py::isinstance<py::str>(v)) {
        out.push_back(v.cast<std::string>());
    } else if (py::isinstance<py::dict>(v)) {
        toml::table t;
        for (auto [k, x] : v.cast<py::dict>()) {
            const auto name = py::str(k).cast<std::string>();
            toml::array one;
            append_toml(one, x, key + "." + name, file);
            move_into(t, name, one);
        }
        out.push_back(std::move(t));
    } else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
        toml::array a;
        for (auto x : v) append_toml(a, x, key, file);
        out.push_back(std::move(a));
    } else {
        throw ScenarioError(fmt::format("{}: key '{}': expected a TOML value (bool, int, float, str, or a list "
                                        "or dict of them), found a Python {}",
                                        file.string(), key, py::str(v.get_type().attr("__name__")).cast<std::string>()));
    }
}

/// `t[name] = v`, converted by append_toml.
void assign(toml::table& t, const std::string& name, py::handle v, const std::string& key,
            const std::filesystem::path& file) {
    toml::array one;
    append_toml(one, v, key, file);
    move_into(t, name, one);
}

py::object to_python(const toml::node& n) {
    if (const auto* t = n.as_table()) {
        py::dict d;
        for (const auto& [k, x] : *t) d[py::str(std::string(k.str()))] = to_python(x);
        return d;
    }
    if (const auto* a = n.as_array()) {
        py::list l;
        for (const auto& x : *a) l.append(to_python(x));
        return l;
    }
    if (const auto* x = n.as_boolean()) return py::bool_(x->get());
    if (const auto* x = n.as_integer()) return py::int_(x->get());
    if (const auto* x = n.as_floating_point()) return py::float_(x->get());
    if (const auto* x = n.as_string()) return py::str(x->get());
    std::ostringstream text;
    n.visit([&](const auto& x) { text << x; });  // dates and times: their TOML text
    return py::str(text.str());
}

/// A scenario as Python holds it: the TOML document, the file that anchors its relative paths,
/// and the scenario the loader made of it (always valid: a change that fails is undone).
class PyScenario {
public:
    static PyScenario from_file(const std::filesystem::path& file) {
        return PyScenario(scenario::parse_toml_file(file), file, false);
    }
    /// `file`: where the document would live (its relative paths start at its folder).
    static PyScenario from_dict(const py::dict& d, const std::filesystem::path& file) {
        toml::table root;
        for (auto [k, x] : d) {
            const auto name = py::str(k).cast<std::string>();
            assign(root, name, x, name, file);
        }
        return PyScenario(std::move(root), file, true);
    }

    /// Set each dotted key of `changes` to its value, creating its tables, and remove each key of
    /// `removed` (one not there is an error); then the loader checks the whole, once, and a
    /// result it rejects is undone, its message raised.
    void update(const py::dict& changes, const std::vector<std::string>& removed) {
        toml::table changed = root_;
        for (const auto& key : removed) {
            const auto parts = key_parts(file_, key);
            toml::table* t = &changed;
            for (std::size_t k = 0; k + 1 < parts.size() && t; ++k) t = t->get_as<toml::table>(parts[k]);
            if (!t || !t->erase(parts.back()))
                throw ScenarioError(
                    fmt::format("{}: key '{}': not in the scenario, so it cannot be unset", file_.string(), key));
        }
        for (auto [k, value] : changes) {
            const auto key = py::str(k).cast<std::string>();
            const auto parts = key_parts(file_, key);
            toml::table* t = &changed;
            for (std::size_t j = 0; j + 1 < parts.size(); ++j) {
                toml::node* n = t->get(parts[j]);
                if (!n) n = &t->insert_or_assign(parts[j], toml::table{}).first->second;
                if (!n->is_table())
                    throw ScenarioError(fmt::format(
                        "{}: key '{}': '{}' is a value, not a table", file_.string(), key,
                        fmt::join(parts.begin(), parts.begin() + static_cast<long>(j) + 1, ".")));
                t = n->as_table();
            }
            assign(*t, parts.back(), value, key, file_);
        }
        auto loaded = scenario::load_scenario(changed, file_);  // throws, leaving this one as it was
        loaded.overridden = true;
        root_ = std::move(changed);
        loaded_ = std::move(loaded);
    }

    py::object get(const std::string& key) const {
        const toml::node* n = &root_;
        for (const auto& part : key_parts(file_, key)) {
            const auto* t = n->as_table();
            n = t ? t->get(part) : nullptr;
            if (!n) throw py::key_error(fmt::format("{}: no key '{}' in the scenario", file_.string(), key));
        }
        return to_python(*n);
    }

    py::object to_dict() const { return to_python(root_); }
    const std::filesystem::path& file() const { return file_; }
    const scenario::Scenario& loaded() const { return loaded_; }

    /// The scenario as cargodyn ran it: every key with its value, defaults included, paths
    /// relative to `relative_to` (absolute when empty); loadable as it is.
    std::string resolved_toml(const std::filesystem::path& relative_to) const {
        return scenario::write_scenario(loaded_, relative_to);
    }

private:
    PyScenario(toml::table root, std::filesystem::path file, bool overridden)
        : root_(std::move(root)), file_(std::move(file)), loaded_(scenario::load_scenario(root_, file_)) {
        loaded_.overridden = overridden;
    }
    toml::table root_;
    std::filesystem::path file_;
    scenario::Scenario loaded_;
};

/// Run `body` without the GIL, with Ctrl-C looked for about ten times a second: it raises
/// KeyboardInterrupt in Python once the run has unwound (its result folder removed).
template <class Body>
void run_released(Body&& body) {
    auto last = std::chrono::steady_clock::now();
    auto check = [last]() mutable {
        const auto now = std::chrono::steady_clock::now();
        if (now - last < std::chrono::milliseconds(100)) return;
        last = now;
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) throw Interrupted("interrupted");
    };
    struct Restore {
        std::function<void()> previous;
        ~Restore() { set_interrupt_check(std::move(previous)); }
    } restore{set_interrupt_check(check)};
    try {
        py::gil_scoped_release release;
        body();
    } catch (const Interrupted&) {
        throw py::error_already_set();  // the KeyboardInterrupt that PyErr_CheckSignals set
    }
}

app::CommonOptions options(int threads, bool quiet) {
    app::CommonOptions o;
    o.threads = threads;
    o.quiet = quiet;
    return o;
}

/// A subcommand on a loaded scenario (app::settle, app::run) as a method: the scenario with the
/// thread count asked for, run without the GIL.
using Command = void (*)(const scenario::Scenario&, const std::filesystem::path&, const app::CommonOptions&);
auto released_command(Command command) {
    return [command](const PyScenario& s, const std::filesystem::path& out, int threads, bool quiet) {
        scenario::Scenario copy = s.loaded();
        app::use_threads(copy, options(threads, quiet));
        run_released([&] { command(copy, out, options(threads, quiet)); });
    };
}

}  // namespace

PYBIND11_MODULE(_core, m) {
    m.doc() = "cargodyn's native part: scenarios, check, settle and run (use the cargodyn package)";

    // most general first: pybind11 tries the translators last registered first
    static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
    py::register_exception<ScenarioError>(m, "ScenarioError", PyExc_ValueError);
    py::register_exception<IoError>(m, "IoError", error.ptr());
    py::register_exception<SimulationError>(m, "SimulationError", error.ptr());
    py::register_exception<GeometryError>(m, "GeometryError", error.ptr());
    py::register_exception<ProtocolError>(m, "ProtocolError", error.ptr());

    m.def("version", [] { return app::version_line(); }, "'cargodyn VERSION (commit HASH)'");

    py::class_<PyScenario>(m, "Scenario")
        .def_static("load", &PyScenario::from_file, py::arg("file"), "read and validate a scenario file")
        .def_static("from_dict", &PyScenario::from_dict, py::arg("tables"), py::arg("file"),
                    "a scenario from nested dicts; `file` names it and anchors its relative paths")
        .def(
            "set",
            [](PyScenario& s, const std::string& key, py::handle value) -> PyScenario& {
                py::dict change;
                change[py::str(key)] = value;
                s.update(change, {});
                return s;
            },
            py::arg("key"), py::arg("value"), py::return_value_policy::reference,
            "set a dotted key ('cargo.fill_fraction'); the loader validates it, a rejected change is undone")
        .def(
            "unset",
            [](PyScenario& s, const std::string& key) -> PyScenario& {
                s.update(py::dict(), {key});
                return s;
            },
            py::arg("key"), py::return_value_policy::reference, "remove a dotted key or table")
        .def("update", &PyScenario::update, py::arg("changes"), py::arg("unset") = std::vector<std::string>(),
             "set several dotted keys and remove others, validated together once")
        .def("get", &PyScenario::get, py::arg("key"), "the value of a dotted key as written (no defaults)")
        .def("to_dict", &PyScenario::to_dict, "the TOML document as nested dicts")
        .def_property_readonly("file", &PyScenario::file)
        .def_property_readonly("name", [](const PyScenario& s) { return s.loaded().run.name; })
        .def_property_readonly("overridden", [](const PyScenario& s) { return s.loaded().overridden; })
        .def_property_readonly("settle_key",
                               [](const PyScenario& s) {
                                   return s.loaded().has_cargo ? setup::fingerprint(s.loaded()) : std::string();
                               },
                               "the fingerprint of the settled state (shared by scenarios that differ "
                               "only after settling); '' for a truck without a particle cargo")
        .def("resolved_toml", &PyScenario::resolved_toml, py::arg("relative_to") = std::filesystem::path(),
             "the scenario as it runs, every default written out (scenario.resolved.toml)")
        .def("check", [](const PyScenario& s) { return app::check_report(s.loaded()); },
             "read every file the scenario names; the text `cargodyn check` prints")
        .def("settle", released_command(&app::settle), py::arg("out"), py::arg("threads") = 0,
             py::arg("quiet") = false,
             "fill and settle the cargo (or take it from the cache) into the new run folder `out`")
        .def("run", released_command(&app::run), py::arg("out"), py::arg("threads") = 0, py::arg("quiet") = false,
            "run the scenario (prescribed motion or coupled) into the new run folder `out`");
}
