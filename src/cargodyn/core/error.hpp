// The exception family of cargodyn: every error thrown at a boundary derives from Error and names
// what failed, where, and what was expected (house-style B.8).
#pragma once

#include <stdexcept>
#include <string>

namespace cargodyn {

/// Base of all cargodyn errors; the message is complete and meant for the user.
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
    /// Process exit code the CLI uses for this error family.
    virtual int exit_code() const { return 1; }
};

/// A scenario file is invalid: the message names file, line, key, expected and found value.
class ScenarioError : public Error {
public:
    using Error::Error;
    int exit_code() const override { return 2; }
};

/// A file could not be read or written, or its content is malformed.
class IoError : public Error {
public:
    using Error::Error;
    int exit_code() const override { return 3; }
};

/// The simulation became invalid (non-finite value, runaway overlap): names stage and particle.
class SimulationError : public Error {
public:
    using Error::Error;
    int exit_code() const override { return 4; }
};

/// A co-simulation peer sent something the protocol does not allow, or stopped answering.
class ProtocolError : public Error {
public:
    using Error::Error;
    int exit_code() const override { return 5; }
};

/// The caller asked a long run to stop (Ctrl-C in the Python module, through the hook of
/// set_interrupt_check): not a failure, so no partial result is kept.
class Interrupted : public Error {
public:
    using Error::Error;
    int exit_code() const override { return 130; }
};

/// A tank mesh is not a closed, consistently oriented surface.
class GeometryError : public Error {
public:
    using Error::Error;
    int exit_code() const override { return 6; }
};

}  // namespace cargodyn
