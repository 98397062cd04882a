// Runs the cargodyn program from a test and captures its exit code and output; a fresh folder per
// test with its own settled-state cache, so tests never share or pollute ~/.cache.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <csignal>
#include <sys/wait.h>
#include <vector>
#include <unistd.h>

namespace cargodyn::testing_support {

struct CliResult {
    int exit_code;
    std::string output;
};

inline CliResult run_cli(const std::string& args) {
    const std::string command = std::string(CARGODYN_BINARY) + " " + args + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    std::string out;
    char buffer[4096];
    while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

inline std::string read_file(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

/// The servers start_server() started and that may still run; CliTest::TearDown stops them, so
/// a test that fails before its client ends the session leaves no `cargodyn serve` behind.
inline std::vector<pid_t>& started_servers() {
    static std::vector<pid_t> pids;
    return pids;
}

/// Start `cargodyn serve ARGS --port 0` in the background, its output to `log`, and return the
/// port its first log line names; "" (with a test failure) if it names none within 30 s.
inline std::string start_server(const std::string& args, const std::filesystem::path& log) {
    const std::string command = std::string(CARGODYN_BINARY) + " serve " + args + " --port 0 > " +
                                log.string() + " 2>&1 & echo $!";
    FILE* pipe = popen(command.c_str(), "r");
    EXPECT_NE(pipe, nullptr);
    long pid = 0;
    if (pipe) {
        EXPECT_EQ(std::fscanf(pipe, "%ld", &pid), 1);
        pclose(pipe);
    }
    if (pid > 0) started_servers().push_back(static_cast<pid_t>(pid));
    std::smatch m;
    std::string text;
    const std::regex listening("listening on 127\\.0\\.0\\.1:([0-9]+)");
    for (int i = 0; i < 600 && !std::regex_search(text, m, listening); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        text = read_file(log);
    }
    EXPECT_TRUE(std::regex_search(text, m, listening)) << text;
    return m.empty() ? std::string() : std::string(m[1]);
}

/// A test fixture with a fresh folder dir_ (removed afterwards) and CARGODYN_CACHE_DIR inside it.
class CliTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("cargodyn-cli-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
        ::setenv("CARGODYN_CACHE_DIR", (dir_ / "cache").c_str(), 1);
    }
    void TearDown() override {
        for (const pid_t pid : testing_support::started_servers())
            if (::kill(pid, 0) == 0) ::kill(pid, SIGTERM);  // still serving: the test ended early
        testing_support::started_servers().clear();
        std::filesystem::remove_all(dir_);
    }

    std::filesystem::path write(const std::string& name, const std::string& text) const {
        std::ofstream(dir_ / name) << text;
        return dir_ / name;
    }

    std::filesystem::path dir_;
};

}  // namespace cargodyn::testing_support
