#include "param_registry.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

namespace hvp::config {
namespace {

std::string lower(std::string s) {
    for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// A number as people write it: 100, 1.5, 4294967295 (no trailing zeros, no exponent for whole numbers).
std::string number_text(double v) {
    if (v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(int64_t(v));
    std::ostringstream s;
    s.precision(15);
    s << v;
    return s.str();
}

const char* type_name(param_type t) {
    switch (t) {
    case param_type::boolean: return "bool";
    case param_type::integer: return "int";
    case param_type::real: return "real";
    case param_type::choice: return "choice";
    }
    return "?";
}

size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diag = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}

// The value checked against the definition; `written` is how the user wrote it.
nlohmann::json checked(const param_def& d, const nlohmann::json& v, const std::string& written) {
    const std::string at = d.name + "=" + written;
    switch (d.type) {
    case param_type::boolean:
        if (!v.is_boolean()) throw param_error(at + " is not true or false");
        return v;
    case param_type::integer: {
        if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<int64_t>() >= 0))
            throw param_error(at + " is not a whole number in " + range_text(d));
        const uint64_t n = v.get<uint64_t>();
        if (d.step > 1 && (double(n) < d.lo || double(n) > d.hi || (n - uint64_t(d.lo)) % d.step)) {
            // "256,512..4096" says the step; "(a multiple of 256)" says it in words, for a value in
            // the range that is off the step (one outside is no multiple's fault).
            const bool listed = range_text(d).find(',') == std::string::npos;
            const bool in_range = double(n) >= d.lo && double(n) <= d.hi;
            const bool multiples = uint64_t(d.lo) % d.step == 0;
            throw param_error(
                at + " is not one of " + range_text(d) +
                (listed || !multiples || !in_range ? "" : " (a multiple of " + std::to_string(d.step) + ")"));
        }
        if (double(n) < d.lo || double(n) > d.hi) throw param_error(at + " is outside " + range_text(d));
        return n;
    }
    case param_type::real: {
        if (!v.is_number()) throw param_error(at + " is not a number in " + range_text(d));
        const double x = v.get<double>();
        if (!(x >= d.lo && x <= d.hi)) throw param_error(at + " is outside " + range_text(d));
        return x;
    }
    case param_type::choice:
        if (v.is_string())
            for (const auto& c : d.choices)
                if (lower(c) == lower(v.get<std::string>())) return c;  // as the list spells it
        throw param_error(at + " is not one of " + range_text(d));
    }
    return v;
}

void flatten(const nlohmann::json& j, const std::string& prefix,
             std::vector<std::pair<std::string, nlohmann::json>>& out) {
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string name = prefix.empty() ? it.key() : prefix + "." + it.key();
        if (it->is_object())
            flatten(*it, name, out);
        else
            out.emplace_back(name, *it);
    }
}

}  // namespace

std::string value_text(const nlohmann::json& v) {
    if (v.is_string()) return v.get<std::string>();
    if (v.is_number_float()) return number_text(v.get<double>());
    return v.dump();
}

const char* origin_name(origin o) {
    switch (o) {
    case origin::defaulted: return "default";
    case origin::file: return "file";
    case origin::command_line: return "command line";
    }
    return "?";
}

std::string range_text(const param_def& d) {
    switch (d.type) {
    case param_type::boolean: return "true|false";
    case param_type::integer:
        if (d.step > 1) {
            const uint64_t lo = uint64_t(d.lo), hi = uint64_t(d.hi), n = (hi - lo) / d.step + 1;
            if (n <= 4) {
                std::string s;
                for (uint64_t v = lo; v <= hi; v += d.step) s += (s.empty() ? "" : "|") + std::to_string(v);
                return s;
            }
            return std::to_string(lo) + "," + std::to_string(lo + d.step) + ".." + std::to_string(hi);
        }
        return number_text(d.lo) + ".." + number_text(d.hi);
    case param_type::real: return number_text(d.lo) + ".." + number_text(d.hi);
    case param_type::choice: {
        std::string s;
        for (const auto& c : d.choices) s += (s.empty() ? "" : "|") + c;
        return s;
    }
    }
    return "";
}

void registry::add(param_def d) {
    if (find(d.name)) throw std::logic_error("parameter " + d.name + " defined twice");
    if (d.type == param_type::integer && (d.step == 0 || (uint64_t(d.hi) - uint64_t(d.lo)) % d.step))
        throw std::logic_error("parameter " + d.name + ": its range does not end on a step");
    try {
        checked(d, d.default_value, value_text(d.default_value));
    } catch (const param_error& e) {
        throw std::logic_error(std::string("default of ") + e.what());  // a default outside its range is a bug
    }
    defs_.push_back(std::move(d));
}

const param_def* registry::find(const std::string& name) const {
    for (const auto& d : defs_)
        if (d.name == name) return &d;
    return nullptr;
}

std::string registry::closest(const std::string& name) const {
    // The name without its group ("clock_mhz" for board.clock_mhz), when one parameter has it.
    std::string tail;
    for (const auto& d : defs_) {
        const auto dot = d.name.rfind('.');
        if (dot != std::string::npos && d.name.compare(dot + 1, std::string::npos, name) == 0) {
            if (!tail.empty()) return "";  // several groups have it: no one guess
            tail = d.name;
        }
    }
    if (!tail.empty()) return tail;
    // The start of one name ("mig.sync_quantum" for mig.sync_quantum_clocks).
    std::string longer;
    for (const auto& d : defs_)
        if (d.name.size() > name.size() && d.name.compare(0, name.size(), name) == 0) {
            if (!longer.empty()) {
                longer.clear();
                break;
            }
            longer = d.name;
        }
    if (!longer.empty() && name.find('.') != std::string::npos) return longer;
    std::string best;
    size_t best_d = SIZE_MAX;
    for (const auto& d : defs_) {
        const size_t e = edit_distance(name, d.name);
        if (e < best_d) best_d = e, best = d.name;
    }
    // A typo, not another word: a few letters off (a third of the name, at least 2).
    return best_d <= std::max<size_t>(2, name.size() / 3) ? best : "";
}

nlohmann::ordered_json registry::listing_json() const {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const auto& d : defs_) {
        nlohmann::ordered_json p;
        p["name"] = d.name;
        p["type"] = type_name(d.type);
        p["default"] = d.default_value;
        if (d.type == param_type::integer || d.type == param_type::real) {
            if (d.type == param_type::integer) {
                p["min"] = uint64_t(d.lo);
                p["max"] = uint64_t(d.hi);
                p["step"] = d.step;
            } else {
                p["min"] = d.lo;
                p["max"] = d.hi;
            }
        }
        if (d.type == param_type::choice) p["choices"] = d.choices;
        p["unit"] = d.unit;
        p["description"] = d.description;
        p["source"] = d.source;
        list.push_back(std::move(p));
    }
    return list;
}

std::string registry::listing() const {
    size_t w[4] = {4, 4, 7, 5};
    for (const auto& d : defs_) {
        w[0] = std::max(w[0], d.name.size());
        w[1] = std::max(w[1], std::string(type_name(d.type)).size());
        w[2] = std::max(w[2], value_text(d.default_value).size());
        w[3] = std::max(w[3], range_text(d).size() + (d.unit.empty() ? 0 : d.unit.size() + 1));
    }
    auto pad = [](const std::string& s, size_t n) { return s + std::string(n - s.size() + 2, ' '); };
    std::string s =
        pad("name", w[0]) + pad("type", w[1]) + pad("default", w[2]) + pad("range", w[3]) + "description [source]\n";
    for (const auto& d : defs_)
        s += pad(d.name, w[0]) + pad(type_name(d.type), w[1]) + pad(value_text(d.default_value), w[2]) +
             pad(range_text(d) + (d.unit.empty() ? "" : " " + d.unit), w[3]) + d.description + " [" + d.source + "]\n";
    return s;
}

settings::settings(const registry& r) : reg_(r) {
    for (const auto& d : r.all()) values_[d.name] = entry{d.default_value, origin::defaulted};
}

const param_def& settings::def(const std::string& name) const {
    const param_def* d = reg_.find(name);
    if (!d) {
        const std::string guess = reg_.closest(name);
        throw param_error(name + " is not a parameter (" +
                          (guess.empty() ? "--list-params lists them" : "did you mean " + guess + "?") + ")");
    }
    return *d;
}

void settings::set_text(const std::string& name, const std::string& text, origin from) {
    const param_def& d = def(name);
    nlohmann::json v = text;  // a choice, or what the checks below refuse
    const std::string at = name + "=" + text;
    switch (d.type) {
    case param_type::boolean:
        if (text == "true" || text == "false") v = text == "true";
        break;
    case param_type::integer:
        // Plain decimal digits only: "-1", "1e3", "0x10", " 5" are refused, as options.cpp does.
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
            throw param_error(at + " is not a whole number in " + range_text(d));
        errno = 0;
        v = uint64_t(std::strtoull(text.c_str(), nullptr, 10));
        if (errno == ERANGE) throw param_error(at + " is outside " + range_text(d));
        break;
    case param_type::real: {
        const auto dot = text.find('.');
        const bool plain = !text.empty() && text != "." && text.find_first_not_of("0123456789.") == std::string::npos &&
                           (dot == std::string::npos || text.find('.', dot + 1) == std::string::npos);
        if (!plain) throw param_error(at + " is not a decimal number in " + range_text(d));
        v = std::strtod(text.c_str(), nullptr);
        break;
    }
    case param_type::choice: break;
    }
    values_[name] = entry{checked(d, v, text), from};
}

void settings::set_json(const std::string& name, const nlohmann::json& value, origin from) {
    const param_def& d = def(name);
    // A value as the file spells it in a refusal: 12.0 is not a whole number, and "12" (a
    // string where a number or a flag belongs) keeps its quotes.
    const bool as_written = value.is_number_float() || (value.is_string() && d.type != param_type::choice);
    values_[name] = entry{checked(d, value, as_written ? value.dump() : value_text(value)), from};
}

void settings::load_file(const std::string& path, origin from) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw param_error("is a folder, not a JSON file");
    std::ifstream f(path, std::ios::binary);
    if (!f) throw param_error("cannot be read");
    std::string text;
    try {
        text.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    } catch (const std::exception&) {
        throw param_error("cannot be read");
    }
    if (f.bad()) throw param_error("cannot be read");
    // The parser keeps the last of two equal keys in an object: a name given twice is caught
    // while parsing, with its dotted name ({"fw": {"pipeline": ..., "pipeline": ...}}).
    std::vector<std::set<std::string>> keys;  // of each object open, outermost first
    std::vector<std::string> names;           // the dotted name of each object open
    std::string last_key;
    const auto check_keys = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        using ev = nlohmann::json::parse_event_t;
        if (event == ev::object_start) {
            names.push_back(keys.empty() ? std::string() : names.back() + last_key + ".");
            keys.emplace_back();
        } else if (event == ev::object_end) {
            keys.pop_back();
            names.pop_back();
        } else if (event == ev::key) {
            last_key = parsed.get<std::string>();
            if (!keys.back().insert(last_key).second) throw param_error(names.back() + last_key + " is given twice");
        }
        return true;
    };
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text, check_keys);
    } catch (const nlohmann::json::parse_error& e) {
        std::string what = e.what();
        const auto colon = what.find("]: ");  // drop "[json.exception.parse_error.101] "
        throw param_error("is not valid JSON (" + (colon == std::string::npos ? what : what.substr(colon + 3)) + ")");
    } catch (const nlohmann::json::exception& e) {  // out_of_range.406: 1e999, a number no double holds
        std::string what = e.what();
        const auto end = what.find("] ");  // drop "[json.exception.out_of_range.406] "
        throw param_error("is not valid JSON (" + (end == std::string::npos ? what : what.substr(end + 2)) + ")");
    }
    if (!j.is_object()) throw param_error("is not a JSON object of parameter names");
    std::vector<std::pair<std::string, nlohmann::json>> flat;
    flatten(j, "", flat);
    std::map<std::string, int> seen;
    for (const auto& [name, v] : flat)
        if (++seen[name] > 1) throw param_error(name + " is given twice");
    for (const auto& [name, v] : flat) set_json(name, v, from);
}

const nlohmann::json& settings::value(const std::string& name) const {
    def(name);
    return values_.at(name).value;
}

origin settings::origin_of(const std::string& name) const {
    def(name);
    return values_.at(name).from;
}

nlohmann::ordered_json settings::to_json() const {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const auto& d : reg_.all()) {
        const entry& e = values_.at(d.name);
        j[d.name] = {{"value", e.value}, {"origin", origin_name(e.from)}};
    }
    return j;
}

}  // namespace hvp::config
