// stereo-ref: the stereo matcher's golden model as a command. Reads a left and a right
// picture (or the built-in textured stereo scene when none is given), converts them to
// RGB555 (c8 >> 3), finds each one's Harris corners with the core, matches them with the
// core's matcher and writes the matches with their 3D position as CSV
// (harris/stereo_csv.h). The board's matcher model is to agree with it bit for bit.
#include "harris/pipeline.h"
#include "harris/stereo.h"
#include "harris/stereo_csv.h"
#include "imaging/rgb555.h"
#include "imaging/scene.h"

#include <boost/program_options.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace po = boost::program_options;

namespace {

constexpr int exit_usage = 2;

[[noreturn]] void fail(const std::string& msg) {
    std::cerr << "stereo-ref: " << msg << "\n";
    std::exit(exit_usage);
}

// The whole text as a decimal integer in lo..hi, else a one-line failure naming the option and
// what it takes (`allowed`, from its help). The range keeps a value from wrapping in the int it
// is stored in before its own check.
long long to_integer(const std::string& option, const std::string& text, long long lo, long long hi,
                     const std::string& allowed) {
    const std::size_t digits_from = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
    if (text.size() == digits_from || text.find_first_not_of("0123456789", digits_from) != std::string::npos)
        fail("--" + option + " '" + text + "' is not an integer");
    long long v = 0;
    bool range = false;
    try {
        v = std::stoll(text);
    } catch (const std::out_of_range&) {
        range = true;
    }
    if (range || v < lo || v > hi) fail("--" + option + " " + text + " is out of range (" + allowed + ")");
    return v;
}

std::string lower(std::string s) {
    for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// "640x480" -> {640, 480}; both sides 1..16384.
std::pair<int, int> to_size(const std::string& text) {
    const auto x = text.find('x');
    const std::string w = text.substr(0, x), h = x == std::string::npos ? "" : text.substr(x + 1);
    auto digits = [](const std::string& s) {
        return !s.empty() && s.size() <= 5 && s.find_first_not_of("0123456789") == std::string::npos;
    };
    if (!digits(w) || !digits(h)) fail("--size '" + text + "' is not WIDTHxHEIGHT (e.g. 640x480)");
    const int wi = std::stoi(w), hi = std::stoi(h);
    if (wi < 1 || hi < 1 || wi > 16384 || hi > 16384) fail("--size '" + text + "' must be 1..16384 on each side");
    return {wi, hi};
}

// The options, with the pictures as positional arguments; a parse error is one line, exit 2.
po::variables_map parse_or_fail(int argc, char** argv, const po::options_description& opts,
                                std::vector<std::string>& pictures) {
    po::options_description with_pictures;
    with_pictures.add(opts).add_options()("pictures", po::value(&pictures));
    po::variables_map vm;
    try {
        const auto parsed = po::command_line_parser(argc, argv)
                                .options(with_pictures)
                                .positional(po::positional_options_description().add("pictures", -1))
                                .run();
        po::store(parsed, vm);
        po::notify(vm);
    } catch (const po::error& e) {
        fail(std::string(e.what()) + " (see --help)");
    }
    return vm;
}

}  // namespace

int main(int argc, char** argv) {
    po::options_description opts(
        "Usage: stereo-ref [LEFT RIGHT] [options]\n\n"
        "Finds the Harris corners of both pictures (the accelerator's arithmetic), matches\n"
        "the left ones in the right picture with the bit-exact fixed-point matcher and\n"
        "writes the matches as CSV:\n  left_row,left_col,right_row,right_col,disparity,score,x_mm,y_mm,z_mm\n"
        "Without pictures it runs the built-in textured stereo scene. Cameras are taken as\n"
        "rectified. See docs/stereo-matching.md for the algorithms and their arithmetic.\n\nOptions");
    stereo::params p;
    stereo::rig rig;
    harris::params hp;
    std::string csv_path, size_text, algo_text = stereo::to_string(p.algo), cost_text = stereo::to_string(p.cost);
    // Integer options: name, help, the field it sets.
    struct int_option {
        const char* name;
        const char* help;
        std::function<void(long long)> set;
        long long initial;
        long long lo = -1000000000LL, hi = 1000000000LL;  // what the field holds; its own check follows
    };
    const std::vector<int_option> ints = {
        {"threshold", "Harris CM threshold, 0..4294967295, as harris-vp's --threshold",
         [&](long long v) { hp.threshold = v; }, hp.threshold, 0, 4294967295LL},
        {"window", "cost window side, odd, 3..15", [&](long long v) { p.window = int(v); }, p.window},
        {"min-disparity", "pixels, 0..255", [&](long long v) { p.min_disparity = int(v); }, p.min_disparity},
        {"max-disparity", "pixels, min-disparity..255", [&](long long v) { p.max_disparity = int(v); },
         p.max_disparity},
        {"row-tolerance", "relaxation: right corners within +- rows, 0..7",
         [&](long long v) { p.row_tolerance = int(v); }, p.row_tolerance},
        {"uniqueness", "search: best * 256 <= second best * this, 1..256",
         [&](long long v) { p.uniqueness_q8 = int(v); }, p.uniqueness_q8},
        {"lr-tolerance", "search: left-right check tolerance in pixels, 0..7, -1 = off",
         [&](long long v) { p.lr_tolerance = int(v); }, p.lr_tolerance},
        {"candidates", "relaxation: right corners kept per left corner, 1..32",
         [&](long long v) { p.max_candidates = int(v); }, p.max_candidates},
        {"cost-shift", "relaxation: weight = 1 / (1 + cost >> this), 0..15",
         [&](long long v) { p.cost_shift = int(v); }, p.cost_shift},
        {"iterations", "relaxation: sweeps, 0..64", [&](long long v) { p.iterations = int(v); }, p.iterations},
        {"radius", "relaxation: neighbourhood half side in pixels, 1..63", [&](long long v) { p.radius = int(v); },
         p.radius},
        {"support-tolerance", "relaxation: supporting disparities within +- pixels, 0..7",
         [&](long long v) { p.support_tolerance = int(v); }, p.support_tolerance},
        {"a-q4", "relaxation: A in 1/16, 0..255", [&](long long v) { p.a_q4 = int(v); }, p.a_q4},
        {"b-q4", "relaxation: B in 1/16, 0..255", [&](long long v) { p.b_q4 = int(v); }, p.b_q4},
        {"accept-q15", "relaxation: acceptance probability in 1/32768, 1..32768",
         [&](long long v) { p.accept_q15 = int(v); }, p.accept_q15},
        {"focal", "focal length in pixels (assumed rig: 600)", [&](long long v) { rig.focal_px = int(v); },
         rig.focal_px},
        {"baseline", "baseline in mm (assumed rig: 60)", [&](long long v) { rig.baseline_mm = int(v); },
         rig.baseline_mm},
    };
    std::vector<std::string> int_text(ints.size());
    opts.add_options()("help,h", "show this help and exit")(
        "algorithm", po::value(&algo_text)->default_value(algo_text), "relaxation | search")(
        "cost", po::value(&cost_text)->default_value(cost_text), "window cost: sad | census")(
        "no-subpixel", "search: integer disparities only")("csv", po::value(&csv_path),
                                                           "write the matches to FILE (default: standard output)")(
        "size", po::value(&size_text), "resize both pictures to WxH first (INTER_AREA)")(
        "qvga",
        "see the pictures as the OV7720s in QVGA mode do: fitted to 640x480, each 2x2 block averaged "
        "(320x240; harris-vp --set sensor.resolution=qvga)");
    for (std::size_t i = 0; i < ints.size(); ++i)
        opts.add_options()(ints[i].name, po::value(&int_text[i])->default_value(std::to_string(ints[i].initial)),
                           ints[i].help);
    std::vector<std::string> pictures;
    const po::variables_map vm = parse_or_fail(argc, argv, opts, pictures);
    if (vm.count("help")) {
        std::cout << opts << "\nExit status: 0 on success, 2 on bad input or options.\n";
        return 0;
    }
    if (pictures.size() != 0 && pictures.size() != 2)
        fail("give both pictures, LEFT and RIGHT, or none (got " + std::to_string(pictures.size()) + ")");

    // Each option is checked as it is set, so that the message names the option given.
    try {
        p.algo = stereo::parse_algorithm(lower(algo_text));  // any case, as harris-vp's parameters
    } catch (const std::invalid_argument& e) {
        fail(std::string("--algorithm: ") + e.what());
    }
    try {
        p.cost = stereo::parse_cost(lower(cost_text));
    } catch (const std::invalid_argument& e) {
        fail(std::string("--cost: ") + e.what());
    }
    p.subpixel = !vm.count("no-subpixel");
    // Every value first, then the checks: a check between two options (min <= max disparity)
    // must see both as given, whatever their order on the command line.
    for (std::size_t i = 0; i < ints.size(); ++i)
        ints[i].set(to_integer(ints[i].name, int_text[i], ints[i].lo, ints[i].hi, ints[i].help));
    try {
        p.validate();
        rig.validate();
        hp.validate();
    } catch (const std::invalid_argument& e) {
        // Named by the first option given that the message is about (its field, as "min_disparity").
        const std::string what = e.what();
        for (std::size_t i = 0; i < ints.size(); ++i) {
            std::string field = ints[i].name;
            std::replace(field.begin(), field.end(), '-', '_');
            if (!vm[ints[i].name].defaulted() && what.find(field) != std::string::npos)
                fail(std::string("--") + ints[i].name + " " + int_text[i] + ": " + what);
        }
        fail(what);
    }
    if (vm.count("size") && vm.count("qvga")) fail("--size and --qvga both set the pictures' size: give one");
    // The CSV's file before the work, so that a wrong path does not wait for the matching.
    if (vm.count("csv"))
        if (const std::string why = imaging::why_not_writable(csv_path); !why.empty())
            fail("--csv " + csv_path + ": " + why);

    cv::Mat left8, right8;
    std::string source = "built-in textured stereo scene";
    try {
        if (pictures.empty()) {
            const auto scene = imaging::make_textured_stereo_scene();
            left8 = scene.left.bgr;
            right8 = scene.right.bgr;
        } else {
            left8 = imaging::load_picture(pictures[0]);
            right8 = imaging::load_picture(pictures[1]);
            source = pictures[0] + " + " + pictures[1];
        }
        if (vm.count("qvga")) {
            left8 = imaging::qvga_view(left8);
            right8 = imaging::qvga_view(right8);
        }
        if (vm.count("size")) {
            const auto [w, h] = to_size(size_text);
            left8 = imaging::fit_to(left8, w, h);
            right8 = imaging::fit_to(right8, w, h);
        }
    } catch (const imaging::image_error& e) {
        fail(e.what());
    }
    if (left8.size() != right8.size())
        fail("LEFT is " + std::to_string(left8.cols) + "x" + std::to_string(left8.rows) + " but RIGHT is " +
             std::to_string(right8.cols) + "x" + std::to_string(right8.rows) + " (give --size to scale both)");

    const auto start = std::chrono::steady_clock::now();
    const harris::image555 left = imaging::to_rgb555(left8), right = imaging::to_rgb555(right8);
    const harris::frame_result lc = harris::detect_corners(left, hp), rc = harris::detect_corners(right, hp);
    const stereo::result res = stereo::match_frame(left, right, lc.corners, rc.corners, p);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

    const int w = int(left.width), h = int(left.height);
    if (vm.count("csv")) {
        std::ofstream out(csv_path);
        if (!out) fail("cannot write " + csv_path);
        stereo::write_matches_csv(out, res.matches, rig, w, h);
        out.close();
        if (!out) fail("cannot write " + csv_path);
    } else {
        stereo::write_matches_csv(std::cout, res.matches, rig, w, h);
    }

    // The summary goes to stdout when the CSV went to a file, else to stderr so that
    // `stereo-ref l.png r.png > matches.csv` keeps the CSV clean.
    std::ostream& say = vm.count("csv") ? std::cout : std::cerr;
    say << source << ": " << w << "x" << h << ", " << stereo::to_string(p.algo) << " (" << stereo::to_string(p.cost)
        << "): " << lc.corners.size() << " left corners, " << rc.corners.size() << " right, " << res.matches.size()
        << " matched; work: " << res.work.candidates << " candidates, " << res.work.window_pixels << " window pixels, "
        << res.work.iterations << " iterations, " << res.work.support_terms << " support terms, " << res.work.divisions
        << " divisions; " << int(ms + 0.5) << " ms\n";
    return 0;
}
