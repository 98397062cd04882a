// The figure a validation test measured, in one place: printed as "measured: ..." for a reader
// of the test output, and recorded as the GoogleTest property "measured", from which
// scripts/validation-table writes the last column of docs/validation.md (so the page cannot
// report a number the current commit does not give). Keep the text short and in the units of
// that table.
#pragma once

#include <gtest/gtest.h>

#include <cstdarg>
#include <cstdio>
#include <string>

namespace cargodyn::test {

/// Records `text` as (part of) the current test's "measured" property and prints it. A second
/// call in the same test appends "; text" (GoogleTest keeps only the last value of a key, and a
/// test that measures in a loop would otherwise keep only its last figure).
inline void record_measured(const std::string& text) {
    std::string value = text;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    if (info) {
        const ::testing::TestResult& result = *info->result();
        for (int i = 0; i < result.test_property_count(); ++i) {
            const ::testing::TestProperty& p = result.GetTestProperty(i);
            if (std::string(p.key()) == "measured") value = std::string(p.value()) + "; " + text;
        }
    }
    std::printf("measured: %s\n", text.c_str());
    std::fflush(stdout);
    ::testing::Test::RecordProperty("measured", value);
}

/// record_measured with a printf format.
[[gnu::format(printf, 1, 2)]] inline void record_measuredf(const char* format, ...) {
    char buffer[1024];
    std::va_list args;
    va_start(args, format);
    std::vsnprintf(buffer, sizeof buffer, format, args);
    va_end(args);
    record_measured(buffer);
}

}  // namespace cargodyn::test
