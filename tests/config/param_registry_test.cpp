// The parameter registry on its own: how values are read from text and JSON, what is
// refused and how the message names it, files flat and nested, origins, suggestions.
#include "param_registry.h"
#include "test_files.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <algorithm>

using namespace hvp::config;
using nlohmann::json;

namespace {

param_def def(const char* name, param_type type, json value, double lo = 0, double hi = 0) {
    param_def d;
    d.name = name;
    d.type = type;
    d.default_value = std::move(value);
    d.lo = lo;
    d.hi = hi;
    d.description = "what it does";
    d.source = "paper";
    return d;
}

registry sample() {
    registry r;
    param_def clock = def("board.clock_mhz", param_type::real, 100.0, 10, 500);
    clock.unit = "MHz";
    r.add(clock);
    r.add(def("accel.sogp.depth", param_type::integer, 10, 1, 64));
    r.add(def("accel.sogp.drains_per_row", param_type::boolean, true));
    param_def grade = def("ddr2.grade", param_type::choice, "DDR2-400");
    grade.choices = {"DDR2-400", "DDR2-800"};
    r.add(grade);
    return r;
}

std::string refusal(settings& s, const std::string& name, const std::string& text) {
    try {
        s.set_text(name, text, origin::command_line);
    } catch (const param_error& e) {
        return e.what();
    }
    return "accepted";
}

TEST(param_registry, starts_at_the_defaults) {
    const registry r = sample();
    const settings s(r);
    EXPECT_EQ(s.real("board.clock_mhz"), 100.0);
    EXPECT_EQ(s.integer("accel.sogp.depth"), 10u);
    EXPECT_TRUE(s.flag("accel.sogp.drains_per_row"));
    EXPECT_EQ(s.choice("ddr2.grade"), "DDR2-400");
    for (const auto& d : r.all()) EXPECT_EQ(s.origin_of(d.name), origin::defaulted) << d.name;
}

TEST(param_registry, reads_text_of_each_type) {
    const registry r = sample();
    settings s(r);
    s.set_text("board.clock_mhz", "62.5", origin::command_line);
    s.set_text("accel.sogp.depth", "64", origin::command_line);
    s.set_text("accel.sogp.drains_per_row", "false", origin::command_line);
    s.set_text("ddr2.grade", "ddr2-800", origin::command_line);
    EXPECT_EQ(s.real("board.clock_mhz"), 62.5);
    EXPECT_EQ(s.integer("accel.sogp.depth"), 64u);
    EXPECT_FALSE(s.flag("accel.sogp.drains_per_row"));
    EXPECT_EQ(s.choice("ddr2.grade"), "DDR2-800");  // as the list spells it
    EXPECT_EQ(s.origin_of("ddr2.grade"), origin::command_line);
}

TEST(param_registry, refuses_with_the_name_and_the_value_as_written) {
    const registry r = sample();
    settings s(r);
    EXPECT_EQ(refusal(s, "board.clock_mhz", "1e2"), "board.clock_mhz=1e2 is not a decimal number in 10..500");
    EXPECT_EQ(refusal(s, "board.clock_mhz", "-50"), "board.clock_mhz=-50 is not a decimal number in 10..500");
    EXPECT_EQ(refusal(s, "board.clock_mhz", "500.5"), "board.clock_mhz=500.5 is outside 10..500");
    EXPECT_EQ(refusal(s, "accel.sogp.depth", "0x10"), "accel.sogp.depth=0x10 is not a whole number in 1..64");
    EXPECT_EQ(refusal(s, "accel.sogp.depth", "2.0"), "accel.sogp.depth=2.0 is not a whole number in 1..64");
    EXPECT_EQ(refusal(s, "accel.sogp.depth", "65"), "accel.sogp.depth=65 is outside 1..64");
    EXPECT_EQ(refusal(s, "accel.sogp.depth", "99999999999999999999999"),
              "accel.sogp.depth=99999999999999999999999 is outside 1..64");
    EXPECT_EQ(refusal(s, "accel.sogp.drains_per_row", "yes"), "accel.sogp.drains_per_row=yes is not true or false");
    EXPECT_EQ(refusal(s, "ddr2.grade", "DDR2-1066"), "ddr2.grade=DDR2-1066 is not one of DDR2-400|DDR2-800");
    EXPECT_EQ(refusal(s, "accel.sogp.dept", "3"),
              "accel.sogp.dept is not a parameter (did you mean accel.sogp.depth?)");
    EXPECT_EQ(refusal(s, "clock_mhz", "50"), "clock_mhz is not a parameter (did you mean board.clock_mhz?)");
    EXPECT_EQ(refusal(s, "accel.sogp.drains", "1"),
              "accel.sogp.drains is not a parameter (did you mean accel.sogp.drains_per_row?)");
    EXPECT_EQ(refusal(s, "nosuch", "1"), "nosuch is not a parameter (--list-params lists them)");
    EXPECT_EQ(refusal(s, "ddr2.speed", "1"), "ddr2.speed is not a parameter (--list-params lists them)");
    // A refused value leaves the setting as it was.
    EXPECT_EQ(s.integer("accel.sogp.depth"), 10u);
    EXPECT_EQ(s.origin_of("accel.sogp.depth"), origin::defaulted);
}

TEST(param_registry, json_values_must_have_the_parameters_type) {
    const registry r = sample();
    settings s(r);
    s.set_json("board.clock_mhz", 50, origin::file);  // a whole number is a real
    EXPECT_EQ(s.real("board.clock_mhz"), 50.0);
    EXPECT_THROW(s.set_json("accel.sogp.depth", 2.5, origin::file), param_error);
    try {  // as the file spells it: "12" would read as a whole number
        s.set_json("accel.sogp.depth", 12.0, origin::file);
        ADD_FAILURE() << "12.0 was taken as a whole number";
    } catch (const param_error& e) {
        EXPECT_STREQ(e.what(), "accel.sogp.depth=12.0 is not a whole number in 1..64");
    }
    EXPECT_THROW(s.set_json("accel.sogp.depth", -1, origin::file), param_error);
    EXPECT_THROW(s.set_json("accel.sogp.drains_per_row", 1, origin::file), param_error);
    EXPECT_THROW(s.set_json("ddr2.grade", 400, origin::file), param_error);
    EXPECT_THROW(s.set_json("board.clock_mhz", "50", origin::file), param_error);
}

TEST(param_registry, files_flat_and_nested) {
    const registry r = sample();
    settings s(r);
    const auto f = hvp::testing::scratch("p.json");
    hvp::testing::write_file(f, R"({"board.clock_mhz": 25.5, "accel": {"sogp": {"depth": 3}}})");
    s.load_file(f.string());
    EXPECT_EQ(s.real("board.clock_mhz"), 25.5);
    EXPECT_EQ(s.integer("accel.sogp.depth"), 3u);
    EXPECT_EQ(s.origin_of("accel.sogp.depth"), origin::file);
    EXPECT_EQ(s.origin_of("ddr2.grade"), origin::defaulted);
    const nlohmann::ordered_json j = s.to_json();
    EXPECT_EQ(j.begin().key(), "board.clock_mhz");  // definition order
    EXPECT_EQ(json(j["accel.sogp.depth"]), json({{"value", 3}, {"origin", "file"}}));
    EXPECT_EQ(json(j["ddr2.grade"]), json({{"value", "DDR2-400"}, {"origin", "default"}}));

    hvp::testing::write_file(f, R"({"accel.sogp.depth": 4, "accel": {"sogp": {"depth": 5}}})");
    try {
        s.load_file(f.string());
        ADD_FAILURE() << "a name given twice was accepted";
    } catch (const param_error& e) {
        EXPECT_STREQ(e.what(), "accel.sogp.depth is given twice");
    }
    // Equal keys in one object, which a JSON parser would quietly reduce to the last.
    for (const auto& [text, name] :
         {std::pair<const char*, const char*>{R"({"ddr2.grade": "DDR2-400", "ddr2.grade": "DDR2-533"})", "ddr2.grade"},
          {R"({"accel": {"sogp": {"depth": 3, "depth": 4}}})", "accel.sogp.depth"},
          {R"({"accel": {"sogp": {"depth": 3}}, "accel": {"x": 1}})", "accel"}}) {
        hvp::testing::write_file(f, text);
        try {
            s.load_file(f.string());
            ADD_FAILURE() << text << " was accepted";
        } catch (const param_error& e) {
            EXPECT_EQ(std::string(e.what()), std::string(name) + " is given twice") << text;
        }
    }
    // Equal keys in different objects are different names.
    hvp::testing::write_file(f, R"({"accel": {"sogp": {"depth": 6}}, "board": {"clock_mhz": 30}})");
    s.load_file(f.string());
    EXPECT_EQ(s.integer("accel.sogp.depth"), 6u);
    const auto folder = hvp::testing::scratch("config_folder");
    std::filesystem::create_directories(folder);
    EXPECT_THROW(s.load_file(folder.string()), param_error);
    hvp::testing::write_file(f, "{\"accel\": ");
    EXPECT_THROW(s.load_file(f.string()), param_error);
    EXPECT_THROW(s.load_file(hvp::testing::scratch("none.json").string()), param_error);
}

TEST(param_registry, a_definition_is_checked_when_added) {
    registry r = sample();
    param_def again = r.all()[0];
    EXPECT_THROW(r.add(again), std::logic_error);
    param_def outside = again;
    outside.name = "board.other_mhz";
    outside.default_value = 1000.0;
    EXPECT_THROW(r.add(outside), std::logic_error);
}

// A stepped integer takes lo, lo + step, ..., hi only, from text and JSON alike, and its
// range says so in one word (hvp-sweep splits the listing at spaces).
TEST(param_registry, a_stepped_integer_takes_its_steps_only) {
    registry r;
    param_def buffer = def("accel.buffer_bits", param_type::integer, 512, 256, 4096);
    buffer.step = 256;
    r.add(buffer);
    param_def burst = def("mig.burst", param_type::integer, 4, 4, 8);
    burst.step = 4;
    r.add(burst);
    param_def odd = def("stereo.side", param_type::integer, 5, 3, 15);
    odd.step = 2;
    r.add(odd);
    EXPECT_EQ(range_text(*r.find("accel.buffer_bits")), "256,512..4096");
    EXPECT_EQ(range_text(*r.find("mig.burst")), "4|8");
    EXPECT_EQ(range_text(*r.find("stereo.side")), "3,5..15");
    settings s(r);
    for (const char* v : {"256", "768", "4096"}) {
        s.set_text("accel.buffer_bits", v, origin::command_line);
        EXPECT_EQ(s.integer("accel.buffer_bits"), std::stoull(v));
    }
    s.set_text("mig.burst", "8", origin::command_line);
    s.set_json("stereo.side", 15, origin::file);
    EXPECT_EQ(s.integer("mig.burst"), 8u);
    EXPECT_EQ(s.integer("stereo.side"), 15u);
    auto refusal = [&](const char* name, const char* text) {
        try {
            s.set_text(name, text, origin::command_line);
        } catch (const param_error& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_EQ(refusal("accel.buffer_bits", "300"),
              "accel.buffer_bits=300 is not one of 256,512..4096 (a multiple of 256)");
    // Outside the range: no multiple's fault, so no hint.
    EXPECT_EQ(refusal("accel.buffer_bits", "0"), "accel.buffer_bits=0 is not one of 256,512..4096");
    EXPECT_EQ(refusal("accel.buffer_bits", "4352"), "accel.buffer_bits=4352 is not one of 256,512..4096");
    EXPECT_EQ(refusal("accel.buffer_bits", "8192"), "accel.buffer_bits=8192 is not one of 256,512..4096");
    EXPECT_EQ(refusal("mig.burst", "6"), "mig.burst=6 is not one of 4|8");
    EXPECT_EQ(refusal("mig.burst", "12"), "mig.burst=12 is not one of 4|8");
    EXPECT_EQ(refusal("stereo.side", "4"), "stereo.side=4 is not one of 3,5..15");
    EXPECT_THROW(s.set_json("stereo.side", 1, origin::file), param_error);
    EXPECT_EQ(s.integer("accel.buffer_bits"), 4096u);  // a refused value changes nothing
    EXPECT_EQ(s.integer("stereo.side"), 15u);
    const std::string l = r.listing();
    EXPECT_NE(l.find("256,512..4096 "), std::string::npos);
    EXPECT_NE(l.find("4|8 "), std::string::npos);
}

TEST(param_registry, a_stepped_range_must_end_on_a_step_and_hold_its_default) {
    registry r;
    param_def ragged = def("accel.buffer_bits", param_type::integer, 256, 256, 4000);
    ragged.step = 256;
    EXPECT_THROW(r.add(ragged), std::logic_error);
    param_def off_step = def("accel.buffer_bits", param_type::integer, 300, 256, 4096);
    off_step.step = 256;
    EXPECT_THROW(r.add(off_step), std::logic_error);
    param_def no_step = def("accel.buffer_bits", param_type::integer, 256, 256, 4096);
    no_step.step = 0;
    EXPECT_THROW(r.add(no_step), std::logic_error);
    EXPECT_TRUE(r.all().empty());
}

TEST(param_registry, listing_has_a_line_a_parameter) {
    const std::string l = sample().listing();
    EXPECT_NE(l.find("board.clock_mhz"), std::string::npos);
    EXPECT_NE(l.find("10..500 MHz"), std::string::npos);
    EXPECT_NE(l.find("DDR2-400|DDR2-800"), std::string::npos);
    EXPECT_EQ(std::count(l.begin(), l.end(), '\n'), 5);  // a header and four parameters
}

}  // namespace
