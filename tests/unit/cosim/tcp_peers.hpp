// Test peers for the TCP transport, all on loopback: a CargoServer on its own thread with its log
// captured, a raw client and a scripted fake server that can send any bytes, and a watchdog that
// aborts the test program if a test hangs (so "nothing hangs" is a claim that can fail).
#pragma once

#include "cargodyn/cosim/frame_stream.hpp"
#include "cargodyn/cosim/tcp_server.hpp"

#include <asio.hpp>
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace cargodyn::cosim::testing {

using namespace std::chrono_literals;

/// Aborts the process when not destroyed within `limit`: a hang fails loudly instead of
/// blocking the test run.
class Watchdog {
  public:
    explicit Watchdog(std::chrono::seconds limit = std::chrono::seconds(20))
        : thread_([this, limit] {
              std::unique_lock lock(mutex_);
              if (!cv_.wait_for(lock, limit, [this] { return done_; })) {
                  std::fprintf(stderr, "watchdog: test still running after %lld s: hang\n",
                               static_cast<long long>(limit.count()));
                  std::abort();
              }
          }) {}
    ~Watchdog() {
        {
            std::lock_guard lock(mutex_);
            done_ = true;
        }
        cv_.notify_all();
        thread_.join();
    }

  private:
    std::mutex mutex_;
    std::condition_variable cv_;
    bool done_ = false;
    std::thread thread_;
};

/// Elapsed time of a scope, for the bound on how long a fault takes to surface.
inline double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// A CargoServer running on its own thread; stops and joins on destruction.
class ServerThread {
  public:
    ServerThread(ServerOptions options, CargoModelFactory factory)
        : server_(with_capture(std::move(options)), std::move(factory)), thread_([this] {
              try {
                  server_.run();
              } catch (const std::exception& e) {
                  std::lock_guard lock(mutex_);
                  lines_.push_back(std::string("run() threw: ") + e.what());
              }
          }) {}
    ~ServerThread() {
        server_.stop();
        thread_.join();
    }

    std::uint16_t port() const { return server_.port(); }
    CargoServer& server() { return server_; }

    /// Wait until `n` sessions have ended; false after `timeout`.
    bool wait_for_sessions(std::uint64_t n, std::chrono::milliseconds timeout = 5000ms) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (server_.sessions() < n) {
            if (std::chrono::steady_clock::now() > deadline) return false;
            std::this_thread::sleep_for(2ms);
        }
        return true;
    }

    /// Everything logged so far, one line each.
    std::string log() const {
        std::lock_guard lock(mutex_);
        std::string all;
        for (const auto& l : lines_) all += l + "\n";
        return all;
    }

  private:
    ServerOptions with_capture(ServerOptions o) {
        o.log = [this](std::string_view line) {
            std::lock_guard lock(mutex_);
            lines_.emplace_back(line);
        };
        return o;
    }

    mutable std::mutex mutex_;
    std::vector<std::string> lines_;
    CargoServer server_;
    std::thread thread_;
};

/// A client that sends whatever bytes it is given.
class RawClient {
  public:
    explicit RawClient(std::uint16_t port) {
        asio::ip::tcp::socket socket(io_);
        socket.connect({asio::ip::make_address("127.0.0.1"), port});
        stream_.emplace(io_, std::move(socket), "test server", default_max_state_size);
    }
    void send(std::span<const std::uint8_t> bytes) { stream_->write(bytes, 2s); }
    Frame read(Seconds timeout = 5s) { return stream_->read(timeout, timeout); }
    /// Read a frame that must be an error frame.
    ErrorMessage read_error(Seconds timeout = 5s) {
        const Frame f = read(timeout);
        EXPECT_EQ(f.type, MessageType::error) << "got a " << name(f.type) << " frame";
        return f.type == MessageType::error ? decode_error(f.payload, "test server")
                                            : ErrorMessage{};
    }
    /// Send a valid hello and read the welcome.
    Welcome handshake(const std::string& token = "", double exchange_interval = 1e-3) {
        Hello h;
        h.token = token;
        h.exchange_interval = exchange_interval;
        send(encode(h));
        const Frame f = read();
        EXPECT_EQ(f.type, MessageType::welcome);
        return decode_welcome(f.payload, "test server");
    }
    void close() { stream_->close(); }

  private:
    asio::io_context io_;
    std::optional<FrameStream> stream_;
};

/// A fake cargo server on loopback that accepts one client and runs a script on it.
class FakeServer {
  public:
    using Script = std::function<void(FrameStream&)>;

    explicit FakeServer(Script script)
        : acceptor_(io_, {asio::ip::make_address("127.0.0.1"), 0}),
          thread_([this, script = std::move(script)] {
              asio::ip::tcp::socket socket(io_);
              bool done = false;
              asio::error_code ec;
              acceptor_.async_accept(socket, [&](const asio::error_code& e) {
                  ec = e;
                  done = true;
              });
              if (!run_until(io_, done, deadline_after(10s))) {
                  acceptor_.close();
                  run_until(io_, done);
                  return;
              }
              if (ec) return;
              FrameStream stream(io_, std::move(socket), "test client", default_max_state_size);
              try {
                  script(stream);
              } catch (const std::exception& e) {
                  std::lock_guard lock(mutex_);
                  script_error_ = e.what();
              }
              stream.close();
          }) {}
    ~FakeServer() { join(); }

    std::uint16_t port() const { return acceptor_.local_endpoint().port(); }
    /// The exception that ended the script, if any (after the client is gone: join first).
    std::string script_error() {
        std::lock_guard lock(mutex_);
        return script_error_;
    }
    void join() {
        if (thread_.joinable()) thread_.join();
    }

  private:
    asio::io_context io_;
    asio::ip::tcp::acceptor acceptor_;
    std::mutex mutex_;
    std::string script_error_;
    std::thread thread_;
};

/// A welcome as the real server sends it for H = 1 ms.
inline Welcome test_welcome() {
    Welcome w;
    w.exchange_interval = 1e-3;
    w.time_step = 1e-4;
    w.properties.mass = 1200.0;
    w.properties.particles = 1;
    return w;
}

/// Read the hello and answer with `welcome_frame`.
inline void answer_hello(FrameStream& s, const std::vector<std::uint8_t>& welcome_frame) {
    const Frame hello = s.read(5s, 5s);
    if (hello.type != MessageType::hello) throw std::runtime_error("fake server: no hello");
    s.write(welcome_frame, 5s);
}

}  // namespace cargodyn::cosim::testing
