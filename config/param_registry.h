// Named parameters: each structural or timing knob of a run has a hierarchical name
// ("board.clock_mhz"), a type, a default, a unit, a range and where its value comes
// from (paper, datasheet, assumption). A registry holds their definitions; a
// settings object holds one run's values and where each was given (default, a
// --config file, the command line). Nothing here knows the board: the program that
// owns the models declares its parameters (apps/harris-vp/board_params.cpp).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace hvp::config {

enum class param_type { boolean, integer, real, choice };
enum class origin { defaulted, file, command_line };
const char* origin_name(origin o);  // "default", "file", "command line"

struct param_def {
    std::string name;
    param_type type = param_type::integer;
    nlohmann::json default_value;      // bool, unsigned integer, double or string, as the type says
    std::string unit;                  // "MHz", "clocks", "" (none)
    double lo = 0, hi = 0;             // integer and real: the closed range
    uint64_t step = 1;                 // integer: the values are lo, lo + step, ... (hi one of them)
    std::vector<std::string> choices;  // choice: the values, as spelled (matched in any case)
    std::string description, source;
};

// A value refused: the message names the parameter and the value as written.
struct param_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class registry {
public:
    // Throws std::logic_error for a second definition of a name or a default outside its range.
    void add(param_def d);
    const param_def* find(const std::string& name) const;
    const std::vector<param_def>& all() const { return defs_; }
    // For "did you mean": the parameter whose name without its group is `name`, else the one name
    // that begins with it (given with its group: "mig.sync_quantum"), else the defined name nearest
    // to it (edit distance) when it is a few letters off; empty when none is.
    std::string closest(const std::string& name) const;
    // What --list-params prints: one line a parameter (name, type, default, unit,
    // range or choices, description, source), aligned.
    std::string listing() const;
    // The same as a JSON array, one object a parameter, for programs: name, type (bool, int,
    // real, choice), default, min / max (int and real) and step (int), choices (choice), unit,
    // description, source.
    nlohmann::ordered_json listing_json() const;

private:
    std::vector<param_def> defs_;
};

// A value as people write it: 100, 1.5, true, DDR2-400.
std::string value_text(const nlohmann::json& v);
// How a definition's range or choices read in messages and listings, one word: "10..500",
// "shared|dedicated", and for a stepped integer its values ("4|8") or its first two and
// last ("256,512..4096", as in Haskell's [256,512..4096]).
std::string range_text(const param_def& d);

class settings {
public:
    explicit settings(const registry& r);  // every parameter at its default

    // NAME=VALUE's value as text: integers are plain decimal digits, reals digits with at
    // most one point, booleans true/false, choices one of the list in any case.
    void set_text(const std::string& name, const std::string& text, origin from);
    void set_json(const std::string& name, const nlohmann::json& value, origin from);
    // A JSON file of the same names, flat ({"board.clock_mhz": 123}) or nested
    // ({"board": {"clock_mhz": 123}}) or both; a name given twice is refused.
    void load_file(const std::string& path, origin from = origin::file);

    const nlohmann::json& value(const std::string& name) const;
    origin origin_of(const std::string& name) const;
    bool flag(const std::string& name) const { return value(name).get<bool>(); }
    uint64_t integer(const std::string& name) const { return value(name).get<uint64_t>(); }
    double real(const std::string& name) const { return value(name).get<double>(); }
    std::string choice(const std::string& name) const { return value(name).get<std::string>(); }

    // {"board.clock_mhz": {"value": 100.0, "origin": "default"}, ...} in definition order.
    nlohmann::ordered_json to_json() const;

private:
    const param_def& def(const std::string& name) const;  // throws param_error (unknown, with the closest name)
    struct entry {
        nlohmann::json value;
        origin from = origin::defaulted;
    };
    const registry& reg_;
    std::map<std::string, entry> values_;
};

}  // namespace hvp::config
