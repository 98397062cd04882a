// RunDirectory: results appear at the target only on commit(); without commit nothing is left.

#include "cargodyn/io/run_directory.hpp"

#include "cargodyn/core/error.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace cargodyn::io {
namespace {

namespace fs = std::filesystem;

class RunDirectoryTest : public ::testing::Test {
  protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() /
                ("cargodyn_run_directory_test_" + std::to_string(::getpid()) + "_" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(root_);
        fs::create_directories(root_);
    }
    void TearDown() override { fs::remove_all(root_); }

    static void write_text(const fs::path& file, const std::string& text) {
        std::ofstream(file) << text;
    }
    static std::string read_text(const fs::path& file) {
        std::ifstream in(file);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }
    /// Entries of the test's root folder, by name.
    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(root_)) names.push_back(e.path().filename());
        std::sort(names.begin(), names.end());
        return names;
    }

    fs::path root_;
};

TEST_F(RunDirectoryTest, CommitRenamesTheTemporaryFolderToTheTarget) {
    const fs::path target = root_ / "run1";
    {
        RunDirectory run(target);
        EXPECT_EQ(run.temporary(),
                  fs::path(target.string() + ".tmp-" + std::to_string(::getpid())));
        EXPECT_TRUE(fs::is_directory(run.temporary()));
        EXPECT_FALSE(fs::exists(target));

        write_text(run.path("timeseries.csv"), "time [s]\n");
        write_text(run.path("particles/frame_0000.vtp"), "<VTKFile/>\n");
        run.commit();
        EXPECT_TRUE(run.committed());
    }
    EXPECT_EQ(read_text(target / "timeseries.csv"), "time [s]\n");
    EXPECT_TRUE(fs::exists(target / "particles" / "frame_0000.vtp"));
    EXPECT_EQ(entries(), std::vector<std::string>{"run1"});
}

TEST_F(RunDirectoryTest, DestructionWithoutCommitLeavesNoFolder) {
    const fs::path target = root_ / "run1";
    try {
        RunDirectory run(target);
        write_text(run.path("timeseries.csv"), "partial\n");
        throw std::runtime_error("the run failed");
    } catch (const std::runtime_error&) {
    }
    EXPECT_TRUE(entries().empty());
}

TEST_F(RunDirectoryTest, ExistingTargetFailsBeforeStarting) {
    const fs::path target = root_ / "run1";
    fs::create_directories(target);
    try {
        RunDirectory run(target);
        FAIL() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("already exists"), std::string::npos) << e.what();
    }
    EXPECT_EQ(entries(), std::vector<std::string>{"run1"});
}

TEST_F(RunDirectoryTest, OverwriteReplacesTheTargetAtCommit) {
    const fs::path target = root_ / "run1";
    fs::create_directories(target);
    write_text(target / "old.txt", "old");
    {
        RunDirectory run(target, true);
        write_text(run.path("new.txt"), "new");
        EXPECT_TRUE(fs::exists(target / "old.txt"));  // untouched until commit
        run.commit();
    }
    EXPECT_FALSE(fs::exists(target / "old.txt"));
    EXPECT_EQ(read_text(target / "new.txt"), "new");
    EXPECT_EQ(entries(), std::vector<std::string>{"run1"});
}

TEST_F(RunDirectoryTest, OverwriteWithoutCommitKeepsTheOldTarget) {
    const fs::path target = root_ / "run1";
    fs::create_directories(target);
    write_text(target / "old.txt", "old");
    {
        RunDirectory run(target, true);
        write_text(run.path("new.txt"), "new");
    }
    EXPECT_EQ(read_text(target / "old.txt"), "old");
    EXPECT_EQ(entries(), std::vector<std::string>{"run1"});
}

TEST_F(RunDirectoryTest, TargetCreatedDuringTheRunIsNotReplaced) {
    const fs::path target = root_ / "run1";
    RunDirectory run(target);
    fs::create_directories(target);
    EXPECT_THROW(run.commit(), IoError);
    EXPECT_FALSE(run.committed());
}

TEST_F(RunDirectoryTest, NamesOutsideTheFolderAreRejected) {
    RunDirectory run(root_ / "run1");
    EXPECT_THROW(run.path("../escape.txt"), IoError);
    EXPECT_THROW(run.path("/etc/passwd"), IoError);
    EXPECT_THROW(run.path(""), IoError);
}

TEST_F(RunDirectoryTest, MissingParentFoldersAreCreated) {
    const fs::path target = root_ / "runs" / "a" / "run1";
    RunDirectory run(target);
    run.commit();
    EXPECT_TRUE(fs::is_directory(target));
}

TEST_F(RunDirectoryTest, AtomicFileWriteLeavesNoTemporaryOnFailure) {
    const fs::path file = root_ / "summary.json";
    write_file_atomically(file, [](std::ostream& out) { out << "{}\n"; });
    EXPECT_EQ(read_text(file), "{}\n");

    EXPECT_THROW(write_file_atomically(file,
                                       [](std::ostream& out) {
                                           out << "partial";
                                           throw IoError("stop");
                                       }),
                 IoError);
    EXPECT_EQ(read_text(file), "{}\n");  // the old content survives
    EXPECT_EQ(entries(), std::vector<std::string>{"summary.json"});
}

}  // namespace

// A run killed outright whose parent has not reaped it yet (a Dask nanny, a test) is a zombie: it
// can no longer write, so its temporary folder is abandoned like that of a process that is gone
TEST_F(RunDirectoryTest, TheTemporaryFolderOfAZombieIsRemoved) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) ::_exit(0);
    // not reaped: wait until the child has exited and is a zombie
    const fs::path stat = "/proc/" + std::to_string(child) + "/stat";
    for (int k = 0; k < 200 && read_text(stat).find(") Z ") == std::string::npos; ++k) usleep(10000);
    ASSERT_NE(read_text(stat).find(") Z "), std::string::npos) << read_text(stat);
    const fs::path target = root_ / "out";
    const fs::path abandoned = target.string() + ".tmp-" + std::to_string(child);
    fs::create_directories(abandoned);
    {
        RunDirectory dir(target);
        EXPECT_FALSE(fs::exists(abandoned));
        dir.commit();
    }
    int status = 0;
    ::waitpid(child, &status, 0);
}

}  // namespace cargodyn::io
