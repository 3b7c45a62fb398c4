#include "sc_testing.h"

namespace hvp::testing {
namespace {
int expecting = 0;

void handler(const sc_core::sc_report& rep, const sc_core::sc_actions& actions) {
    const auto sev = rep.get_severity();
    if (sev >= sc_core::SC_WARNING) {
        const std::string text = std::string(rep.get_msg_type()) + ": " + rep.get_msg();
        reports().push_back(text);
        if (!expecting) ADD_FAILURE() << "unexpected SystemC report: " << text;
    }
    // Keep the default actions for fatal errors (stop), drop display of warnings we expect.
    sc_core::sc_actions a = actions;
    if (expecting && sev == sc_core::SC_WARNING) a &= ~sc_core::SC_DISPLAY;
    if (sev == sc_core::SC_ERROR) a &= ~(sc_core::SC_THROW | sc_core::SC_STOP);  // recorded above
    sc_core::sc_report_handler::default_handler(rep, a);
}

struct install {
    install() { sc_core::sc_report_handler::set_handler(handler); }
} installed;
}  // namespace

std::vector<std::string>& reports() {
    static std::vector<std::string> r;
    return r;
}

bool reported(const std::string& text) {
    for (const auto& r : reports())
        if (r.find(text) != std::string::npos) return true;
    return false;
}

expect_reports::expect_reports() { ++expecting; }
expect_reports::~expect_reports() { --expecting; }

void run(std::function<void()> body, sc_core::sc_time limit) {
    bool done = false;
    sc_core::sc_spawn([&] {
        body();
        done = true;
        sc_core::sc_stop();
    });
    sc_core::sc_start(limit);
    EXPECT_TRUE(done) << "simulation ended before the test body finished";
}

}  // namespace hvp::testing

// libsystemc's main() calls this; it runs the suite's tests (one per process under ctest).
int sc_main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
